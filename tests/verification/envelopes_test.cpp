// envelopes_test.cpp — the envelopes of a run (observe/responses.hpp: dynamic and static
// max/min at every location) against closed forms: the static envelope of a truck crawling
// over the 30 + 30 m girder is, at every section, the extreme over the truck's positions of
// Σ α P_i · (three-moment influence ordinate at the axle's station); the dynamic envelope
// brackets the run's own peak and, on a smooth deck at walking speed, the static one.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/coupling/tyre_contact.hpp"
#include "vbi/study/study.hpp"
#include "verification/benchmarks/three_moment.hpp"

namespace vbi {
namespace {

namespace bm = benchmarks;
const char* kExperiment = VBI_SOURCE_DIR "/experiments/two_span_si.toml";

TEST(Envelopes, StaticEnvelopeIsTheThreeMomentInfluenceLineUnderTheTruck) {
  StudyOverrides o;
  o.only_runs = {"smooth_40kmh_coupled"};
  const StudyModel m = LoadStudy(kExperiment, o);
  ASSERT_EQ(m.experiment.runs.size(), 1u);
  const RunOutcome r = RunOne(m, m.experiment.runs.front());
  const Crossing c = MakeCrossing(m, r.spec);
  std::vector<bm::StaticSpan> spans;
  for (const SpanSpec& s : m.bridge_spec.spans) spans.push_back({s.length, s.EI});
  const Eigen::VectorXd Ps = c.vehicle->StaticTyreLoads();
  const double L = c.bridge->length();
  const TimeHistory& h = r.history;
  int checked = 0;
  for (const ResponsePeak& p : r.responses.peaks) {
    if (p.response != "moment" && p.response != "reaction") continue;
    std::size_t support = 0;
    if (p.response == "reaction")
      while (support < m.responses->support_names().size() && m.responses->support_names()[support] != p.location)
        ++support;
    double smax = -INFINITY, smin = INFINITY;
    for (int row = 0; row < h.nrows(); ++row) {
      const double front = h.at(row, h.layout.front_station);
      double v = 0;
      for (int i = 0; i < c.vehicle->ntyres(); ++i) {
        const double x = front - c.vehicle->tyres()[static_cast<std::size_t>(i)].point.x - c.bridge_start;
        if (!contact::OnDeck(x, L)) continue;
        const double F = c.load_fraction * Ps(i);
        v += p.response == "moment" ? bm::ContinuousBeamMoment(spans, F, x, p.station)
                                    : bm::ContinuousBeamReactions(spans, F, x)[support];
      }
      smax = std::max(smax, v);
      smin = std::min(smin, v);
    }
    // Exact statics on both sides: round-off of K⁻¹ (1e-9 of the largest value).
    const double scale = std::max(std::abs(smax), std::abs(smin));
    EXPECT_NEAR(p.static_max, smax, 1e-9 * scale) << p.response << " " << p.location;
    EXPECT_NEAR(p.static_min, smin, 1e-9 * scale) << p.response << " " << p.location;
    // The dynamic envelope holds the run's peak, in its sign.
    EXPECT_TRUE(p.peak_dynamic == p.dynamic_max || p.peak_dynamic == p.dynamic_min) << p.location;
    EXPECT_LE(p.dynamic_min, p.dynamic_max);
    ++checked;
  }
  EXPECT_EQ(checked, 5 + 3);  // moments at G1, G2, M1, P1, M2; reactions at A1, P1, A2
  // The pier: any downward force on a two-span beam hogs it, so its static max is the 0 of
  // the rows with the truck off the deck.
  const ResponsePeak* pier = r.responses.Find("moment", "P1");
  ASSERT_NE(pier, nullptr);
  EXPECT_LT(pier->static_min, 0);
  EXPECT_NEAR(pier->static_max, 0, 1e-9 * std::abs(pier->static_min));
  EXPECT_DOUBLE_EQ(pier->station, 30.0);
}

}  // namespace
}  // namespace vbi

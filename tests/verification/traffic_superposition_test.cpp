// traffic_superposition_test.cpp — several vehicles in one crossing ([[traffic]], lanes and
// convoys) against single crossings: on a linear bridge the girder's response to two
// vehicles is the sum of its responses to each alone,
//   - exactly (to round-off) when the tyre forces do not depend on the girder (forces-only
//     coupling), wherever the vehicles are: side by side in two lanes with their own girder
//     shares, or one behind the other;
//   - for the two-way coupled crossing when the vehicles are far apart (the second enters
//     the deck after the girder has come to rest from the first: a well-damped girder and a
//     long gap), since then each vehicle meets the girder alone.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "vbi/core/error.hpp"
#include "vbi/study/study.hpp"

namespace vbi {
namespace {
namespace fs = std::filesystem;

using Scratch = testing::ScratchDir;

// An experiment on the shipped 30 + 30 m girder (damping ratio `damping`), a flat road of
// `approach` before the deck, one run at 60 km/h with `coupling`, carrying `traffic`.
std::string Experiment(double approach, const std::string& coupling, const std::string& traffic) {
  return fmt::format(R"(schema = 1
kind = "experiment"
name = "traffic_test"
bridge = "{}/bridges/two_span_30m.toml"
[route]
approach_length = "{} m"
[solver]
time_step = "1 ms"
free_vibration = "0.2 s"
steps_per_period = 0
[[profile]]
name = "flat"
[[run]]
profile = "flat"
speed = "60 km/h"
coupling = "{}"
{})",
                     VBI_SOURCE_DIR, approach, coupling, traffic);
}

std::string Entry(const std::string& name, double lane, double fraction, const std::string& place = "") {
  return fmt::format("[[traffic]]\nname = \"{}\"\nvehicle = \"{}/vehicles/class_III.toml\"\nlane_offset = \"{} m\"\n"
                     "load_fraction = \"{} %\"\n{}\n",
                     name, VBI_SOURCE_DIR, lane, fraction * 100, place);
}

TimeHistory RunIt(const Scratch& s, const std::string& text, const ModelOverlay& overlay = {}) {
  const fs::path f = s.Write("e.toml", text);
  const StudyModel m = LoadStudy(f, {}, overlay);
  return RunOne(m, m.experiment.runs.front()).history;
}

// Largest difference of the girder channels (deflections, moments, reactions) of
// `both` from the sum of `a` and `b`, over the rows all three have, relative to the largest
// |value| of any channel of the same quantity (a moment at a deck end is round-off only); and
// the number of channels compared.
std::pair<double, int> SumError(const TimeHistory& both, const TimeHistory& a, const TimeHistory& b) {
  const int rows = std::min({both.nrows(), a.nrows(), b.nrows()});
  std::map<OutQty, double> scale;
  for (int c = both.layout.first_response; c < both.ncols(); ++c)
    for (int r = 0; r < rows; ++r) {
      double& s = scale[both.channels[static_cast<std::size_t>(c)].quantity];
      s = std::max(s, std::abs(both.at(r, c)));
    }
  double worst = 0;
  int compared = 0;
  for (int c = both.layout.first_response; c < both.ncols(); ++c) {
    const Channel& ch = both.channels[static_cast<std::size_t>(c)];
    // Not the accelerations (the same law, another scale) nor the shears: a shear jumps by a
    // tyre's force where the tyre passes the section, and in a row where a tyre stands on the
    // section (to round-off of its station, which differs between the runs) it is either side.
    if (ch.stem.ends_with("_accel") || ch.stem.find("_shear") != std::string::npos) continue;
    const int ca = a.Find(ch.stem), cb = b.Find(ch.stem);
    if (ca < 0 || cb < 0) continue;
    for (int r = 0; r < rows; ++r)
      worst = std::max(worst, std::abs(both.at(r, c) - a.at(r, ca) - b.at(r, cb)) / scale[ch.quantity]);
    ++compared;
  }
  return {worst, compared};
}

TEST(TrafficSuperposition, TwoLanesSideBySideAreTheSumOfEachLaneAloneForcesOnly) {
  Scratch s("vbi_traffic");
  // Lane 1 at −1.8 m carrying 60 % on the girder, lane 2 at +1.8 m carrying 25 %, 7 m behind.
  const std::string t1 = Entry("T1", -1.8, 0.60), t2 = Entry("T2", 1.8, 0.25, "position = \"7 m\"");
  const TimeHistory both = RunIt(s, Experiment(30, "forces-only", t1 + t2));
  const TimeHistory one = RunIt(s, Experiment(30, "forces-only", t1));
  // T2 alone, leading: its first axle 7 m further from the deck, the same clock.
  const TimeHistory two = RunIt(s, Experiment(37, "forces-only", Entry("T2", 1.8, 0.25)));
  const auto [err, n] = SumError(both, one, two);
  EXPECT_GE(n, 10);
  EXPECT_LT(err, 1e-9);  // linear superposition: round-off only
  // Each lane's own share matters: the group is not the sum with lane 2 at 60 %.
  const TimeHistory two60 = RunIt(s, Experiment(37, "forces-only", Entry("T2", 1.8, 0.60)));
  EXPECT_GT(SumError(both, one, two60).first, 0.05);
}

TEST(TrafficSuperposition, TwoVehiclesFarApartAreTheSumOfTwoSingleCrossingsCoupled) {
  Scratch s("vbi_traffic");
  // A well-damped girder (20 %): the first truck's free vibration has died out (e^-25) before
  // the second, 150 m behind, reaches the deck.
  ModelOverlay damped;
  damped.Set("bridge.damping.ratio", "20 %", "test");
  const std::string t1 = Entry("T1", 0, 0.60), t2 = Entry("T2", 0, 0.60, "gap = \"150 m\"");
  const TimeHistory both = RunIt(s, Experiment(30, "coupled", t1 + t2), damped);
  const TimeHistory one = RunIt(s, Experiment(30, "coupled", t1), damped);
  // T2 alone: 150 m + T1's wheelbase further from the deck.
  const fs::path f = s.Write("probe.toml", Experiment(30, "coupled", t1));
  const double spread = [&] {
    const StudyModel m = LoadStudy(f, {}, damped);
    double lo = 0, hi = 0;
    for (const auto& t : m.vehicle->tyres()) hi = std::max(hi, t.point.x), lo = std::min(lo, t.point.x);
    return hi - lo;
  }();
  const TimeHistory two = RunIt(s, Experiment(30 + 150 + spread, "coupled", Entry("T2", 0, 0.60)), damped);
  const auto [err, n] = SumError(both, one, two);
  EXPECT_GE(n, 10);
  EXPECT_LT(err, 1e-9);  // the first truck's wake when the second arrives: e^-25 of its response (measured 1.1e-12)
  // Close together they interact: the coupled group is no longer the sum (> 0.1 %).
  const std::string near = Entry("T2", 0, 0.60, "gap = \"5 m\"");
  const TimeHistory both_near = RunIt(s, Experiment(30, "coupled", t1 + near), damped);
  const TimeHistory two_near = RunIt(s, Experiment(30 + 5 + spread, "coupled", Entry("T2", 0, 0.60)), damped);
  EXPECT_GT(SumError(both_near, one, two_near).first, 1e-3);
}

TEST(TrafficSuperposition, VehiclesOnOneSpotOfOneLaneAreALocatedError) {
  Scratch s("vbi_traffic");
  const fs::path f = s.Write("e.toml", Experiment(30, "coupled", Entry("T1", 0, 0.6) + Entry("T2", 0, 0.6)));
  try {
    LoadStudy(f);
    FAIL() << "two trucks on one spot were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traffic[1] (T2): its axles (0.00 to"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in the same lane"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vbi

// section_forces_test.cpp — the girder's section forces against the continuous beam's closed
// forms (three-moment equation), reactions against the loads, the modal form's recovery
// against the FE form's, and the deck acceleration against the deflection's second
// derivative, in crossings of the Brushy Creek study.
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/girder_responses.hpp"
#include "vbi/bridge/modal_bridge.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"
#include "vbi/study/study.hpp"
#include "verification/benchmarks/three_moment.hpp"

namespace vbi {
namespace {

namespace bm = benchmarks;
const char* kThreeSpan = VBI_SOURCE_DIR "/bridges/uniform_three_span.toml";
const char* kBrushy = VBI_SOURCE_DIR "/bridges/brushy_creek.toml";
const char* kStudy = VBI_SOURCE_DIR "/experiments/brushy_creek.toml";

std::vector<bm::StaticSpan> Spans(const BridgeSpec& b) {
  std::vector<bm::StaticSpan> s;
  for (const SpanSpec& sp : b.spans) s.push_back({sp.length, sp.EI});
  return s;
}

// The closed forms themselves: a single span (P a b / L, reactions P b/L, P a/L) and the
// statics of a three-span beam (reactions sum to P, moment balance about the start).
TEST(ThreeMomentBenchmark, SingleSpanAndStatics) {
  const std::vector<bm::StaticSpan> one = {{10.0, 1e8}};
  EXPECT_NEAR(bm::ContinuousBeamMoment(one, 1000.0, 3.0, 3.0), 1000.0 * 3 * 7 / 10, 1e-9);
  const auto R1 = bm::ContinuousBeamReactions(one, 1000.0, 3.0);
  EXPECT_NEAR(R1[0], 700.0, 1e-9);
  EXPECT_NEAR(R1[1], 300.0, 1e-9);
  const std::vector<bm::StaticSpan> three = {{10.0, 1e8}, {12.0, 2e8}, {10.0, 1e8}};
  const auto R = bm::ContinuousBeamReactions(three, 1000.0, 15.0);
  EXPECT_NEAR(std::accumulate(R.begin(), R.end(), 0.0), 1000.0, 1e-9);
  EXPECT_NEAR(R[1] * 10 + R[2] * 22 + R[3] * 32, 1000.0 * 15.0, 1e-8);
  EXPECT_NEAR(bm::ContinuousBeamMoment(three, 1000.0, 15.0, 0.0), 0.0, 1e-9);
}

// Hermite elements are nodally exact for a uniform beam under point forces, and the free
// body inside an element is exact statics: moment, shear and reactions of the static FE
// recovery equal the three-moment solution to round-off, loads at and between nodes, for
// every section (supports, midspans, quarter points inside elements).
void CheckStaticAgainstThreeMoment(const BridgeSpec& b) {
  const FeGirder fe(b);
  const auto spans = Spans(b);
  const double L = fe.length();
  std::vector<ResponseSection> secs = DefaultSections(fe.support_stations());
  for (int k = 1; k < 12; ++k) secs.push_back({"q" + std::to_string(k), L * (k + 0.37) / 12.4});
  const GirderResponses rec(fe, secs);
  const double P = 100e3;
  double worst_m = 0, worst_v = 0, worst_r = 0;
  for (double xP : {0.113 * L, 0.25 * L, 0.5 * L, 0.61 * L, 0.9 * L, b.spans[0].length / 2}) {
    GirderResponseValues v;
    rec.Static({{xP, P}}, v);
    for (std::size_t i = 0; i < secs.size(); ++i) {
      const double x = secs[i].station;
      worst_m = std::max(worst_m, std::abs(v.moment[i] - bm::ContinuousBeamMoment(spans, P, xP, x)));
      if (std::abs(x - xP) < 1e-6) continue;  // the shear jumps under the load
      const double eps = 1e-7 * L;
      if (std::isfinite(v.shear_right[i]) && x + eps < L)
        worst_v = std::max(worst_v, std::abs(v.shear_right[i] - bm::ContinuousBeamShear(spans, P, xP, x + eps)));
      if (std::isfinite(v.shear_left[i]) && x - eps > 0)
        worst_v = std::max(worst_v, std::abs(v.shear_left[i] - bm::ContinuousBeamShear(spans, P, xP, x - eps)));
    }
    const auto R = bm::ContinuousBeamReactions(spans, P, xP);
    for (std::size_t k = 0; k < R.size(); ++k) worst_r = std::max(worst_r, std::abs(v.reaction[k] - R[k]));
    EXPECT_NEAR(std::accumulate(v.reaction.begin(), v.reaction.end(), 0.0), P, 1e-9 * P);
  }
  // Round-off of K⁻¹ on this mesh: 1e-9 of P·L and of P (measured ~1e-11).
  EXPECT_LT(worst_m, 1e-9 * P * L) << b.name;
  EXPECT_LT(worst_v, 1e-6 * P) << b.name;  // eps = 1e-7 L beside the section: V is linear in x there
  EXPECT_LT(worst_r, 1e-9 * P) << b.name;
}

TEST(SectionForces, StaticMomentShearReactionsMatchThreeMoment) {
  CheckStaticAgainstThreeMoment(LoadBridgeFile(kThreeSpan));
  CheckStaticAgainstThreeMoment(LoadBridgeFile(kBrushy));
}

// The default sections: supports and midspans, named A1 M1 P1 M2 P2 M3 A2.
TEST(SectionForces, DefaultSections) {
  const auto s = DefaultSections({0.0, 10.0, 25.0, 35.0});
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s[0].name, "A1");
  EXPECT_EQ(s[1].name, "M1");
  EXPECT_DOUBLE_EQ(s[3].station, 17.5);
  EXPECT_EQ(s[4].name, "P2");
  EXPECT_EQ(s[6].name, "A2");
  const FeGirder fe(LoadBridgeFile(kBrushy));
  EXPECT_THROW(GirderResponses(fe, {{"x", -1.0}}), InputError);
  EXPECT_THROW(GirderResponses(fe, {{"x", 1.0}, {"x", 2.0}}), InputError);
}

RunOutcome RunStudyRun(const std::string& run, const std::string& form) {
  StudyOverrides o;
  o.only_runs = {run};
  o.bridge_form = form;
  const StudyModel m = LoadStudy(kStudy, o);
  return RunOne(m, m.experiment.runs.front());
}

double Col(const TimeHistory& h, int r, const std::string& c) {
  const int k = h.Find(c);
  EXPECT_GE(k, 0) << c;
  return k < 0 ? NAN : h.at(r, k);
}

// Dynamic balance: for any state that satisfies M ü + C u̇ + K u = f at the free coordinates
// (what the integrators produce), the reactions balance the loads minus the girder's
// d'Alembert forces, Σ R = Σ P − ∫ m (ẅ + a0 ẇ) dx (stiffness-proportional damping has no
// resultant), and the moments of the two elements meeting at a section agree.
TEST(SectionForces, DynamicBalanceWithInertiaAndDamping) {
  BridgeSpec b = LoadBridgeFile(kBrushy);
  const FeGirder fe(b);
  std::vector<ResponseSection> secs = DefaultSections(fe.support_stations());
  const GirderResponses rec(fe, secs);
  const int n = fe.ndof();
  const Eigen::VectorXd q = Eigen::VectorXd::Random(n) * 1e-3, qd = Eigen::VectorXd::Random(n) * 1e-2;
  const std::vector<PointForce> loads = {{7.3, 40e3}, {21.0, 90e3}, {fe.length() / 3, 55e3}};
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (const auto& p : loads) f += fe.PointLoad(p.x, p.P);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Mf(fe.M());
  const Eigen::VectorXd qdd = Mf.solve(f - fe.K() * q - fe.C() * qd);
  GirderResponseValues v;
  rec.Dynamic(q, qd, qdd, loads, v);
  // ∫ m (ẅ + a0 ẇ) dx: Simpson on each element (the field is cubic there: exact).
  const Eigen::VectorXd acc = qdd + fe.rayleigh_a0() * qd;
  double inertia = 0;
  for (int e = 0; e < fe.elements(); ++e) {
    const auto& el = fe.element(e);
    const double x0 = el.x0 + 1e-12, x1 = el.x0 + el.h - 1e-12;
    inertia += el.m * el.h / 6 *
               (fe.Deflection(acc, x0) + 4 * fe.Deflection(acc, 0.5 * (x0 + x1)) + fe.Deflection(acc, x1));
  }
  double P = 0;
  for (const auto& p : loads) P += p.P;
  const double sumR = std::accumulate(v.reaction.begin(), v.reaction.end(), 0.0);
  EXPECT_NEAR(sumR, P - inertia, 1e-8 * std::abs(inertia) + 1e-6 * P) << "inertia " << inertia << " N";
  EXPECT_GT(std::abs(inertia), 0.1 * P);  // the test state is genuinely dynamic
  // Moment continuity at the interior supports, left vs right element.
  for (std::size_t i = 0; i < secs.size(); ++i) {
    if (!rec.at_interior_support(static_cast<int>(i))) continue;
    // moment[i] comes from the right element; the left one must agree: recompute with a
    // section a hair to the left.
    const GirderResponses left(fe, {{"l", secs[i].station - 1e-9}});
    GirderResponseValues vl;
    left.Dynamic(q, qd, qdd, loads, vl);
    EXPECT_NEAR(vl.moment[0], v.moment[i], 1e-6 * P * fe.length()) << secs[i].name;
  }
}

// In a crossing: the deck acceleration column against the second difference of the
// deflection column, and the modal form's section forces against the FE form's.
TEST(SectionForces, CrossingAccelerationAndModalAgreement) {
  const RunOutcome fe = RunStudyRun("N_30mph_coupled", "fe");
  const TimeHistory& h = fe.history;
  // Acceleration vs the second central difference of the deflection at M1 (rows 1 ms apart).
  const int ct = 0;
  double worst = 0, scale = 0;
  for (int r = 1; r + 1 < h.nrows(); ++r) {
    const double dt = h.at(r + 1, ct) - h.at(r, ct);
    const double d2 = (Col(h, r + 1, "M1_defl") - 2 * Col(h, r, "M1_defl") + Col(h, r - 1, "M1_defl")) / (dt * dt);
    const double a = Col(h, r, "M1_accel");  // SI: m, m/s²
    worst = std::max(worst, std::abs(d2 - a));
    scale = std::max(scale, std::abs(a));
  }
  ASSERT_GT(scale, 0);
  // Newmark's average acceleration: the second difference of w equals the mean of the
  // neighbouring accelerations (a_{n−1} + 2a_n + a_{n+1})/4, so the two differ by O(dt²ä).
  EXPECT_LT(worst, 0.1 * scale) << "max |a| " << scale << " m/s^2";

  // Modal form (10 modes, mode acceleration) vs FE: peak pier moment and midspan moment.
  const RunOutcome mo = RunStudyRun("N_30mph_coupled", "modal");
  for (const char* loc : {"P1", "M1", "M2"}) {
    const ResponsePeak* a = fe.responses.Find("moment", loc);
    const ResponsePeak* b = mo.responses.Find("moment", loc);
    ASSERT_TRUE(a && b) << loc;
    EXPECT_NEAR(b->peak_dynamic, a->peak_dynamic, 0.03 * std::abs(a->peak_dynamic)) << loc;
    EXPECT_DOUBLE_EQ(b->peak_static, a->peak_static) << loc;  // both from the FE statics
    EXPECT_GT(a->daf, 0.9);
    EXPECT_LT(a->daf, 2.0);
  }
  // Hogging over the pier, sagging at midspan.
  EXPECT_LT(fe.responses.Find("moment", "P1")->peak_static, 0);
  EXPECT_GT(fe.responses.Find("moment", "M1")->peak_static, 0);
}

}  // namespace
}  // namespace vbi

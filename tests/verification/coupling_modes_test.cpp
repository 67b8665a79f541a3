// coupling_modes_test.cpp — the girder load fraction α < 1 and the `forces-only` coupling,
// each against an answer computed without the solver's coupling code.
//
//  * Load fraction: a single-axle sprung mass crawls (0.1 m/s) COUPLED over a two-span
//    continuous girder (20 + 25 m, damped 5 % so the entry transient dies out) with α = 0.6.
//    Quasi-statically the girder deflection at every gauge is α × the three-moment deflection
//    under the full tyre load at the tyre's station (benchmarks/three_moment.hpp), and the
//    tyre still carries the full static load (α shares the force with the girder; it does not
//    scale the tyre).
//  * forces-only: the Brushy Creek truck over pattern N at 30 mph (three boards on span 1),
//    from the shipped experiment, FE girder. (1) The tyres ride the UNDEFLECTED profile: their
//    forces equal, to round-off, those of the same vehicle on the same profile with the bridge
//    moved out of reach (rigid ground). (2) The girder carries the recorded dynamic tyre
//    forces: its gauges equal, to round-off, an independent dense Newmark integration (written
//    here) of M ẅ + C ẇ + K w = Σ_i N(x_i)ᵀ α P_i(t) with the recorded P_i — the same scheme
//    and step, so the only difference is round-off.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/study/study.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/benchmarks/three_moment.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

// ------------------------------------------------------------------------- load fraction

constexpr double kAlpha = 0.6;          // girder load fraction of this test
constexpr double kCrawlSpeed = 0.1;     // [m/s]: speed parameter πV/(ω1 L) ≈ 5e-4
constexpr double kSpan1 = 20.0, kSpan2 = 25.0;
constexpr double kEI = 35e9 * 1.3901;   // [N·m²]
constexpr double kMassPerLength = 18358.0;

BridgeSpec TwoSpans() {
  BridgeSpec s;
  s.name = "two spans";
  s.spans = {{kSpan1, kEI, kMassPerLength, 16}, {kSpan2, kEI, kMassPerLength, 20}};
  s.damping_ratio = 0.05;
  s.girder_load_fraction = kAlpha;  // informative: the Crossing's load_fraction is what acts
  return s;
}

VehicleModel OneAxle() {
  RigidBody b;
  b.name = "mass";
  b.mass = 5750.0;
  b.dofs = {BodyDof::kBounce};
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {0, 0.0, 0.0};
  t.stiffness = 1595e3;
  return VehicleModel("one axle", {b}, {}, {t});
}

struct CrawlResult {
  double rel_error = 0;        // max |w − α w_3M| / max |α w_3M| over gauges and times on deck
  double rel_error_full = 0;   // the same against the FULL-load deflection (α ignored)
  double rel_error_alpha2 = 0; // the same against α² w_3M (α applied twice)
  double tyre_rel = 0;         // max |P − P_s| / P_s
};

CrawlResult Crawl(double alpha) {
  const FeGirder fe(TwoSpans());
  const VehicleModel veh = OneAxle();
  const test::FlatRoad road;
  const double L = kSpan1 + kSpan2;
  Crossing c = test::BaseCrossing(veh, fe, road, kCrawlSpeed, 0.0, L / kCrawlSpeed);
  c.load_fraction = alpha;
  c.coupling = Coupling::kCoupled;
  c.gauge_names = {"g1", "g2", "g3"};
  c.gauge_stations = {0.4 * kSpan1, kSpan1 + 0.3 * kSpan2, kSpan1 + 0.7 * kSpan2};
  NewmarkOptions o;
  o.dt = 5e-3;  // average acceleration: unconditionally stable; the crawl is quasi-static
  o.output_every = 20;
  const TimeHistory h = RunNewmark(c, o);
  const double P = veh.StaticTyreLoads()(0);
  const std::vector<benchmarks::StaticSpan> spans{{kSpan1, kEI}, {kSpan2, kEI}};
  const int tc = h.layout.time, pc = h.layout.tyre_force.at(0);
  double e = 0, ef = 0, e2 = 0, peak = 0, tyre = 0;
  for (int r = 0; r < h.nrows(); ++r) {
    const double t = h.at(r, tc), x = kCrawlSpeed * t;
    // Skip the first 2 s on the deck (entry transient, 5 % damped at 4+ Hz: gone in < 1 s).
    if (t < 2.0) continue;
    tyre = std::max(tyre, std::abs(h.at(r, pc) - P) / P);
    for (std::size_t g = 0; g < c.gauge_names.size(); ++g) {
      const double w = h.at(r, h.layout.gauge_deflection.at(g));
      const double full = benchmarks::ContinuousBeamDeflection(spans, P, x, c.gauge_stations[g]);
      e = std::max(e, std::abs(w - alpha * full));
      ef = std::max(ef, std::abs(w - full));
      e2 = std::max(e2, std::abs(w - alpha * alpha * full));
      peak = std::max(peak, std::abs(alpha * full));
    }
  }
  return {e / peak, ef / peak, e2 / peak, tyre};
}

// Measured (α = 0.6 and α = 1): 5.4e-5 of the peak for both — the remaining
// quasi-static lag of a 5 %-damped girder at speed parameter 5e-4, the interaction (the tyre
// deflects with the girder: P changes by kt·Δw, ~1e-4) and the FE bending error of 16–20
// cubic elements (exact at the nodes for point loads at nodes, ~1e-5 between). Bound
// kCrawlTol ≈ 4× measured. α ignored (girder carries the full load) misses by 2/3 = 67 %,
// α applied twice by 40 %.
constexpr double kCrawlTol = 2e-4;
// The tyre carries its full static load to within the interaction (kt·Δw/P: measured
// 1.6e-8 / 2.7e-8 for α = 0.6 / 1; bound 1e-7, ≈ 4×); a solver that scaled the TYRE force by α would be 40 % off.
constexpr double kCrawlTyreTol = 1e-7;

TEST(coupling_modes, LoadFractionScalesTheStaticDeflectionOfACrawlingVehicle) {
  const CrawlResult a = Crawl(kAlpha);
  const CrawlResult one = Crawl(1.0);
  std::printf("[measured] crawl, α = %.2f: %.3e of peak (vs full load %.3e, vs α² %.3e), tyre "
              "%.3e; α = 1: %.3e, tyre %.3e\n",
              kAlpha, a.rel_error, a.rel_error_full, a.rel_error_alpha2, a.tyre_rel, one.rel_error,
              one.tyre_rel);
  EXPECT_LT(a.rel_error, kCrawlTol);
  EXPECT_LT(one.rel_error, kCrawlTol);
  EXPECT_LT(a.tyre_rel, kCrawlTyreTol);
  EXPECT_LT(one.tyre_rel, kCrawlTyreTol);
  // The check can see the mutations.
  EXPECT_GT(a.rel_error_full, 100 * kCrawlTol);
  EXPECT_GT(a.rel_error_alpha2, 100 * kCrawlTol);
}

// --------------------------------------------------------------------------- forces-only

const StudyModel& BrushyCreekFe() {
  static const StudyModel m = [] {
    StudyOverrides o;
    o.bridge_form = "fe";
    return LoadStudy(VBI_SOURCE_DIR "/experiments/brushy_creek.toml", o);
  }();
  return m;
}

struct Recorded {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> P, w;  // every step
};

Recorded RunRecorded(const Crossing& c, double dt) {
  Recorded r;
  NewmarkOptions o;
  o.dt = dt;
  o.record = false;
  o.on_step = [&r](double t, const Eigen::VectorXd&, const Eigen::VectorXd&,
                   const Eigen::VectorXd& w, const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    r.t.push_back(t);
    r.P.push_back(P);
    r.w.push_back(w);
  };
  RunNewmark(c, o);
  return r;
}

// Independent Newmark (β = 1/4, γ = 1/2, dense) of the girder under the recorded tyre forces
// as moving loads α P_i at the tyres' deck stations (N(x)ᵀ: the girder's consistent loads).
std::vector<Eigen::VectorXd> GirderUnderRecordedForces(const Crossing& c, const Recorded& rec,
                                                       double dt) {
  const Structure& br = *c.bridge;
  const int n = br.ndof();
  const Eigen::MatrixXd M(br.M()), C(br.C()), K(br.K());
  const double a0 = 4 / (dt * dt), a1 = 2 / dt, a2 = 4 / dt;
  const Eigen::LDLT<Eigen::MatrixXd> keff(K + a0 * M + a1 * C);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n), v = w, a = w;
  std::vector<Eigen::VectorXd> out{w};
  ShapeRow row;
  for (std::size_t k = 1; k < rec.t.size(); ++k) {
    const double t = rec.t[k];
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < c.vehicle->ntyres(); ++i) {
      const double x = c.TyreStation(i, t) - c.bridge_start;
      if (!(x > 0 && x < br.length())) continue;
      br.Shape(x, 0.0, row);
      for (int j = 0; j < row.size(); ++j) f(row.idx(j)) += row.N(j) * c.load_fraction * rec.P[k](i);
    }
    const Eigen::VectorXd wn =
        keff.solve(f + M * (a0 * w + a2 * v + a) + C * (a1 * w + v));
    const Eigen::VectorXd an = a0 * (wn - w) - a2 * v - a;
    v += 0.5 * dt * (a + an);
    a = an;
    w = wn;
    out.push_back(w);
  }
  return out;
}

double MaxAbsDiff(const std::vector<Eigen::VectorXd>& x, const std::vector<Eigen::VectorXd>& y,
                  double* scale) {
  double d = 0, s = 0;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
    d = std::max(d, (x[k] - y[k]).cwiseAbs().maxCoeff());
    s = std::max(s, y[k].cwiseAbs().maxCoeff());
  }
  if (scale) *scale = s;
  return d;
}

// Both comparisons are the same arithmetic done twice (tyres: the same vehicle algebra with
// the girder out of the loop; girder: the same Newmark scheme) — round-off only. Measured:
// tyre forces 0 (bit-identical), girder 5.6e-13 (relative to the largest value). Bound 1e-9: far above
// round-off (~1e-13 after 14 000 steps), far below what the mutations do: coupled instead of
// forces-only moves the tyre forces by 7.7e-2, one-way moves the girder by 0.71.
constexpr double kRoundOffTol = 1e-9;

TEST(coupling_modes, ForcesOnlyTyresRideTheUndeflectedProfileAndLoadTheGirder) {
  const StudyModel& m = BrushyCreekFe();
  const RunSpec* spec = m.experiment.Run("N_30mph_forces-only");
  ASSERT_NE(spec, nullptr);
  const Crossing c = MakeCrossing(m, *spec);
  ASSERT_EQ(c.coupling, Coupling::kForcesOnly);
  ASSERT_LT(c.load_fraction, 1.0);  // 68 %: α < 1 here too
  const double dt = m.experiment.solver.time_step;
  const Recorded fo = RunRecorded(c, dt);

  // (1) Rigid ground: the bridge out of reach, everything else the same.
  Crossing rigid = c;
  rigid.bridge_start = 1e5;
  rigid.gauge_names.clear();
  rigid.gauge_stations.clear();
  rigid.gauge_instruments.clear();
  const Recorded rg = RunRecorded(rigid, dt);
  double Pscale = 0;
  const double dP = MaxAbsDiff(fo.P, rg.P, &Pscale);

  // (2) The girder under the recorded forces.
  const std::vector<Eigen::VectorXd> w_ref = GirderUnderRecordedForces(c, fo, dt);
  double wscale = 0;
  const double dw = MaxAbsDiff(fo.w, w_ref, &wscale);

  // Mutations: coupled (tyres on the deflected deck) changes the tyre forces; one-way (the
  // girder under the STATIC loads) changes the girder.
  Crossing coupled = c;
  coupled.coupling = Coupling::kCoupled;
  const double dP_coupled = MaxAbsDiff(RunRecorded(coupled, dt).P, rg.P, nullptr);
  Crossing oneway = c;
  oneway.coupling = Coupling::kOneWay;
  const double dw_oneway = MaxAbsDiff(RunRecorded(oneway, dt).w, w_ref, nullptr);

  std::printf("[measured] forces-only N 30 mph: tyres vs rigid ground %.3e of %.4g N, girder vs "
              "recorded-force Newmark %.3e of %.4g; mutations: coupled tyres %.3e, one-way "
              "girder %.3e\n",
              dP / Pscale, Pscale, dw / wscale, wscale, dP_coupled / Pscale, dw_oneway / wscale);
  EXPECT_LT(dP / Pscale, kRoundOffTol);
  EXPECT_LT(dw / wscale, kRoundOffTol);
  EXPECT_GT(dP_coupled / Pscale, 1e3 * kRoundOffTol);
  EXPECT_GT(dw_oneway / wscale, 1e3 * kRoundOffTol);
}

}  // namespace
}  // namespace vbi

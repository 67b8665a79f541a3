// moving_force_test.cpp — a constant force crossing a simply supported beam: the Newmark
// crossing (FE girder and its modal reduction) against Frýba's series solution
// (tests/verification/benchmarks/fryba_moving_force.hpp).
//
// The moving force is a one-tyre "vehicle" in ONE-WAY coupling: one body (bounce only) of
// mass m0 with one tyre at x = 0 and no links, on a flat road. One-way coupling makes the
// girder carry exactly the static tyre load m0 g at the tyre's station, whatever the
// vehicle does (and on a flat road it does nothing). The tyre reaches the deck start at
// t = 0 (front_start = bridge_start = 0), which is Frýba's time origin; the force leaves at
// T = L/V and the beam then vibrates freely. Deflection: positive DOWN in both.
//
// Beam and speed: the Yang–Yau data (L 25 m, E 35 GPa, I 1.3901 m⁴, 18358 kg/m), no
// damping, V = 25 m/s (Frýba's speed parameter α = 0.12) and a faster crossing at α = 0.5,
// where the free vibration after the exit is large.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/modal_bridge.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/benchmarks/fryba_moving_force.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kL = 25.0;               // span [m]
constexpr double kEI = 35e9 * 1.3901;     // [N·m²]
constexpr double kMass = 18358.0;         // [kg/m]
constexpr double kM0 = 5750.0;            // mass of the "vehicle" [kg]: force m0 g
constexpr double kFreeVibration = 0.5;    // simulated time after the exit [s]

BridgeSpec SimpleSpan(int elements) {
  BridgeSpec s;
  s.name = "simply supported";
  s.spans = {{kL, kEI, kMass, elements}};
  s.damping_ratio = 0.0;
  s.gauges = {{"mid", kL / 2}};
  return s;
}

// One body with bounce only and one tyre under its c.g.: static tyre load m0 g.
VehicleModel PointForceVehicle() {
  RigidBody b;
  b.name = "mass";
  b.mass = kM0;
  b.dofs = {BodyDof::kBounce};
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {0, 0.0, 0.0};
  t.stiffness = 1e6;
  return VehicleModel("point force", {b}, {}, {t});
}

struct Comparison {
  double max_error_on = 0;     // max |w − w_ref| while the force is on the span [m]
  double max_error_after = 0;  // max |w − w_ref| in the free vibration after it left [m]
  double peak_ref = 0;         // max |w_ref| [m]
  double max_error() const { return std::max(max_error_on, max_error_after); }
  double rel_on() const { return max_error_on / peak_ref; }
  double rel() const { return max_error() / peak_ref; }
};

// Runs the crossing and compares the midspan gauge with Frýba's series (`terms` modes).
Comparison RunMovingForce(const Structure& bridge, double speed, double dt, int terms) {
  const VehicleModel veh = PointForceVehicle();
  const test::FlatRoad road;
  // bridge_start 0: the force enters the deck at t = 0.
  Crossing c = test::BaseCrossing(veh, bridge, road, speed, 0.0, kL / speed + kFreeVibration);
  c.coupling = Coupling::kOneWay;
  c.gauge_names = {"mid"};
  c.gauge_stations = {kL / 2};
  NewmarkOptions o;
  o.dt = dt;
  const TimeHistory h = RunNewmark(c, o);

  const benchmarks::MovingForceBeam beam{kL, kEI, kMass, 0.0};
  const double P = veh.StaticTyreLoads()(0);
  EXPECT_NEAR(P, kM0 * unit::kGravity, 1e-9 * P);
  const int tc = h.layout.time, gc = h.Find("mid_defl");
  Comparison out;
  for (int r = 0; r < h.nrows(); ++r) {
    const double t = h.at(r, tc);
    const double ref = benchmarks::MovingForceDeflection(beam, P, speed, kL / 2, t, terms);
    double& e = t <= kL / speed ? out.max_error_on : out.max_error_after;
    e = std::max(e, std::abs(h.at(r, gc) - ref));
    out.peak_ref = std::max(out.peak_ref, std::abs(ref));
  }
  return out;
}

double SpeedFor(double alpha) {
  const benchmarks::MovingForceBeam beam{kL, kEI, kMass, 0.0};
  return alpha / benchmarks::SpeedParameter(beam, 1.0);
}

TEST(moving_force, FeGirderMatchesFrybaSeries) {
  // 20 Hermite elements against the 50-term series (exact to ~3e-6 of the static value).
  // While the force is on the span the response is mostly quasi-static, which Newmark gets
  // right at any Δt; what is left is the phase error of the free vibration the entry starts,
  // (ωΔt)²/12 per radian, largest for modes 3 and 5 (ω5 Δt = 0.16 at Δt = 0.25 ms: after
  // 1.5 s its phase is off by ~2 rad, but its amplitude is only ~1.5e-8 m), plus the FE
  // frequency error of the higher modes (~(λh)⁴/1440). Measured at Δt = 0.25 ms:
  // on the span 6.4e-5 / 6.9e-5 of the peak (α 0.12 / 0.5), overall 1.3e-4 / 2.4e-4.
  // Bounds: 2e-4 on the span, 5e-4 overall (≈ 2× measured; 0.05 % of the peak deflection,
  // far below anything physical in a crossing).
  constexpr double kOnSpanTol = 2e-4;
  constexpr double kOverallTol = 5e-4;
  const FeGirder fe(SimpleSpan(20));
  const double w_static =
      benchmarks::StaticMidspanDeflection({kL, kEI, kMass, 0.0}, kM0 * unit::kGravity);
  for (double speed : {25.0, SpeedFor(0.5)}) {
    const Comparison e = RunMovingForce(fe, speed, 2.5e-4, 50);
    std::printf("[measured] FE 20 el, V = %.2f m/s, dt 0.25 ms: |w - w_Fryba| on span %.3e, "
                "overall %.3e of peak %.4e m (DAF %.3f)\n",
                speed, e.rel_on(), e.rel(), e.peak_ref, e.peak_ref / w_static);
    EXPECT_LT(e.rel_on(), kOnSpanTol) << "V = " << speed << " m/s";
    EXPECT_LT(e.rel(), kOverallTol) << "V = " << speed << " m/s";
    // The reference itself is dynamic but of the static order, P L³/(48 EI).
    EXPECT_GT(e.peak_ref, w_static);
  }
}

TEST(moving_force, ModalBridgeMatchesFrybaSeriesOfTheSameModes) {
  // 10 FE modes (40 elements) against the 10-term series: the truncation is the same on
  // both sides, so the difference is again the Newmark phase error of modes 3–9 and the FE
  // frequency error of modes 9–10 (2.6e-4 for mode 10: ~1 rad after 1.5 s, on an amplitude
  // of 1e-10 m). Measured at Δt = 0.25 ms: on the span 7.3e-5 / 7.5e-5, overall 1.4e-4 /
  // 2.6e-4 of the peak. Bounds as for the FE girder.
  constexpr double kOnSpanTol = 2e-4;
  constexpr double kOverallTol = 5e-4;
  const ModalBridge modal(FeGirder(SimpleSpan(40)), 10);
  for (double speed : {25.0, SpeedFor(0.5)}) {
    const Comparison e = RunMovingForce(modal, speed, 2.5e-4, 10);
    std::printf("[measured] modal 10, V = %.2f m/s, dt 0.25 ms: |w - w_Fryba(10)| on span "
                "%.3e, overall %.3e of peak\n", speed, e.rel_on(), e.rel());
    EXPECT_LT(e.rel_on(), kOnSpanTol) << "V = " << speed << " m/s";
    EXPECT_LT(e.rel(), kOverallTol) << "V = " << speed << " m/s";
  }
}

TEST(moving_force, ErrorFallsAtSecondOrderInTimeStep) {
  // Average acceleration is second order: halving Δt divides the error by 4 — once ωΔt is
  // small for every mode that carries response. With 10 modes the poorly resolved modes 5–9
  // hide it (measured orders 1.4–1.8 at Δt = 2 ... 0.5 ms), so this uses the 3 lowest modes
  // against the 3-term series, at α = 0.5 (large free vibration), Δt = 1, 0.5, 0.25 ms
  // (ω3 Δt = 0.23 ... 0.06). Measured observed orders 1.98 and 2.01; accepted [1.9, 2.1].
  constexpr double kOrderMin = 1.9, kOrderMax = 2.1;
  const ModalBridge modal(FeGirder(SimpleSpan(40)), 3);
  const double speed = SpeedFor(0.5);
  std::vector<double> err;
  for (double dt : {1e-3, 5e-4, 2.5e-4}) err.push_back(RunMovingForce(modal, speed, dt, 3).max_error());
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    std::printf("[measured] moving force, 3 modes: error %.3e -> %.3e m, observed order %.3f\n",
                err[i - 1], err[i], order);
    EXPECT_GT(order, kOrderMin);
    EXPECT_LT(order, kOrderMax);
  }
}

// ------------------------------------------------------------------------- damped girder
// Frýba's series with modal damping: ζ_j per mode (fryba_moving_force.hpp). The crossing is
// the fast one (α = 0.5) followed by 0.5 s of free vibration, where damping shows most: the
// first mode's free vibration decays by e^{−ζω1·0.5 s} = 0.77 at ζ = 2 %.
//  * Rayleigh (C = a0 M + a1 K, ratio ζ at f1 and f3): ζ_j = ζ(9/j² + j²)/10 for the SS beam.
//  * modal (FE: C = MΦ diag(2ζω) ΦᵀM; modal form: C = diag(2ζω)): ζ_j = ζ.
// The mutation "C = ζω instead of 2ζω" (or a0, a1 half as large) halves every ζ_j: the test
// computes that series too and requires it to miss by kMutationMargin × the bound.
constexpr double kZeta = 0.02;
constexpr double kMutationMargin = 5.0;

BridgeSpec DampedSpan(int elements, const char* kind) {
  BridgeSpec s = SimpleSpan(elements);
  s.damping_kind = kind;
  s.damping_ratio = kZeta;  // Rayleigh: at f1 and f3 (rayleigh_freqs_hz not given)
  return s;
}

struct DampedComparison {
  double rel = 0;          // max |w − w_ref| at L/2 and L/4 / max |w_ref(L/2)| over the run
  double rel_mutated = 0;  // the same against the series with every ζ_j halved
};

// Runs the one-way crossing (Newmark Δt or, if dt == 0, CVODE at rtol 1e-9 with outputs every
// 0.25 ms) and compares midspan and quarter point with the damped series of zetas.size() modes.
DampedComparison RunDampedMovingForce(const Structure& bridge, double dt,
                                      const std::vector<double>& zetas) {
  const VehicleModel veh = PointForceVehicle();
  const test::FlatRoad road;
  const double speed = SpeedFor(0.5);
  Crossing c = test::BaseCrossing(veh, bridge, road, speed, 0.0, kL / speed + kFreeVibration);
  c.coupling = Coupling::kOneWay;
  c.gauge_names = {"mid", "quarter"};  // the quarter point sees the antisymmetric mode 2
  c.gauge_stations = {kL / 2, kL / 4};
  TimeHistory h;
  if (dt > 0) {
    NewmarkOptions o;
    o.dt = dt;
    h = RunNewmark(c, o);
  } else {
    CvodeCrossingOptions o;
    o.output_dt = 2.5e-4;
    o.rtol = 1e-9;
    o.atol = 1e-13;
    h = RunCvode(c, o);
  }
  const benchmarks::MovingForceBeam beam{kL, kEI, kMass, 0.0};
  std::vector<double> half = zetas;
  for (double& z : half) z *= 0.5;
  const double P = veh.StaticTyreLoads()(0);
  const int tc = h.layout.time;
  double e = 0, em = 0, peak = 0;
  for (std::size_t g = 0; g < c.gauge_names.size(); ++g) {
    const int gc = h.layout.gauge_deflection.at(g);
    const double x = c.gauge_stations[g];
    for (int r = 0; r < h.nrows(); ++r) {
      const double t = h.at(r, tc), w = h.at(r, gc);
      const double ref = benchmarks::MovingForceDeflection(beam, P, speed, x, t, zetas);
      const double mut = benchmarks::MovingForceDeflection(beam, P, speed, x, t, half);
      e = std::max(e, std::abs(w - ref));
      em = std::max(em, std::abs(w - mut));
      if (g == 0) peak = std::max(peak, std::abs(ref));
    }
  }
  return {e / peak, em / peak};
}

// Measured at Δt = 0.25 ms (α = 0.5, ζ = 2 %), max over midspan and quarter point relative
// to the midspan peak: FE 20 el Rayleigh 3.09e-5, modal-kind 3.10e-5; modal form 10 modes
// Rayleigh 3.49e-5, modal-kind 3.50e-5; CVODE (rtol 1e-9) modal form 4.3e-7. The Newmark error
// is, as undamped, its phase error of the modes the entry starts (damping shrinks it: 2.4e-4
// undamped). Bounds ≈ 3× the largest. Halving every ζ_j misses by 9.1e-2 (900× the Newmark
// bound); Rayleigh replaced by uniform ζ misses by 1.3e-3 (13×; mode 2 at the quarter point).
constexpr double kDampedTol = 1e-4;
constexpr double kDampedCvodeTol = 1.5e-6;

TEST(moving_force, DampedFeGirderRayleighMatchesFrybaSeries) {
  const FeGirder fe(DampedSpan(20, "rayleigh"));
  const DampedComparison e =
      RunDampedMovingForce(fe, 2.5e-4, benchmarks::RayleighRatios({kL, kEI, kMass, 0.0}, kZeta, 1, 3, 20));
  // Rayleigh is not uniform damping: against the series with ζ_j = ζ for every mode (a
  // Rayleigh C built as modal damping) the run differs by `uniform` below.
  const DampedComparison u = RunDampedMovingForce(fe, 2.5e-4, std::vector<double>(20, kZeta));
  std::printf("[measured] FE 20 el, Rayleigh 2 %%: %.3e of peak (half damping: %.3e, uniform "
              "ζ: %.3e)\n", e.rel, e.rel_mutated, u.rel);
  EXPECT_LT(e.rel, kDampedTol);
  EXPECT_GT(e.rel_mutated, kMutationMargin * kDampedTol);
  EXPECT_GT(u.rel, kMutationMargin * kDampedTol);
}

TEST(moving_force, DampedFeGirderModalDampingMatchesFrybaSeries) {
  const FeGirder fe(DampedSpan(20, "modal"));
  const DampedComparison e = RunDampedMovingForce(fe, 2.5e-4, std::vector<double>(50, kZeta));
  std::printf("[measured] FE 20 el, modal damping 2 %%: %.3e of peak (half damping: %.3e)\n",
              e.rel, e.rel_mutated);
  EXPECT_LT(e.rel, kDampedTol);
  EXPECT_GT(e.rel_mutated, kMutationMargin * kDampedTol);
}

TEST(moving_force, DampedModalBridgeMatchesFrybaSeriesOfTheSameModes) {
  for (const char* kind : {"rayleigh", "modal"}) {
    const ModalBridge modal(FeGirder(DampedSpan(40, kind)), 10);
    const std::vector<double> z = std::string(kind) == "modal"
                                      ? std::vector<double>(10, kZeta)
                                      : benchmarks::RayleighRatios({kL, kEI, kMass, 0.0}, kZeta, 1, 3, 10);
    const DampedComparison e = RunDampedMovingForce(modal, 2.5e-4, z);
    std::printf("[measured] modal 10, %s 2 %%: %.3e of peak (half damping: %.3e)\n", kind, e.rel,
                e.rel_mutated);
    EXPECT_LT(e.rel, kDampedTol) << kind;
    EXPECT_GT(e.rel_mutated, kMutationMargin * kDampedTol) << kind;
  }
}

TEST(moving_force, DampedModalBridgeCvodeMatchesFrybaSeries) {
  // CVODE reads the damping through Structure::C() in its own right-hand side.
  const ModalBridge modal(FeGirder(DampedSpan(40, "modal")), 10);
  const DampedComparison e = RunDampedMovingForce(modal, 0.0, std::vector<double>(10, kZeta));
  std::printf("[measured] modal 10, modal damping 2 %%, CVODE: %.3e of peak (half damping: %.3e)\n",
              e.rel, e.rel_mutated);
  EXPECT_LT(e.rel, kDampedCvodeTol);
  EXPECT_GT(e.rel_mutated, kMutationMargin * kDampedCvodeTol);
}

// ----------------------------------------------------------- free decay: logarithmic decrement
// After the force leaves, the first mode vibrates freely: successive maxima of its modal
// coordinate q1 fall by δ = 2πζ1/√(1 − ζ1²) per cycle (an independent closed form, no series).
// q1 is read from the girder state each step: directly (modal form) or as φ1ᵀ M w (FE,
// φ1 the mass-normalized first mode). 2.5 s of free decay = 10 cycles at 4.09 Hz; δ is taken
// from the first and last maxima (parabolic interpolation of the peak).
// Measured |δ/δ_exact − 1| = 6.9e-6 for all four (modal form / FE, modal / Rayleigh damping:
// Rayleigh fitted at f1 gives ζ1 = ζ exactly). Bound 3e-5 (≈ 4×); the mutation C = ζω halves δ
// (−50 %), a Rayleigh fit at the wrong frequencies moves ζ1 by its own error.
constexpr double kLogDecTol = 3e-5;

double MeasuredLogDecrement(const Structure& bridge, const Eigen::VectorXd& proj) {
  const VehicleModel veh = PointForceVehicle();
  const test::FlatRoad road;
  const double speed = SpeedFor(0.5), T = kL / speed;
  Crossing c = test::BaseCrossing(veh, bridge, road, speed, 0.0, T + 2.5);
  c.coupling = Coupling::kOneWay;
  NewmarkOptions o;
  o.dt = 2.5e-4;
  o.record = false;
  std::vector<double> t, q;
  o.on_step = [&](double tt, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  const Eigen::VectorXd& w, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    if (tt > T) {
      t.push_back(tt);
      q.push_back(proj.dot(w));
    }
  };
  RunNewmark(c, o);
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < q.size(); ++i)
    if (q[i] > q[i - 1] && q[i] >= q[i + 1] && q[i] > 0) {
      const double a = q[i - 1], b = q[i], cc = q[i + 1];
      peaks.push_back(b + 0.125 * (a - cc) * (a - cc) / (2 * b - a - cc));  // parabola vertex
    }
  EXPECT_GE(peaks.size(), 9u);
  if (peaks.size() < 2) return 0;
  return std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
}

double ExactLogDecrement(double zeta) {
  return 2 * std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta);
}

TEST(moving_force, FreeDecayLogDecrementModalForm) {
  for (const char* kind : {"modal", "rayleigh"}) {
    const ModalBridge modal(FeGirder(DampedSpan(40, kind)), 10);
    Eigen::VectorXd proj = Eigen::VectorXd::Zero(modal.ndof());
    proj(0) = 1.0;
    const double d = MeasuredLogDecrement(modal, proj);
    const double exact = ExactLogDecrement(kZeta);  // Rayleigh: ζ1 = ζ by construction
    std::printf("[measured] modal form, %s: log decrement %.6f, exact %.6f (%.2e)\n", kind, d,
                exact, d / exact - 1);
    EXPECT_NEAR(d / exact, 1.0, kLogDecTol) << kind;
  }
}

TEST(moving_force, FreeDecayLogDecrementFeGirder) {
  for (const char* kind : {"modal", "rayleigh"}) {
    const FeGirder fe(DampedSpan(20, kind));
    const ModalBridge first(FeGirder(DampedSpan(20, kind)), 1);
    const Eigen::VectorXd proj = fe.M() * first.modes().col(0);  // q1 = φ1ᵀ M w
    const double d = MeasuredLogDecrement(fe, proj);
    const double exact = ExactLogDecrement(kZeta);
    std::printf("[measured] FE girder, %s: log decrement %.6f, exact %.6f (%.2e)\n", kind, d,
                exact, d / exact - 1);
    EXPECT_NEAR(d / exact, 1.0, kLogDecTol) << kind;
  }
}

}  // namespace
}  // namespace vbi

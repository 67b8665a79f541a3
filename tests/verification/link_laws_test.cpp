// link_laws_test.cpp — the nonlinear link laws (vehicle/link_laws.hpp) and wheel
// non-uniformity against closed forms, through the real crossing (Newmark's direct solve and
// CVODE), on rigid ground.
//
// The "oscillator" is a sprung mass m on a suspension link (k, no damper, + the law under
// test) on a light wheel on a stiff tyre: the wheel follows the road, so the link extension
// e = z_body − z_wheel obeys m ë + k e + F_law = −m z̈_road. A short road ramp (0.1 m/s up,
// slow enough that the wheel never leaves the road) sets it moving; from a state (e₁, ė₁)
// after the ramp the road is still, and the free motion has a closed form. The tyre's series
// compliance changes the spring by k/k_t = 1e-4.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/rigid_ground.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/link_laws.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kM = 400.0;       // sprung mass [kg]
constexpr double kK = 20e3;        // suspension [N/m]: 1.13 Hz
constexpr double kMu = 2.0;        // wheel [kg]
constexpr double kKt = 2e8;        // tyre [N/m]: wheel hop 1.6 kHz
constexpr double kCt = 12e3;       // tyre damper [N·s/m]: 30 % of critical for the wheel
constexpr double kSpeed = 10.0;    // [m/s]
constexpr double kDt = 1e-4;       // [s]

VehicleModel Oscillator(std::vector<std::shared_ptr<const LinkLaw>> laws, double m = kM,
                        double mu = kMu, double kt = kKt, double ct = kCt,
                        WheelNonuniformity nu = {}) {
  RigidBody body, wheel;
  body.name = "body";
  body.mass = m;
  body.dofs = {BodyDof::kBounce};
  wheel.name = "wheel";
  wheel.mass = mu;
  wheel.dofs = {BodyDof::kBounce};
  Link s;
  s.name = "1";
  s.kind = "suspension";
  s.a = {0, 0.0, 0.0};
  s.b = {1, 0.0, 0.0};
  s.stiffness = kK;
  s.laws = std::move(laws);
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {1, 0.0, 0.0};
  t.stiffness = kt;
  t.damping = ct;
  t.nonuniformity = nu;
  return VehicleModel("oscillator", {body, wheel}, {s}, {t});
}

struct Road {
  ProfileSpec spec;
  RoadProfile left, right;
  explicit Road(ProfileSpec s) : spec(std::move(s)), left(spec, "left", 0.0), right(spec, "right", 0.0) {}
};

// A ramp of height h rising at 0.1 m/s from station 0.5 m; the road is still after it.
constexpr double kRampRise = 0.1;  // [m/s]
ProfileSpec Ramp(double h) {
  ProfileFeature f;
  f.kind = "ramp";
  f.s0 = 0.5;
  f.length = h / kRampRise * kSpeed;
  f.height = h;
  return ProfileSpec{"ramp", "a short ramp", {f}};
}
// The time when the ramp's wheel transient has settled (20 ms after the ramp's end).
double AfterRamp(double h) { return (0.5 + h / kRampRise * kSpeed) / kSpeed + 0.02; }

// Extension e(t) and its rate of the link over a crossing (Newmark, every step).
struct Trace {
  std::vector<double> t, e, edot, P;
};
// An on_step observer (Newmark's or CVODE's) appending the link extension, its rate and the
// tyre force to `tr`.
auto Recorder(Trace& tr) {
  return [&tr](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& ud, const Eigen::VectorXd&,
               const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    tr.t.push_back(t);
    tr.e.push_back(u(0) - u(1));
    tr.edot.push_back(ud(0) - ud(1));
    tr.P.push_back(P(0));
  };
}
Trace RunTrace(const VehicleModel& v, const Road& road, double duration, double dt = kDt) {
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, duration);
  Trace tr;
  NewmarkOptions o;
  o.dt = dt;
  o.record = false;
  o.on_step = Recorder(tr);
  RunNewmark(c, o);
  return tr;
}

// Extrema of e after t0: where the direction of motion reverses (a stick at the turning
// point — e constant for some steps — counts once; changes below 1e-12 m are no motion).
std::vector<double> Extrema(const Trace& tr, double t0) {
  std::vector<double> out;
  int dir = 0;
  double last = 0;
  bool started = false;
  for (std::size_t n = 0; n < tr.t.size(); ++n) {
    if (tr.t[n] < t0) continue;
    if (!started) {
      last = tr.e[n];
      started = true;
      continue;
    }
    const double d = tr.e[n] - last;
    if (std::abs(d) < 1e-12) continue;
    const int nd = d > 0 ? 1 : -1;
    if (dir != 0 && nd != dir) out.push_back(last);
    dir = nd;
    last = tr.e[n];
  }
  if (started) out.push_back(last);  // where it came to rest (or the record ended)
  return out;
}
std::size_t IndexAt(const Trace& tr, double t) {
  std::size_t n = 0;
  while (n + 1 < tr.t.size() && tr.t[n] < t) ++n;
  return n;
}

// Den Hartog's free motion with Coulomb friction from (e1, v1): half-cycles of ω about the
// equilibrium −s·F/k shifted against the motion s; each extremum is the next start at rest;
// the motion ends at the first extremum inside |e| ≤ F/k.
std::vector<double> DenHartogExtrema(double e1, double v1, double omega, double f) {
  std::vector<double> out;
  double s = v1 > 0 ? 1.0 : -1.0;
  double eq = -s * f;
  double x = eq + s * std::hypot(e1 - eq, v1 / omega);
  for (int k = 0; k < 100; ++k) {
    out.push_back(x);
    if (std::abs(x) <= f) break;
    s = x > 0 ? -1.0 : 1.0;
    eq = -s * f;
    x = 2 * eq - x;
  }
  return out;
}

// --- Coulomb friction: Den Hartog's free decay --------------------------------------------
// Each half cycle the amplitude falls by 2F/k (so by 4F/k per cycle), about an equilibrium
// shifted by ∓F/k against the motion; the motion stops for good at the first reversal inside
// |e| ≤ F/k. Tolerance 1e-3 of the first amplitude: the tyre's series compliance (1e-4) and
// the O(Δt) timing of the stick/slip switches; achieved: see the failure output if it trips.
constexpr double kDecayTol = 1e-3;
constexpr double kOmega = 7.0710678118654755;  // √(k/m) [rad/s]
TEST(CoulombFriction, FreeDecayFallsBy4FOverKPerCycleAndSticksInsideFOverK) {
  const double h = 0.02, Fc = 20.0, f = Fc / kK;
  const VehicleModel v = Oscillator({MakeCoulombFriction(Fc)});
  const Road road(Ramp(h));
  const Trace tr = RunTrace(v, road, 6.0);
  const std::size_t n1 = IndexAt(tr, AfterRamp(h));
  const std::vector<double> expected = DenHartogExtrema(tr.e[n1], tr.edot[n1], kOmega, f);
  const std::vector<double> ext = Extrema(tr, tr.t[n1]);
  ASSERT_GE(expected.size(), 4u);
  ASSERT_GE(ext.size(), expected.size());
  const double A = std::abs(expected.front());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(ext[k], expected[k], kDecayTol * A) << "extremum " << k;
    if (k >= 2) EXPECT_NEAR(std::abs(ext[k - 2]) - std::abs(ext[k]), 4 * f, 2 * kDecayTol * A);
  }
  // Stuck for good inside |e| <= F/k: constant extension, zero rate.
  EXPECT_LE(std::abs(expected.back()), f);
  for (std::size_t n = 0; n < tr.t.size(); ++n)
    if (tr.t[n] > 5.0) {
      EXPECT_NEAR(tr.e[n], expected.back(), kDecayTol * A);
      EXPECT_LT(std::abs(tr.edot[n]), 1e-9);
    }
}

// CVODE cannot integrate a set-valued law; it uses F_c·tanh(ė/v_ε). Its error against the
// exact decay, stated: with v_ε = 1e-4 m/s (the default) the first five extrema are within
// 8.8e-5 of the first amplitude of Den Hartog's (bound 5e-4); the "stuck" state creeps (the
// regularised law has no true stick), so the last swings are not compared.
TEST(CoulombFriction, CvodeRegularisedLawErrorAgainstTheExactLaw) {
  const double h = 0.02, Fc = 20.0, f = Fc / kK;
  const VehicleModel v = Oscillator({MakeCoulombFriction(Fc)});
  const Road road(Ramp(h));
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 3.0);
  CvodeCrossingOptions o;
  o.output_dt = 2e-4;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  Trace tr;
  o.on_step = Recorder(tr);
  RunCvode(c, o);
  const std::size_t n1 = IndexAt(tr, AfterRamp(h));
  std::vector<double> expected = DenHartogExtrema(tr.e[n1], tr.edot[n1], kOmega, f);
  // The regularised law has no true stick and creeps near the end: compare the first five
  // swings (of eight).
  expected.resize(5);
  const std::vector<double> ext = Extrema(tr, tr.t[n1]);
  ASSERT_GE(ext.size(), expected.size());
  double worst = 0;
  for (std::size_t k = 0; k < expected.size(); ++k)
    worst = std::max(worst, std::abs(ext[k] - expected[k]) / std::abs(expected.front()));
  RecordProperty("cvode_regularised_extremum_error", std::to_string(worst));
  std::printf("CVODE, Coulomb regularised with v_eps = 1e-4 m/s: extrema within %.2e of the first amplitude\n", worst);
  EXPECT_LT(worst, 5e-4);  // achieved 8.8e-5
}

// Forced motion: while a link slips, friction does work F_c per unit of travel, so one
// cycle of a sinusoidal road dissipates F_c·(total travel) = 4·F_c·A for a harmonic
// extension of amplitude A. Computed from the solved forces: ∮ F de (trapezoid).
TEST(CoulombFriction, HarmonicMotionDissipatesFourFAPerCycle) {
  const double Fc = 60.0, Z = 0.01, lambda = 5.0;  // road 2 Hz at 10 m/s
  ProfileFeature f;
  f.kind = "measured";
  for (int k = 0; k <= 4000; ++k) {
    const double s = k * 0.0125;
    f.s.push_back(s);
    f.z.push_back(s < 1.0 ? 0.0 : Z * std::sin(2 * M_PI * (s - 1.0) / lambda));
  }
  const Road road(ProfileSpec{"sine", "a sinusoidal road", {f}});
  const VehicleModel v = Oscillator({MakeCoulombFriction(Fc)});
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 4.5);
  NewmarkOptions o;
  o.dt = kDt;
  const TimeHistory th = RunNewmark(c, o);
  const int cf = th.Find("S1_friction"), ce = th.Find("S1_suspension");  // SI: N, m
  ASSERT_GE(cf, 0);
  ASSERT_GE(ce, 0);
  const double T = lambda / kSpeed, t_end = th.at(th.nrows() - 1, 0), t_start = t_end - T;
  double work = 0, travel = 0, emax = -1e9, emin = 1e9;
  for (int r = 1; r < th.nrows(); ++r) {
    if (th.at(r - 1, 0) < t_start) continue;
    const double e0 = th.at(r - 1, ce), e1 = th.at(r, ce);
    const double F0 = th.at(r - 1, cf), F1 = th.at(r, cf);
    work += 0.5 * (F0 + F1) * (e1 - e0);
    travel += std::abs(e1 - e0);
    emax = std::max(emax, e1);
    emin = std::min(emin, e1);
  }
  const double A = 0.5 * (emax - emin);
  ASSERT_GT(A, 1e-3);
  EXPECT_NEAR(work, Fc * travel, 2e-3 * Fc * travel);
  EXPECT_NEAR(work, 4 * Fc * A, 2e-2 * 4 * Fc * A);  // harmonic to within 2 %
}

// Stick and slip under a slowly varying load: a light wheel under a body too heavy to move
// (1e6 kg) is pushed up by a slow road ramp through a soft tyre. The link sticks while the
// load change k_t·z stays below F_c, i.e. up to z* = F_c/k_t; beyond, it slips with the
// wheel in quasi-static balance k_t (z − z_w) = k z_w + F_c.
TEST(CoulombFriction, SticksBelowTheFrictionForceAndSlipsBeyond) {
  const double Fc = 500.0, kt = 1e6, h = 0.005, ramp = 20.0;  // 5 mm over 2 s
  ProfileFeature f;
  f.kind = "ramp";
  f.s0 = 1.0;
  f.length = ramp;
  f.height = h;
  const Road road(ProfileSpec{"ramp", "a slow ramp", {f}});
  const VehicleModel v = Oscillator({MakeCoulombFriction(Fc)}, 1e6, 10.0, kt, 0.0);
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 2.0);
  NewmarkOptions o;
  o.dt = 1e-3;
  o.record = false;
  const double zstar = Fc / kt;
  int stuck_checked = 0, slip_checked = 0;
  // The body moves a little too (the link force accelerates it): the balance is checked in
  // the link's own extension e and the wheel's absolute motion z_w.
  o.on_step = [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& ud,
                  const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    const double z = std::clamp((kSpeed * t - 1.0) / ramp, 0.0, 1.0) * h;
    const double e = u(0) - u(1), edot = ud(0) - ud(1);
    if (z < 0.9 * zstar) {
      EXPECT_LT(std::abs(edot), 1e-9) << "t = " << t;  // stuck: no relative motion at all
      ++stuck_checked;
    } else if (z > 2 * zstar && z < h) {
      // Slipping, quasi-static: tyre load change = spring + friction, within 2 % of F_c
      // (the wheel's stick-slip ringing, amplitude ~ k_t·v/ω).
      const double tyre = kt * (z - u(1));
      EXPECT_NEAR(tyre, -kK * e + Fc, 0.02 * Fc) << "t = " << t;
      EXPECT_GE(-edot, -1e-9) << "t = " << t;  // it slips in compression only
      ++slip_checked;
    }
  };
  RunNewmark(c, o);
  EXPECT_GT(stuck_checked, 100);
  EXPECT_GT(slip_checked, 100);
}

// --- Leaf-spring hysteresis (Fancher) --------------------------------------------------------
// After a reversal the force closes its gap to the envelope by 1/e every β of deflection.
TEST(LeafSpring, ApproachesTheEnvelopeAtTheDocumentedRate) {
  const double Fc = 800.0, beta = 0.002;
  const double h0 = -Fc;  // on the lower envelope, reversing upward
  for (double de : {0.5 * beta, beta, 3 * beta}) {
    const double h = law::LeafForce(Fc, beta, h0, 0.0, de, 1.0);
    EXPECT_NEAR((Fc - h) / (Fc - h0), std::exp(-de / beta), 1e-14);
  }
  // Memoryless: two half steps give the one step's force.
  const double a = law::LeafForce(Fc, beta, 100.0, 0.0, 0.003, 1.0);
  const double b = law::LeafForce(Fc, beta, law::LeafForce(Fc, beta, 100.0, 0.0, 0.0015, 1.0), 0.0015, 0.003, 1.0);
  EXPECT_NEAR(a, b, 1e-12);
}

// Energy per cycle of a harmonic deflection e = A sin ωt: the loop area of the steady cycle,
//     W = 4·F_c·[A − β·tanh(A/β)]
// (integrate h on the upper branch from −A, with h(−A) = −H and H = F_c (1 − x)/(1 + x),
// x = e^{−2A/β}; W → 4 F_c A as β → 0, Coulomb's). Measured through the full crossing with a
// sinusoidal road, from the solved leaf forces and extensions (trapezoid, 1e-4 s steps).
TEST(LeafSpring, EnergyPerCycleMatchesTheLoopArea) {
  const double Fc = 150.0, beta = 0.003, Z = 0.01, lambda = 5.0;
  ProfileFeature f;
  f.kind = "measured";
  for (int k = 0; k <= 4000; ++k) {
    const double s = k * 0.0125;
    f.s.push_back(s);
    f.z.push_back(s < 1.0 ? 0.0 : Z * std::sin(2 * M_PI * (s - 1.0) / lambda));
  }
  const Road road(ProfileSpec{"sine", "a sinusoidal road", {f}});
  const VehicleModel v = Oscillator({MakeLeafFriction(Fc, beta)});
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 4.5);
  NewmarkOptions o;
  o.dt = kDt;
  const TimeHistory th = RunNewmark(c, o);
  const int cf = th.Find("S1_friction"), ce = th.Find("S1_suspension");  // SI: N, m
  const double T = lambda / kSpeed, t_end = th.at(th.nrows() - 1, 0);
  double work = 0, emax = -1e9, emin = 1e9;
  for (int r = 1; r < th.nrows(); ++r) {
    if (th.at(r - 1, 0) < t_end - T) continue;
    const double e0 = th.at(r - 1, ce), e1 = th.at(r, ce);
    work += 0.5 * (th.at(r - 1, cf) + th.at(r, cf)) * (e1 - e0);
    emax = std::max(emax, e1);
    emin = std::min(emin, e1);
  }
  const double A = 0.5 * (emax - emin);
  ASSERT_GT(A, 3 * beta);  // a loop that reaches its envelopes
  const double analytic = 4 * Fc * (A - beta * std::tanh(A / beta));
  // 1 %: the extension is harmonic only to about that (the body's own response).
  EXPECT_NEAR(work, analytic, 1e-2 * analytic);
}

// Newmark (exact branch, Newton) and CVODE (the same law as an ODE state) on a leaf decay.
TEST(LeafSpring, NewmarkAndCvodeAgreeOnAFreeDecay) {
  const double h = 0.02;
  const VehicleModel v = Oscillator({MakeLeafFriction(40.0, 0.002)});
  const Road road(Ramp(h));
  const Trace nm = RunTrace(v, road, 1.5);
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 1.5);
  CvodeCrossingOptions o;
  o.output_dt = kDt;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  double worst = 0;
  std::size_t k = 0;
  o.on_step = [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd&,
                  const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    while (k < nm.t.size() && nm.t[k] < t - 1e-12) ++k;
    if (k < nm.t.size() && std::abs(nm.t[k] - t) < 1e-9)
      worst = std::max(worst, std::abs(nm.e[k] - (u(0) - u(1))));
  };
  RunCvode(c, o);
  std::printf("leaf decay: Newmark (dt = 0.1 ms) vs CVODE max difference %.2e of h\n", worst / h);
  EXPECT_LT(worst / h, 2e-3);
}

// --- Bump stops -------------------------------------------------------------------------------
// An undamped oscillator with stops conserves E = ½ m ė² + ½ k e² + ½ k_b (|e| − c)₊² on the
// side it touches. From the state (e₁, ė₁) after the ramp, the closed form gives the turning
// points: rebound peak √(2E/k) inside the free travel, jounce peak from
// ½ k e² + ½ k_b (e + c_j)² = E, and the stop's peak force k_b (|e_min| − c_j).
TEST(BumpStop, TurningPointsAndStopForceMatchThePiecewiseLinearSolution) {
  const double h = 0.02, cj = 0.004, cr = 0.1, kb = 200e3;
  const VehicleModel v = Oscillator({MakeBumpStop(cj, cr, kb)});
  const Road road(Ramp(h));
  const RigidGround ground;
  const Crossing c = test::BaseCrossing(v, ground, road.left, road.right, kSpeed, 1e9, 2.0);
  NewmarkOptions o;
  o.dt = kDt;
  Trace tr;
  o.on_step = Recorder(tr);
  const TimeHistory th = RunNewmark(c, o);
  const int cb = th.Find("S1_bumpstop");
  ASSERT_GE(cb, 0);
  const std::size_t n1 = IndexAt(tr, AfterRamp(h));
  const double e1 = tr.e[n1], v1 = tr.edot[n1];
  const double pen = std::max(0.0, -e1 - cj) + std::max(0.0, e1 - cr);
  const double E = 0.5 * kM * v1 * v1 + 0.5 * kK * e1 * e1 + 0.5 * kb * pen * pen;
  const double e_max = std::sqrt(2 * E / kK);
  // ½(k + k_b) e² + k_b c_j e + ½ k_b c_j² − E = 0, the root below −c_j.
  const double qa = 0.5 * (kK + kb), qb = kb * cj, qc = 0.5 * kb * cj * cj - E;
  const double e_min = (-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  ASSERT_LT(e_min, -cj);  // it does reach the stop
  ASSERT_LT(e_max, cr);
  double hi = -1e9, lo = 1e9, Fmax = 0;
  for (int r = 0; r < th.nrows(); ++r) {
    if (th.at(r, 0) < tr.t[n1]) continue;
    hi = std::max(hi, th.at(r, th.Find("S1_suspension")));
    lo = std::min(lo, th.at(r, th.Find("S1_suspension")));
    Fmax = std::max(Fmax, -th.at(r, cb));
  }
  std::printf("bump stop: rebound peak %.6f vs %.6f m, jounce peak %.6f vs %.6f m, stop force %.1f vs %.1f N\n",
              hi, e_max, lo, e_min, Fmax, kb * (-e_min - cj));
  EXPECT_NEAR(hi, e_max, 2e-3 * e_max);
  EXPECT_NEAR(lo, e_min, 2e-3 * std::abs(e_min));
  EXPECT_NEAR(Fmax, kb * (-e_min - cj), 1e-2 * kb * (-e_min - cj));
}

// --- Wheel non-uniformity ---------------------------------------------------------------------
// On a flat rigid road a wheel of rolling radius R turns at V/(2πR): the tyre force varies at
// that frequency with the amplitude of the vehicle's harmonic response to the radial force A,
//     (−Ω²M + iΩC + K + Bᵀ(k_t + iΩc_t)B) û = Bᵀ A,   P̂ = A − (k_t + iΩc_t) B û
// (closed form of the linear vehicle). The force's DFT over whole periods must peak there.
TEST(WheelNonuniformity, TyreForceSpectrumPeaksAtTheRevolutionFrequency) {
  const double A = 300.0, R = 0.5;  // revolution 3.18 Hz at 10 m/s
  const VehicleModel v = Oscillator({}, kM, 40.0, 1e6, 500.0, {A, R, 0.3});
  const test::FlatRoad road;
  const RigidGround ground;
  const double f_rev = kSpeed / (2 * M_PI * R), T = 1 / f_rev;
  const Crossing c = test::BaseCrossing(v, ground, road, kSpeed, 1e9, 40 * T);
  NewmarkOptions o;
  o.dt = T / 2000;  // phase error of the 3 Hz signal ~ (ωΔt)²/12 ≈ 1e-6
  o.record = false;
  std::vector<double> ts, Ps;
  const double P0 = v.StaticTyreLoads()(0);
  o.on_step = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    ts.push_back(t);
    Ps.push_back(P(0) - P0);
  };
  RunNewmark(c, o);
  // The last 20 periods (the start-up transient has decayed: body ζ from the tyre damper).
  auto amplitude_at = [&](double f) {
    std::complex<double> s = 0;
    int n = 0;
    for (std::size_t k = 0; k < ts.size(); ++k)
      if (ts[k] >= 20 * T - 1e-12 && ts[k] < 40 * T - 1e-12) {
        s += Ps[k] * std::exp(std::complex<double>(0, -2 * M_PI * f * ts[k]));
        ++n;
      }
    return 2.0 * std::abs(s) / n;
  };
  const double Omega = 2 * M_PI * f_rev;
  const std::complex<double> I(0, 1);
  Eigen::MatrixXcd D = (-Omega * Omega) * v.M().cast<std::complex<double>>() +
                       (I * Omega) * v.C().cast<std::complex<double>>() + v.K().cast<std::complex<double>>();
  const Tyre& ty = v.tyres()[0];
  const std::complex<double> zt = ty.stiffness + I * Omega * ty.damping;
  D += zt * (v.B().transpose() * v.B()).cast<std::complex<double>>();
  const Eigen::VectorXcd uh = D.partialPivLu().solve((v.B().transpose() * A).cast<std::complex<double>>());
  const double expected = std::abs(A - zt * (v.B().cast<std::complex<double>>() * uh)(0));
  const double at_peak = amplitude_at(f_rev);
  EXPECT_NEAR(at_peak, expected, 1e-2 * expected);  // 1 %: the transient's leakage
  for (double f : {0.5 * f_rev, 1.5 * f_rev, 2 * f_rev}) EXPECT_LT(amplitude_at(f), 0.05 * at_peak);
}

}  // namespace
}  // namespace vbi

// moving_sprung_mass_test.cpp — the Yang–Yau moving sprung mass: the coupled crossing (FE
// girder, its modal reduction, Newmark and CVODE) against the independent modal-series +
// RK4 solution of tests/verification/benchmarks/moving_sprung_mass.hpp.
//
// Model: a vehicle of one body (bounce only, 5750 kg) with one tyre of 1595 kN/m directly on
// it (no unsprung mass, no damping), COUPLED to a simply supported girder (L 25 m, EI =
// 35 GPa × 1.3901 m⁴, 18358 kg/m, no damping, load fraction 1), V = 25 m/s, flat road.
//
// Conventions matched here:
//  * The reference's y_v is DOWNWARD from the static position; our vehicle coordinate u is
//    UPWARD from static equilibrium: u = −y_v. Girder deflection is downward in both.
//  * Its contact force P is our tyre force (both compressive, m g at rest).
//  * Time origin: the mass reaches the left support at t = 0 at rest with the spring at its
//    static compression and the beam undeformed — our front_start = bridge_start = 0 with
//    u = w = 0 and P = P_static at t = 0. After L/V both run on rigid level ground.
//  * Gravity: the reference's g is set to our standard gravity (it defaults to 9.81).
#include <algorithm>
#include <cmath>
#include <cstdio>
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
#include "verification/benchmarks/moving_sprung_mass.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kDuration = 1.5;   // 1 s on the span, 0.5 s of free vibration [s]
constexpr double kDt = 2.5e-4;      // Newmark step and output interval [s]
constexpr double kRefDt = 5e-6;     // RK4 step of the reference: ω20 h = 0.05 [s]
constexpr int kModes = 20;          // reference series terms and modal-form modes

// The damped case: a tyre (suspension) damper of 10 % of critical on the mass,
// cv = 2·0.1·√(kv mv) = 19.2 kN·s/m. It acts on ṙ − ẏ with ṙ = −[N ẇ + V N′ w], so it is the
// one case whose answer depends on the convective term V·w′ of the tyre law.
constexpr double kDamperRatio = 0.10;

benchmarks::MovingSprungMassParams Params(bool damped = false) {
  benchmarks::MovingSprungMassParams p = benchmarks::YangYauAsGiven();
  p.g = unit::kGravity;
  if (damped) p.cv = 2.0 * kDamperRatio * std::sqrt(p.kv * p.mv);
  return p;
}

// The reference at our output times (every kDt/kRefDt-th RK4 step).
benchmarks::MovingSprungMassHistory SolveReference(const benchmarks::MovingSprungMassParams& p) {
  benchmarks::MovingSprungMassOptions o;
  o.n_modes = kModes;
  o.dt = kRefDt;
  o.t_end = kDuration;
  o.output_every = static_cast<int>(std::lround(kDt / kRefDt));
  return benchmarks::SolveMovingSprungMass(p, o);
}
const benchmarks::MovingSprungMassHistory& Reference() {
  static const benchmarks::MovingSprungMassHistory h = SolveReference(Params());
  return h;
}
const benchmarks::MovingSprungMassHistory& DampedReference() {
  static const benchmarks::MovingSprungMassHistory h = SolveReference(Params(true));
  return h;
}
// The damped reference solved WITHOUT the convective term (the mutation the damped tests
// must catch).
const benchmarks::MovingSprungMassHistory& DampedReferenceWithoutConvection() {
  static const benchmarks::MovingSprungMassHistory h = [] {
    auto p = Params(true);
    p.convective = false;
    return SolveReference(p);
  }();
  return h;
}

BridgeSpec Girder(int elements) {
  const auto p = Params();
  BridgeSpec s;
  s.name = "Yang-Yau girder";
  s.spans = {{p.L, p.EI, p.mbar, elements}};
  s.damping_ratio = 0.0;
  return s;
}

VehicleModel SprungMass(bool damped = false) {
  const auto p = Params(damped);
  RigidBody b;
  b.name = "mass";
  b.mass = p.mv;
  b.dofs = {BodyDof::kBounce};
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {0, 0.0, 0.0};
  t.stiffness = p.kv;
  t.damping = p.cv;
  return VehicleModel("sprung mass", {b}, {}, {t});
}

/// Largest differences from the reference, each relative to the reference's own scale.
struct Errors {
  double midspan = 0;       // max |w − w_ref| / max |w_ref|
  double vehicle = 0;       // max |u + y_v,ref| / max |y_v,ref| (Newmark only)
  double tyre_force = 0;    // max |P − P_ref| / max |P_ref − m g| (the dynamic part)
};

class moving_sprung_mass : public ::testing::Test {
 protected:
  const VehicleModel veh_ = SprungMass();
  const VehicleModel damped_veh_ = SprungMass(true);
  const test::FlatRoad road_;

  Crossing MakeCrossing(const Structure& bridge, bool damped = false) const {
    Crossing c = test::BaseCrossing(damped ? damped_veh_ : veh_, bridge, road_, Params().v, 0.0,
                                    kDuration);
    c.load_fraction = 1.0;
    c.coupling = Coupling::kCoupled;
    c.gauge_names = {"mid"};
    c.gauge_stations = {Params().L / 2};
    return c;
  }

  // Compares a history (and, if given, the vehicle coordinate at each row) with the reference.
  static Errors Compare(const TimeHistory& h, const std::vector<double>& u) {
    return Compare(h, u, Reference());
  }
  static Errors Compare(const TimeHistory& h, const std::vector<double>& u,
                        const benchmarks::MovingSprungMassHistory& ref) {
    const double weight = Params().weight();
    EXPECT_EQ(static_cast<std::size_t>(h.nrows()), ref.t.size());
    const int n = std::min(h.nrows(), static_cast<int>(ref.t.size()));
    const int tc = h.layout.time, wc = h.Find("mid_defl"), pc = h.Find("W1_force");  // SI
    double ew = 0, pw = 0, eP = 0, pP = 0, eu = 0, pu = 0;
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      EXPECT_NEAR(h.at(i, tc), ref.t[k], 1e-12) << "output times must coincide";
      ew = std::max(ew, std::abs(h.at(i, wc) - ref.midspan_deflection[k]));
      pw = std::max(pw, std::abs(ref.midspan_deflection[k]));
      eP = std::max(eP, std::abs(h.at(i, pc) - ref.contact_force[k]));
      pP = std::max(pP, std::abs(ref.contact_force[k] - weight));
      if (k < u.size()) {
        eu = std::max(eu, std::abs(u[k] + ref.vehicle_displacement[k]));  // u up, y_v down
        pu = std::max(pu, std::abs(ref.vehicle_displacement[k]));
      }
    }
    Errors e;
    e.midspan = ew / pw;
    e.tyre_force = eP / pP;
    e.vehicle = u.empty() ? 0.0 : eu / pu;
    return e;
  }

  // Newmark at step dt (kDt divisible by dt), compared at the output times kDt.
  // With `vs_mutated`, also the damped run against the reference without V·w′.
  Errors RunNewmarkAndCompare(const Structure& bridge, bool damped = false, double dt = kDt,
                              Errors* vs_mutated = nullptr) const {
    std::vector<double> u;
    NewmarkOptions o;
    o.dt = dt;
    o.output_every = static_cast<int>(std::lround(kDt / dt));
    long step = 0;
    o.on_step = [&u, &step, &o](double, const Eigen::VectorXd& uu, const Eigen::VectorXd&,
                                const Eigen::VectorXd&, const Eigen::VectorXd&,
                                const Eigen::VectorXd&) {
      if (step++ % o.output_every == 0) u.push_back(uu(0));
    };
    const TimeHistory h = RunNewmark(MakeCrossing(bridge, damped), o);
    if (vs_mutated) *vs_mutated = Compare(h, u, DampedReferenceWithoutConvection());
    return damped ? Compare(h, u, DampedReference()) : Compare(h, u);
  }
  Errors RunCvodeAndCompare(const Structure& bridge, bool damped, std::string* message,
                            Errors* vs_mutated = nullptr) const {
    CvodeCrossingOptions o;
    o.output_dt = kDt;
    o.rtol = 1e-8;
    o.atol = 1e-12;  // displacements ~4e-4 m: 1e-12 m keeps the relative control in charge
    RunSummary sum;
    const TimeHistory h = RunCvode(MakeCrossing(bridge, damped), o, &sum);
    if (message) *message = sum.message;
    if (vs_mutated) *vs_mutated = Compare(h, {}, DampedReferenceWithoutConvection());
    return Compare(h, {}, damped ? DampedReference() : Reference());
  }
};

// Tolerances. The reference (20 exact modes, RK4 at ω20 h = 0.05) is exact to ~1e-6 of the
// midspan peak (its own tests). Newmark at Δt = 0.25 ms carries the phase error
// (ωΔt)²/12 per radian of the free vibration of modes 3–7 that the entry starts (ω5 Δt =
// 0.16: ~2 rad after 1.5 s, on ~1.5e-8 m), the same as in moving_force_test.cpp; the
// vehicle (ωv Δt = 0.004) and the quasi-static deflection are far more accurate.
// Measured (FE 20 elements / modal 20 modes of 40 elements): midspan 1.34e-4 / 1.40e-4 of
// the peak (0.42 mm), vehicle 1.1e-5 / 7.0e-6 of its peak (0.41 mm), dynamic tyre force
// 3.6e-4 / 4.5e-4 of its amplitude (173 N, i.e. 3e-3 of the weight). Bounds ≈ 2–4× measured.
constexpr double kMidspanTol = 3e-4;
constexpr double kVehicleTol = 5e-5;
constexpr double kTyreForceTol = 1e-3;

TEST_F(moving_sprung_mass, FeGirderNewmarkMatchesReference) {
  const FeGirder fe(Girder(20));
  const Errors e = RunNewmarkAndCompare(fe);
  std::printf("[measured] FE 20 el, Newmark 0.25 ms: midspan %.3e, vehicle %.3e, tyre force %.3e\n",
              e.midspan, e.vehicle, e.tyre_force);
  EXPECT_LT(e.midspan, kMidspanTol);
  EXPECT_LT(e.vehicle, kVehicleTol);
  EXPECT_LT(e.tyre_force, kTyreForceTol);
}

TEST_F(moving_sprung_mass, ModalBridgeNewmarkMatchesReference) {
  // 20 FE modes of a 40-element girder against the 20-term series.
  const ModalBridge modal(FeGirder(Girder(40)), kModes);
  const Errors e = RunNewmarkAndCompare(modal);
  std::printf("[measured] modal 20, Newmark 0.25 ms: midspan %.3e, vehicle %.3e, tyre force %.3e\n",
              e.midspan, e.vehicle, e.tyre_force);
  EXPECT_LT(e.midspan, kMidspanTol);
  EXPECT_LT(e.vehicle, kVehicleTol);
  EXPECT_LT(e.tyre_force, kTyreForceTol);
}

TEST_F(moving_sprung_mass, ModalBridgeCvodeMatchesReference) {
  // CVODE BDF at rtol 1e-8 has no Newmark phase error: what is left is its own local error
  // control and the FE-mode vs sine-mode difference. Measured: midspan 3.0e-6, tyre force
  // 1.4e-5 (relative as above) — 50× closer than Newmark, which confirms that Newmark's
  // difference is its phase error. Bounds: 2e-5 and 1e-4 (≈ 7× measured: CVODE's error
  // control is local, its global error is not guaranteed proportional to rtol). (The CVODE
  // history carries no vehicle coordinate; the tyre force measures the vehicle's motion
  // relative to the deck.)
  constexpr double kCvodeMidspanTol = 2e-5;
  constexpr double kCvodeTyreForceTol = 1e-4;
  const ModalBridge modal(FeGirder(Girder(40)), kModes);
  CvodeCrossingOptions o;
  o.output_dt = kDt;
  o.rtol = 1e-8;
  o.atol = 1e-12;  // displacements ~4e-4 m: 1e-12 m keeps the relative control in charge
  RunSummary sum;
  const TimeHistory h = RunCvode(MakeCrossing(modal), o, &sum);
  const Errors e = Compare(h, {});
  std::printf("[measured] modal 20, CVODE rtol 1e-8: midspan %.3e, tyre force %.3e (%s)\n",
              e.midspan, e.tyre_force, sum.message.c_str());
  EXPECT_LT(e.midspan, kCvodeMidspanTol);
  EXPECT_LT(e.tyre_force, kCvodeTyreForceTol);
}

TEST_F(moving_sprung_mass, InteractionIsVisibleAboveTheTolerances) {
  // The comparison is meaningful only if the vehicle's dynamics matter: the dynamic tyre
  // force (173 N) must be far above what the tolerances allow, and the vehicle must not
  // simply follow the deck (its motion relative to the deck, P_dyn / kv, is ~27 % of the
  // midspan peak).
  const auto& ref = Reference();
  double pdyn = 0, wmax = 0;
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    pdyn = std::max(pdyn, std::abs(ref.contact_force[k] - Params().weight()));
    wmax = std::max(wmax, std::abs(ref.midspan_deflection[k]));
  }
  EXPECT_GT(pdyn / Params().kv, 0.1 * wmax);
}

// --------------------------------------------------------------- with a tyre damper (cv > 0)
// The same crossing with the damper of kDamperRatio on the tyre. vbi's tyre law then carries
// c_t (ṙ − ẏ) with ṙ = −[N ẇ + V N′ w] on the deck: dropping the convective V N′ w (in
// Newmark: the −c_t V θ term of Q and c_t V H′ of the contact matrix; in CVODE: V·slope in dd)
// changes the damper's relative rate by ~40 % (refs_MovingSprungMass.
// ContactRateIsTheTimeDerivativeOfTheContactDeflection) and the dynamic tyre force by
// kConvectiveEffect below. The damper also makes the dynamic tyre force jump at the exit
// (cv V w′(L)); both sides record the value after the exit at t = L/V.

/// Largest differences between two reference histories, in the units of Errors (what a
/// solver that dropped the convective term would show against the true reference).
Errors ReferenceDifference(const benchmarks::MovingSprungMassHistory& a,
                           const benchmarks::MovingSprungMassHistory& b) {
  double ew = 0, pw = 0, eP = 0, pP = 0;
  for (std::size_t k = 0; k < std::min(a.t.size(), b.t.size()); ++k) {
    ew = std::max(ew, std::abs(a.midspan_deflection[k] - b.midspan_deflection[k]));
    pw = std::max(pw, std::abs(b.midspan_deflection[k]));
    eP = std::max(eP, std::abs(a.contact_force[k] - b.contact_force[k]));
    pP = std::max(pP, std::abs(b.contact_force[k] - Params().weight()));
  }
  Errors e;
  e.midspan = ew / pw;
  e.tyre_force = eP / pP;
  return e;
}

// What dropping V·w′ does to the damped answer (reference without the term vs with it):
// measured 7.0e-2 of the dynamic tyre-force amplitude (midspan 3.6e-4). Every damped
// tyre-force bound below is at most 1/kMutationMargin of that, so the mutation fails each
// damped test by a clear factor (each test also checks its run against the mutated
// reference, which a solver without the term would match).
constexpr double kMutationMargin = 5.0;

// Newmark's damped error is larger than the undamped one, and falls only ~linearly with Δt
// (measured 3.1e-3 -> 1.55e-3 of the tyre force at 0.25 -> 0.125 ms): the damper reads the
// girder VELOCITY under the tyre, where modes 10-20 (ω20 Δt = 1.3 at 0.125 ms, far from
// resolved) weigh ω_j times more than in the deflection. So the damped cases run at
// kDampedDt = 0.125 ms. Measured (FE 20 el / modal 20 of 40 el): tyre force 1.55e-3 /
// 1.90e-3, midspan 2.6e-5 / 4.3e-5, vehicle 7.6e-6 / 2.4e-6. Bounds ≈ 3× the larger.
constexpr double kDampedDt = 1.25e-4;
constexpr double kDampedNewmarkMidspanTol = 1.5e-4;
constexpr double kDampedNewmarkVehicleTol = 2.5e-5;
constexpr double kDampedNewmarkTyreForceTol = 6e-3;
// CVODE (rtol 1e-8) against the series: what is left is the FE-mode vs sine-mode difference
// of the high modes, again weighted by ω in the damper: measured tyre force 5.3e-4 / 1.6e-4 /
// 3.1e-5 for 20 modes of 40 / 80 / 160 elements (it converges with the mesh, so it is not a
// modelling difference). With 160 elements: tyre force 3.1e-5, midspan 4.7e-8. Bounds ≈ 3–4×.
constexpr double kDampedCvodeMidspanTol = 2e-7;
constexpr double kDampedCvodeTyreForceTol = 1e-4;

TEST_F(moving_sprung_mass, ConvectiveTermIsVisibleInTheDampedReference) {
  const Errors m = ReferenceDifference(DampedReferenceWithoutConvection(), DampedReference());
  std::printf("[measured] damped reference without V·w': tyre force %.3e, midspan %.3e\n",
              m.tyre_force, m.midspan);
  EXPECT_GT(m.tyre_force, kMutationMargin * kDampedNewmarkTyreForceTol);
  EXPECT_GT(m.tyre_force, kMutationMargin * kDampedCvodeTyreForceTol);
  // The damper is not negligible either: the damped and undamped answers differ.
  const Errors d = ReferenceDifference(DampedReference(), Reference());
  EXPECT_GT(d.tyre_force, kMutationMargin * kDampedNewmarkTyreForceTol);
}

TEST_F(moving_sprung_mass, DampedFeGirderNewmarkMatchesReference) {
  const FeGirder fe(Girder(20));
  Errors m;
  const Errors e = RunNewmarkAndCompare(fe, true, kDampedDt, &m);
  std::printf("[measured] damped, FE 20 el, Newmark 0.125 ms: midspan %.3e, vehicle %.3e, tyre "
              "force %.3e; vs the reference without V·w': tyre force %.3e\n",
              e.midspan, e.vehicle, e.tyre_force, m.tyre_force);
  EXPECT_LT(e.midspan, kDampedNewmarkMidspanTol);
  EXPECT_LT(e.vehicle, kDampedNewmarkVehicleTol);
  EXPECT_LT(e.tyre_force, kDampedNewmarkTyreForceTol);
  EXPECT_GT(m.tyre_force, kMutationMargin * kDampedNewmarkTyreForceTol);
}

TEST_F(moving_sprung_mass, DampedModalBridgeNewmarkMatchesReference) {
  const ModalBridge modal(FeGirder(Girder(40)), kModes);
  Errors m;
  const Errors e = RunNewmarkAndCompare(modal, true, kDampedDt, &m);
  std::printf("[measured] damped, modal 20, Newmark 0.125 ms: midspan %.3e, vehicle %.3e, tyre "
              "force %.3e; vs the reference without V·w': tyre force %.3e\n",
              e.midspan, e.vehicle, e.tyre_force, m.tyre_force);
  EXPECT_LT(e.midspan, kDampedNewmarkMidspanTol);
  EXPECT_LT(e.vehicle, kDampedNewmarkVehicleTol);
  EXPECT_LT(e.tyre_force, kDampedNewmarkTyreForceTol);
  EXPECT_GT(m.tyre_force, kMutationMargin * kDampedNewmarkTyreForceTol);
}

TEST_F(moving_sprung_mass, DampedModalBridgeCvodeMatchesReference) {
  const ModalBridge modal(FeGirder(Girder(160)), kModes);
  std::string msg;
  Errors m;
  const Errors e = RunCvodeAndCompare(modal, true, &msg, &m);
  std::printf("[measured] damped, modal 20 of 160 el, CVODE rtol 1e-8: midspan %.3e, tyre force "
              "%.3e; vs the reference without V·w': %.3e (%s)\n",
              e.midspan, e.tyre_force, m.tyre_force, msg.c_str());
  EXPECT_LT(e.midspan, kDampedCvodeMidspanTol);
  EXPECT_LT(e.tyre_force, kDampedCvodeTyreForceTol);
  EXPECT_GT(m.tyre_force, kMutationMargin * kDampedCvodeTyreForceTol);
}

}  // namespace
}  // namespace vbi

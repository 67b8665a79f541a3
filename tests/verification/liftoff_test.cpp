// liftoff_test.cpp — tyres leaving the ground: the Newmark active set (P ≥ 0 with exact
// complementarity within a step) against the ballistic flight of a single mass and against
// CVODE, whose tyre force is simply P = max(0, ...) of the state.
//
//  * One mass on one undamped tyre over a 3-in board at 60 mph (point contact). Off the
//    ground nothing but gravity acts on it: with u from static equilibrium, M ü = −P_s, i.e.
//    ü = −g exactly, which Newmark integrates exactly (constant acceleration) once two
//    consecutive steps are in flight. So the flight is an exact parabola, and the tyre must
//    touch down at the first step time where the parabola is below the road plus the static
//    tyre deflection, r(s) + P_s/k_t (the tyre is unloaded there).
//  * The Brushy Creek truck over the same board (24 in long, tyre envelope 8 in) on rigid
//    ground: its front wheels hop off four times. P ≥ 0 always, P == 0 exactly in flight,
//    contact regained, and the flights coincide with CVODE's.
#include <algorithm>
#include <cmath>
#include <cstdio>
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
#include "vbi/vehicle/vehicle_file.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kSpeed = 60.0 * unit::kMph;  // [m/s]
constexpr double kDt = 2.5e-4;                // Newmark step and CVODE output interval [s]

ProfileSpec TallBoard() {
  ProfileFeature f;
  f.kind = "board";
  f.path = "both";
  f.s0 = 20.0 * unit::kFoot;
  f.length = 24.0 * unit::kInch;
  f.height = 3.0 * unit::kInch;
  return {"tall board", "a 3-in board, 24 in long", {f}};
}

// A bridge no tyre reaches (modal: cheap), so the ground is rigid.
const Structure& FarBridge() {
  static const ModalBridge b(FeGirder(LoadBridgeFile(VBI_SOURCE_DIR "/bridges/brushy_creek.toml")), 3);
  return b;
}

Crossing RigidGroundCrossing(const VehicleModel& veh, const RoadProfile& left,
                             const RoadProfile& right, double duration) {
  return test::BaseCrossing(veh, FarBridge(), left, right, kSpeed, 1000.0 /* never reached */,
                            duration);
}

// A wheel-like 500 kg on one 4000 lbf/in tyre (static deflection 0.28 in, 9.4 Hz) with a
// tyre damper of `zeta` of critical.
VehicleModel OneMass(double zeta) {
  RigidBody b;
  b.name = "mass";
  b.mass = 500.0;
  b.dofs = {BodyDof::kBounce};
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {0, 0.0, 0.0};
  t.stiffness = 4000.0 * unit::kPoundForce / unit::kInch;
  t.damping = zeta * 2.0 * std::sqrt(t.stiffness * b.mass);
  return VehicleModel(zeta == 0 ? "one mass" : "damped mass", {b}, {}, {t});
}

/// Flight intervals of one tyre: [first output with P == 0, first output after it with P > 0).
struct Flight {
  double lift = 0, land = 0;
};
std::vector<Flight> Flights(const TimeHistory& h, int col) {
  std::vector<Flight> out;
  bool flying = false;
  for (int r = 0; r < h.nrows(); ++r) {
    const double P = h.at(r, col);
    if (!flying && P == 0.0) {
      flying = true;
      out.push_back({h.at(r, 0), -1});
    } else if (flying && P > 0.0) {
      flying = false;
      out.back().land = h.at(r, 0);
    }
  }
  return out;
}

TEST(liftoff, OneMassFliesAnExactParabolaAndLandsWhenItReachesTheRoad) {
  // A wheel-like 500 kg on 4000 lbf/in (static deflection 0.28 in, 9.4 Hz): the 3-in board
  // throws it off the ground.
  const VehicleModel veh = OneMass(0.0);
  const Tyre& t = veh.tyres()[0];
  const double Ps = veh.StaticTyreLoads()(0), dstat = Ps / t.stiffness, g = unit::kGravity;
  const ProfileSpec spec = TallBoard();
  const RoadProfile left(spec, "left", 0.0), right(spec, "right", 0.0);
  // Undamped, it bounces elastically for ever: 1.3 s holds two complete flights.
  const Crossing c = RigidGroundCrossing(veh, left, right, 1.3);

  struct Step {
    double t, u, v, P;
  };
  std::vector<Step> steps;
  NewmarkOptions o;
  o.dt = kDt;
  o.record = false;
  o.on_step = [&](double tt, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                  const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    steps.push_back({tt, u(0), v(0), P(0)});
  };
  RunSummary sum;
  RunNewmark(c, o, &sum);

  // Flights: maximal runs of steps with P == 0 (exactly: the active set sets it to 0).
  double min_P = 1e300, worst_parabola = 0;
  int flights = 0;
  long flight_steps = 0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    min_P = std::min(min_P, steps[n].P);
    flight_steps += steps[n].P == 0.0;
    if (!(steps[n].P == 0.0 && n + 1 < steps.size() && steps[n + 1].P == 0.0)) continue;
    if (n > 0 && steps[n - 1].P == 0.0) continue;  // not the start of a flight
    // From the second flight step k = n + 1 on, a_k = −g: the state follows the parabola.
    const Step& k = steps[n + 1];
    std::size_t land = n + 1;
    while (land < steps.size() && steps[land].P == 0.0) {
      const double tau = steps[land].t - k.t;
      worst_parabola = std::max(worst_parabola,
                                std::abs(steps[land].u - (k.u + k.v * tau - 0.5 * g * tau * tau)));
      ++land;
    }
    if (land == steps.size()) break;  // the run ended in flight
    // Predicted touch-down: the first step time at which the parabola is below r + P_s/k_t.
    std::size_t pred = n + 1;
    for (;; ++pred) {
      ASSERT_LT(pred, steps.size());
      const double tau = steps[pred].t - k.t;
      const double y = k.u + k.v * tau - 0.5 * g * tau * tau;
      if (y < right.Elevation(c.TyreStation(0, steps[pred].t)) + dstat) break;
    }
    std::printf("[measured] one mass: flight %d from t = %.5f s to %.5f s (%.1f ms); ballistic "
                "touch-down predicted at %.5f s\n", flights + 1, steps[n].t, steps[land].t,
                (steps[land].t - steps[n].t) * 1e3, steps[pred].t);
    // Exactly the same step: both apply the same criterion to the same exact parabola.
    EXPECT_EQ(land, pred) << "flight " << flights + 1;
    ++flights;
  }
  std::printf("[measured] one mass: %d flights, %ld steps in flight, max |u - parabola| = %.2e m, "
              "min P = %.3g N\n", flights, flight_steps, worst_parabola, min_P);
  EXPECT_GE(flights, 2) << "complete flights, each ending in contact";
  EXPECT_GT(steps.back().P, 0.0) << "in contact at the end";
  EXPECT_EQ(flight_steps, sum.liftoff_steps);
  EXPECT_GE(min_P, 0.0) << "a tyre pulls on the road";
  // Newmark's constant-acceleration update is exact up to round-off, which its acceleration
  // update a = a0 (u_{n+1} − u_n) − ... amplifies (a0 = 1/(βΔt²) = 6.4e7 s⁻²) and ~1800
  // flight steps accumulate: measured 2.1e-10 m on a 0.24-m high flight. Bound 1e-8 m; a
  // gravity off by 1e-6 relative would already leave ~1e-6 m.
  constexpr double kParabolaTol = 1e-8;  // [m]
  EXPECT_LT(worst_parabola, kParabolaTol);
}

TEST(liftoff, TruckOverATallBoardAgreesWithCvode) {
  const VehicleModel veh = LoadVehicleFile(VBI_SOURCE_DIR "/vehicles/brushy_creek_truck.toml");
  const ProfileSpec spec = TallBoard();
  const RoadProfile left(spec, "left", 8.0 * unit::kInch), right(spec, "right", 8.0 * unit::kInch);
  const Crossing c = RigidGroundCrossing(veh, left, right, 2.0);
  NewmarkOptions no;
  no.dt = kDt;
  RunSummary ns;
  const TimeHistory hn = RunNewmark(c, no, &ns);
  CvodeCrossingOptions co;
  co.output_dt = kDt;
  co.rtol = 1e-8;
  const TimeHistory hc = RunCvode(c, co);
  ASSERT_EQ(hn.nrows(), hc.nrows());

  // Flights agree to the output resolution: CVODE's lift-off and touch-down are located by
  // its error control (max(0, ·) is a kink in the right-hand side), Newmark's by the active
  // set at step times. Measured: every boundary within 1 output step (0.25 ms); bound 2.
  constexpr double kFlightBoundaryTol = 2 * kDt + 1e-9;  // [s]
  const Eigen::VectorXd Ps = veh.StaticTyreLoads();
  int total_flights = 0;
  long zero_rows = 0;
  for (int i = 0; i < veh.ntyres(); ++i) {
    const std::string& name = veh.tyres()[static_cast<std::size_t>(i)].name;
    const int col = hn.layout.tyre_force.at(static_cast<std::size_t>(i));
    double min_P = 1e300;
    for (int r = 0; r < hn.nrows(); ++r) {
      min_P = std::min(min_P, hn.at(r, col));
      zero_rows += hn.at(r, col) == 0.0;
    }
    EXPECT_GE(min_P, 0.0) << name;
    const std::vector<Flight> fn = Flights(hn, col), fc = Flights(hc, col);
    ASSERT_EQ(fn.size(), fc.size()) << name << ": Newmark and CVODE must fly as often";
    for (std::size_t k = 0; k < fn.size(); ++k) {
      std::printf("[measured] %s flight %zu: Newmark [%.5f, %.5f) s, CVODE [%.5f, %.5f) s\n",
                  name.c_str(), k + 1, fn[k].lift, fn[k].land, fc[k].lift, fc[k].land);
      EXPECT_GT(fn[k].land, 0) << name << ": contact must be regained";
      EXPECT_NEAR(fn[k].lift, fc[k].lift, kFlightBoundaryTol) << name << " flight " << k + 1;
      EXPECT_NEAR(fn[k].land, fc[k].land, kFlightBoundaryTol) << name << " flight " << k + 1;
    }
    total_flights += static_cast<int>(fn.size());
    // Contact regained for good: in the last 0.5 s the (damped) oscillation of the tyre
    // force stays well clear of lift-off, which needs |P/Ps − 1| = 1. Bound 0.5.
    constexpr double kSettledTol = 0.5;
    double late = 0;
    for (int r = hn.nrows() - 2000; r < hn.nrows(); ++r)
      late = std::max(late, std::abs(hn.at(r, col) / Ps(i) - 1));
    std::printf("[measured] %s: max |P/Ps - 1| in the last 0.5 s: %.3f\n", name.c_str(), late);
    EXPECT_LT(late, kSettledTol) << name;
  }
  std::printf("[measured] truck: %d flights, %ld tyre-rows with P == 0, %ld lift-off steps\n",
              total_flights, zero_rows, ns.liftoff_steps);
  EXPECT_GE(total_flights, 2) << "the front wheels must leave the ground";
  EXPECT_GT(ns.liftoff_steps, 0);
}


// Touch-down: the tyre law must not let the damper push while the tyre is still above the
// road. A damped tyre (30 % of critical for the mass) lands with a large closing speed; the
// law without the gap test, max(0, k_t δ + c_t δ̇), starts the contact early by c_t δ̇/k_t
// (a window of 2ζ/ω ≈ 10 ms here, 40 Newmark steps). With it, P = 0 whenever δ < 0, for both
// integrators: δ = P_s/k_t + r − y from the recorded state, checked at every output.
TEST(liftoff, NoForceWhileTheTyreIsAboveTheRoadEvenWithADampedTyre) {
  const VehicleModel veh = OneMass(0.3);
  const Tyre& t = veh.tyres()[0];
  const double Ps = veh.StaticTyreLoads()(0);
  const ProfileSpec spec = TallBoard();
  const RoadProfile left(spec, "left", 0.0), right(spec, "right", 0.0);
  const Crossing c = RigidGroundCrossing(veh, left, right, 1.0);
  auto check = [&](double tt, double y, double P, int& flying, int& landed_early, double& worst) {
    double z = 0, zs = 0;
    c.PathOf(0).Evaluate(c.TyreStation(0, tt), z, zs);
    const double delta = Ps / t.stiffness + z - y;
    if (delta < -1e-9) {
      ++flying;
      if (P > 0) {
        ++landed_early;
        worst = std::max(worst, P);
      }
    }
  };
  int flying_n = 0, early_n = 0, flying_c = 0, early_c = 0;
  double worst_n = 0, worst_c = 0;
  NewmarkOptions o;
  o.dt = kDt;
  o.record = false;
  o.on_step = [&](double tt, const Eigen::VectorXd& u, const Eigen::VectorXd&,
                  const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    check(tt, u(0), P(0), flying_n, early_n, worst_n);
  };
  RunNewmark(c, o);
  CvodeCrossingOptions co;
  co.output_dt = kDt;
  co.on_step = [&](double tt, const Eigen::VectorXd& u, const Eigen::VectorXd&,
                   const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& P) {
    check(tt, u(0), P(0), flying_c, early_c, worst_c);
  };
  RunCvode(c, co);
  std::printf("[measured] above the road: Newmark %d outputs (%d with P > 0, max %.3g N), CVODE "
              "%d outputs (%d with P > 0, max %.3g N)\n", flying_n, early_n, worst_n, flying_c,
              early_c, worst_c);
  EXPECT_GT(flying_n, 100);  // it does fly
  EXPECT_GT(flying_c, 100);
  EXPECT_EQ(early_n, 0);
  EXPECT_EQ(early_c, 0);
}

}  // namespace
}  // namespace vbi

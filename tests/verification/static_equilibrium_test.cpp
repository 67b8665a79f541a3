// static_equilibrium_test.cpp — the static state of the vehicle engine: a vehicle standing or
// running on a flat road off the bridge stays in static equilibrium with its tyres carrying
// the static loads, and the static loads the engine computes obey global statics.
//
//  * The Brushy Creek truck (vehicles/brushy_creek_truck.toml): the file gives the axle
//    loads (Table 16: 6360 lbf front, 17620 lbf rear); the reader derives the sprung mass and
//    its c.g. from them, so the model's static tyre loads must be exactly half an axle load
//    per side, and a run on a flat road must keep them for its whole duration.
//  * Random generic vehicles built in code (seeded): one frame with bounce, roll and pitch on
//    2–4 axles of independent wheels. The engine solves (K + Bᵀ Kt B) q = −g m for the sag;
//    checked here by statics that the solver does not use: the tyre loads sum to the weight,
//    their moments about both horizontal axes equal the weights' moments, and each wheel is
//    in equilibrium between its tyre, its weight and its suspension spring.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/vehicle_file.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

// Static tyre loads and every force in the run are sums of a few products of O(1e4 N)
// terms: exact to ~1e-15 relative; the brief's bound 1e-9 leaves six orders of margin and
// still catches any real force (a 1e-9 share of 8810 lbf is 4e-3 gram-force).
constexpr double kStaticTol = 1e-9;

// A flat road, the vehicle starting at station 0 and a bridge it never reaches.
TimeHistory RunOnFlatRoad(const VehicleModel& veh, double speed, double duration,
                          RunSummary* sum = nullptr) {
  static const BridgeSpec spec = LoadBridgeFile(VBI_SOURCE_DIR "/bridges/brushy_creek.toml");
  static const FeGirder bridge(spec);
  const test::FlatRoad road;
  const double bridge_start = 2.0 * speed * duration + 100.0;  // never reached
  const Crossing c = test::BaseCrossing(veh, bridge, road, speed, bridge_start, duration);
  NewmarkOptions o;
  o.dt = 5e-4;
  return RunNewmark(c, o, sum);
}

TEST(static_equilibrium, BrushyCreekTruckCarriesTable16LoadsForTheWholeRun) {
  const VehicleModel veh = LoadVehicleFile(VBI_SOURCE_DIR "/vehicles/brushy_creek_truck.toml");
  ASSERT_EQ(veh.ntyres(), 4);
  // Half an axle load per side (the body's c.g. is on the centre line: y_cg = 0).
  const std::vector<std::pair<std::string, double>> expected{
      {"1R", 6360.0 / 2}, {"1L", 6360.0 / 2}, {"2R", 17620.0 / 2}, {"2L", 17620.0 / 2}};
  const Eigen::VectorXd Ps = veh.StaticTyreLoads();
  for (int i = 0; i < veh.ntyres(); ++i) {
    const auto& [name, lbf] = expected[static_cast<std::size_t>(i)];
    EXPECT_EQ(veh.tyres()[static_cast<std::size_t>(i)].name, name);
    EXPECT_NEAR(Ps(i) / unit::kPoundForce, lbf, kStaticTol * lbf) << name;
  }

  RunSummary sum;
  const TimeHistory h = RunOnFlatRoad(veh, 30.0 * unit::kMph, 3.0, &sum);
  ASSERT_EQ(h.nrows(), 6001);
  double worst = 0, worst_link = 0;
  for (int i = 0; i < veh.ntyres(); ++i) {
    const auto& [name, lbf] = expected[static_cast<std::size_t>(i)];
    const int col = h.layout.tyre_force.at(static_cast<std::size_t>(i));
    ASSERT_EQ(h.channels[static_cast<std::size_t>(col)].stem, "W" + name + "_force");
    for (int r = 0; r < h.nrows(); ++r) worst = std::max(worst, std::abs(h.at(r, col) / (lbf * unit::kPoundForce) - 1));
  }
  // Axle–frame displacements stay at their static value (0: coordinates from equilibrium).
  for (std::size_t l = 0; l < veh.links().size(); ++l) {
    const int col = h.layout.link_extension.at(l);
    for (int r = 0; r < h.nrows(); ++r) worst_link = std::max(worst_link, std::abs(h.at(r, col)) / unit::kInch);
  }
  std::printf("[measured] truck on flat road, 3 s: max |P/P_table - 1| = %.2e, max |axle-frame| "
              "= %.2e in, peak ratio %.17g\n", worst, worst_link, sum.peak_force_ratio);
  EXPECT_LT(worst, kStaticTol);
  EXPECT_LT(worst_link, 1e-12) << "in; the state must not move from equilibrium";
  EXPECT_LT(std::abs(sum.peak_force_ratio - 1), kStaticTol);
  EXPECT_EQ(sum.liftoff_steps, 0);
}

// A random vehicle: one frame (bounce, roll, pitch) on `axles` axles, each with two
// independent wheels (bounce) under suspension links whose two points coincide in plan.
VehicleModel RandomVehicle(std::mt19937& rng, int axles) {
  auto U = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<double> x{0.0};
  for (int a = 1; a < axles; ++a) x.push_back(x.back() + U(1.2, 4.5));
  RigidBody frame;
  frame.name = "frame";
  frame.mass = U(2e3, 2e4);
  frame.roll_inertia = frame.mass * std::pow(U(0.5, 1.2), 2);
  frame.pitch_inertia = frame.mass * std::pow(U(1.0, 3.0), 2);
  frame.x_cg = x.back() * U(0.3, 0.7);  // inside the wheelbase
  frame.y_cg = U(-0.15, 0.15);
  frame.dofs = {BodyDof::kBounce, BodyDof::kRoll, BodyDof::kPitch};
  std::vector<RigidBody> bodies{frame};
  std::vector<Link> links;
  std::vector<Tyre> tyres;
  for (int a = 0; a < axles; ++a) {
    const double track = U(1.6, 2.2), ks = U(1e5, 1e6), kt = U(5e5, 2e6), mw = U(40, 400);
    for (int side = 0; side < 2; ++side) {
      const double y = side == 0 ? -track / 2 : track / 2;
      const std::string name = std::to_string(a + 1) + (side == 0 ? "R" : "L");
      RigidBody w;
      w.name = name;
      w.mass = mw * U(0.9, 1.1);
      w.x_cg = x[static_cast<std::size_t>(a)];
      w.y_cg = y;
      w.dofs = {BodyDof::kBounce};
      const int wi = static_cast<int>(bodies.size());
      bodies.push_back(w);
      Link l;
      l.name = name;
      l.kind = "suspension";
      l.a = {0, w.x_cg, y};
      l.b = {wi, w.x_cg, y};
      l.stiffness = ks * U(0.8, 1.2);
      l.damping = U(0.0, 2e4);
      links.push_back(l);
      Tyre t;
      t.name = name;
      t.path = side == 0 ? "right" : "left";
      t.point = {wi, w.x_cg, y};
      t.stiffness = kt * U(0.8, 1.2);
      t.damping = U(0.0, 2e3);
      tyres.push_back(t);
    }
  }
  return VehicleModel("random", bodies, links, tyres);
}

TEST(static_equilibrium, RandomVehiclesObeyGlobalStatics) {
  // Sums of ~10 terms of a small dense linear solve: round-off. Measured worst residual
  // 4.8e-16 of the weight over 30 vehicles. Bound 1e-9 relative to the weight (forces) and
  // to weight × wheelbase (moments): any modelling error (a missed lever arm, a wrong sign)
  // would show at O(1).
  constexpr double kStaticsTol = 1e-9;
  std::mt19937 rng(20261213);  // seeded: the same vehicles every run
  const double g = unit::kGravity;
  double worst = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int axles = 2 + trial % 3;
    const VehicleModel v = RandomVehicle(rng, axles);
    const Eigen::VectorXd P = v.StaticTyreLoads();
    double W = 0, Wx = 0, Wy = 0, wheelbase = 0;
    for (const auto& b : v.bodies()) {
      W += b.mass * g;
      Wx += b.mass * g * b.x_cg;
      Wy += b.mass * g * b.y_cg;
      wheelbase = std::max(wheelbase, b.x_cg);
    }
    double sumP = 0, Px = 0, Py = 0;
    for (int i = 0; i < v.ntyres(); ++i) {
      const Tyre& t = v.tyres()[static_cast<std::size_t>(i)];
      EXPECT_GT(P(i), 0) << "trial " << trial << " tyre " << t.name;
      sumP += P(i);
      Px += P(i) * t.point.x;
      Py += P(i) * t.point.y;
    }
    const double e_force = std::abs(sumP - W) / W;
    const double e_pitch = std::abs(Px - Wx) / (W * wheelbase);
    const double e_roll = std::abs(Py - Wy) / (W * wheelbase);
    // Each wheel: tyre load = its weight + the compression of its suspension spring.
    // Link extension D(a) − D(b) from the unloaded springs; compression pushes the wheel down.
    double e_wheel = 0;
    for (std::size_t l = 0; l < v.links().size(); ++l) {
      const Link& link = v.links()[l];
      const double ext = v.LinkRows().row(static_cast<Eigen::Index>(l)).dot(v.static_sag());
      const double wheel_weight = v.bodies()[static_cast<std::size_t>(link.b.body)].mass * g;
      int tyre = -1;
      for (int i = 0; i < v.ntyres(); ++i)
        if (v.tyres()[static_cast<std::size_t>(i)].point.body == link.b.body) tyre = i;
      ASSERT_GE(tyre, 0);
      e_wheel = std::max(e_wheel, std::abs(P(tyre) - (wheel_weight - link.stiffness * ext)) / W);
    }
    worst = std::max({worst, e_force, e_pitch, e_roll, e_wheel});
    EXPECT_LT(e_force, kStaticsTol) << "trial " << trial << ": ΣP vs weight";
    EXPECT_LT(e_pitch, kStaticsTol) << "trial " << trial << ": moments about the lateral axis";
    EXPECT_LT(e_roll, kStaticsTol) << "trial " << trial << ": moments about the longitudinal axis";
    EXPECT_LT(e_wheel, kStaticsTol) << "trial " << trial << ": wheel equilibrium";
  }
  std::printf("[measured] 30 random vehicles: worst statics residual %.2e of the weight\n", worst);
}

TEST(static_equilibrium, RandomVehicleStaysAtRestOnAFlatRoad) {
  // The run starts at static equilibrium with P = P_static; on a flat road nothing may move.
  // Measured: |P/Ps − 1| ~ 1e-16. Bound kStaticTol.
  std::mt19937 rng(7);
  for (int axles : {2, 3, 4}) {
    const VehicleModel v = RandomVehicle(rng, axles);
    RunSummary sum;
    const TimeHistory h = RunOnFlatRoad(v, 20.0, 1.0, &sum);
    const Eigen::VectorXd Ps = v.StaticTyreLoads();
    double worst = 0;
    for (int i = 0; i < v.ntyres(); ++i) {
      const int col = h.layout.tyre_force.at(static_cast<std::size_t>(i));
      for (int r = 0; r < h.nrows(); ++r) worst = std::max(worst, std::abs(h.at(r, col) / Ps(i) - 1));
    }
    EXPECT_LT(worst, kStaticTol) << axles << " axles";
  }
}

}  // namespace
}  // namespace vbi

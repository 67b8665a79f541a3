// offset_profile_test.cpp — the vehicle starts at rest in static equilibrium on the profile
// under its tyres (coupling/crossing.hpp, InitialState), so a road raised by a constant
// height everywhere is the same road: every tyre force and every girder deflection of the
// crossing are those of the unshifted road, for both integrators. Before, the vehicle started
// at its static position on a level road: a profile 1 m up put k_t·1 m on every tyre at t = 0
// and launched the truck (peak tyre force 50× static).
//
// Set-up: the Brushy Creek truck over the Brushy Creek bridge (modal form, so that CVODE is
// fast) on three 3/4-in boards on span 1; the shifted road adds a 1 m step 1 km before the
// route (a constant offset under every tyre for the whole run), once up and once down.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/modal_bridge.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/vehicle_file.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

// Newmark: the shifted run differs by round-off only (the lift is exact in exact arithmetic;
// the state now carries 1 m, and its round-off through k_t ~ 7e5 N/m accumulates over the
// 6000 steps). Measured: 4e-10 of a static load; a 1e-8 share of 14 kN is 0.14 mN.
constexpr double kNewmarkTol = 1e-8;
// CVODE weights its error test by the size of the states (rtol·|u|): lifted by 1 m, the body
// coordinates may carry rtol·1 m = 1e-7 m more error, k_t·1e-7 m ≈ 0.07 N ≈ 5e-6 of the front
// static load. Measured: 6.5e-6 (up) and 1.9e-6 (down); the bound leaves a margin of 5 and
// still fails at once on a launched start (k_t·1 m is ~50 static loads).
constexpr double kCvodeTol = 3e-5;

ProfileSpec Boards(double offset) {
  ProfileSpec p{"N", "three 3/4-in boards 50 in apart on span 1", {}};
  for (int k = 0; k < 3; ++k)
    p.features.push_back({"board", "both", (110.0 * 12 + 50.0 * k) * unit::kInch, 12 * unit::kInch,
                          0.75 * unit::kInch});
  if (offset != 0) p.features.push_back({"step", "both", -1000.0, 0.0, offset});
  return p;
}

struct Road {
  explicit Road(double offset) : spec(Boards(offset)), left(spec, "left", 0.0), right(spec, "right", 0.0) {}
  ProfileSpec spec;
  RoadProfile left, right;
};

// Largest |P − P_ref| / P_s over every tyre-force column and row, and the reference's peak ratio.
double WorstForceDifference(const TimeHistory& a, const TimeHistory& ref, const VehicleModel& v,
                            double* peak_ratio) {
  EXPECT_EQ(a.nrows(), ref.nrows());
  EXPECT_EQ(a.channels, ref.channels);
  const Eigen::VectorXd Ps = v.StaticTyreLoads();
  double worst = 0, peak = 0;
  for (int i = 0; i < v.ntyres(); ++i) {
    const int col = ref.layout.tyre_force.at(static_cast<std::size_t>(i));
    const double ps = Ps(i);
    for (int r = 0; r < std::min(a.nrows(), ref.nrows()); ++r) {
      worst = std::max(worst, std::abs(a.at(r, col) - ref.at(r, col)) / ps);
      peak = std::max(peak, ref.at(r, col) / ps);
    }
  }
  if (peak_ratio) *peak_ratio = peak;
  return worst;
}

class OffsetProfile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vehicle_ = new VehicleModel(LoadVehicleFile(VBI_SOURCE_DIR "/vehicles/brushy_creek_truck.toml"));
    BridgeSpec spec = LoadBridgeFile(VBI_SOURCE_DIR "/bridges/brushy_creek.toml");
    bridge_ = new ModalBridge(spec);
  }
  static void TearDownTestSuite() {
    delete vehicle_;
    delete bridge_;
  }
  Crossing On(const Road& r) const {
    Crossing c = test::BaseCrossing(*vehicle_, *bridge_, r.left, r.right, 30 * unit::kMph,
                                    100 * unit::kFoot, 0.0);
    c.duration = (c.bridge_start + bridge_->length() + 20 * unit::kFoot) / c.speed;
    return c;
  }
  // Runs the level road and the road shifted 1 m up and 1 m down; every tyre force of the
  // shifted runs must be the level run's within `tol` of its static load.
  template <class RunFn>
  void ExpectOffsetChangesNoForce(const char* integrator, RunFn run, double tol) const {
    const Road level(0.0);
    const TimeHistory ref = run(On(level));
    for (double offset : {1.0, -1.0}) {
      const Road shifted(offset);
      double peak = 0;
      const double worst = WorstForceDifference(run(On(shifted)), ref, *vehicle_, &peak);
      std::printf("%s, offset %+.0f m: worst |dP|/P_s = %.3g (level run's peak ratio %.3f)\n",
                  integrator, offset, worst, peak);
      EXPECT_LT(worst, tol) << integrator << ", offset " << offset << " m";
      EXPECT_GT(peak, 1.1);  // the boards excite the truck: the comparison is not of constants
    }
  }
  static VehicleModel* vehicle_;
  static ModalBridge* bridge_;
};
VehicleModel* OffsetProfile::vehicle_ = nullptr;
ModalBridge* OffsetProfile::bridge_ = nullptr;

TEST_F(OffsetProfile, TheInitialStateIsTheRigidLift) {
  const Road level(0.0), up(1.0);
  const InitialVehicleState s0 = InitialState(On(level)), s1 = InitialState(On(up));
  EXPECT_EQ(s0.u.norm(), 0.0);  // level: the static position, exactly
  EXPECT_EQ((s0.P - vehicle_->StaticTyreLoads()).norm(), 0.0);
  // Every tyre point lifted by 1 m, the tyres carrying their static loads.
  const Eigen::VectorXd y = vehicle_->B() * s1.u;
  for (int i = 0; i < y.size(); ++i) EXPECT_NEAR(y(i), 1.0, 1e-12);
  EXPECT_LT(((s1.P - vehicle_->StaticTyreLoads()).array().abs() /
             vehicle_->StaticTyreLoads().array()).maxCoeff(), 1e-12);
}

TEST_F(OffsetProfile, NewmarkForcesDoNotSeeAConstantOffset) {
  NewmarkOptions o;
  o.dt = 5e-4;
  ExpectOffsetChangesNoForce("Newmark", [&](const Crossing& c) { return RunNewmark(c, o); }, kNewmarkTol);
}

TEST_F(OffsetProfile, CvodeForcesDoNotSeeAConstantOffset) {
  CvodeCrossingOptions o;
  o.output_dt = 1e-3;
  ExpectOffsetChangesNoForce("CVODE", [&](const Crossing& c) { return RunCvode(c, o); }, kCvodeTol);
}

}  // namespace
}  // namespace vbi

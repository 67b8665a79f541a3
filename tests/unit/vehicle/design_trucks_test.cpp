// design_trucks_test.cpp — the shipped design vehicles carry their codes' loads and geometry
// (AASHTO LRFD 3.6.1.2.2 design truck and 3.6.1.2.3 tandem; EN 1991-2 4.6.4 FLM3), and their
// estimated dynamic properties give a truck's frequencies (body 1 to 4 Hz, wheels below 25 Hz).
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/vehicle/vehicle_file.hpp"

namespace vbi {
namespace {

struct Code {
  const char* file;
  std::vector<double> axle_kN;  // per axle, both sides
  std::vector<double> x_m;      // axle stations behind axle 1
  double gauge_m;               // wheel spacing across
};

// Code values: within the file's rounding (to the kN and the cm).
constexpr double kLoadTol = 1e-9, kLengthTol = 1e-9;

TEST(DesignTrucks, CarryTheirCodesLoadsAndGeometry) {
  const Code codes[] = {
      {"aashto_hl93_truck.toml", {35, 145, 145}, {0, 4.3, 8.6}, 1.8},
      {"aashto_hl93_tandem.toml", {110, 110}, {0, 1.2}, 1.8},
      {"en1991_flm3.toml", {120, 120, 120, 120}, {0, 1.2, 7.2, 8.4}, 2.0},
  };
  for (const Code& c : codes) {
    SCOPED_TRACE(c.file);
    const VehicleModel v = LoadVehicleFile(std::string(VBI_SOURCE_DIR "/vehicles/") + c.file);
    std::map<double, double> load;  // by axle station
    std::map<double, std::vector<double>> ys;
    const Eigen::VectorXd P = v.StaticTyreLoads();
    for (int i = 0; i < v.ntyres(); ++i) {
      const Tyre& t = v.tyres()[static_cast<std::size_t>(i)];
      load[t.point.x] += P(i);
      ys[t.point.x].push_back(t.point.y);
    }
    ASSERT_EQ(load.size(), c.axle_kN.size());
    std::size_t k = 0;
    for (const auto& [x, p] : load) {
      EXPECT_NEAR(x, c.x_m[k], kLengthTol);
      EXPECT_NEAR(p, c.axle_kN[k] * 1e3, kLoadTol * p);
      ASSERT_EQ(ys[x].size(), 2u);
      EXPECT_NEAR(std::abs(ys[x][0] - ys[x][1]), c.gauge_m, kLengthTol);
      ++k;
    }
    const Eigen::VectorXd f = v.NaturalFrequenciesHz();
    EXPECT_GT(f.minCoeff(), 0.8);  // body bounce/pitch of a laden truck: 1-4 Hz
    EXPECT_LT(f.minCoeff(), 4.0);
    EXPECT_LT(f.maxCoeff(), 25.0);  // wheel hop of heavy axles: ~10-20 Hz
  }
}

}  // namespace
}  // namespace vbi

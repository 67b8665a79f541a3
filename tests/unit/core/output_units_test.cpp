// output_units_test.cpp — the unit system of outputs (output_units.hpp): which system a typed
// quantity and a file are in, the column names and factors in each system, and that US outputs
// pass through unchanged.
#include "vbi/core/output_units.hpp"

#include <string>

#include <gtest/gtest.h>

#include "vbi/core/config.hpp"

namespace vbi {
namespace {

// Exact unit definitions (NIST SP 811), independent of the tables in units.cpp.
constexpr double kIn = 0.0254, kFt = 0.3048, kLbf = 0.45359237 * 9.80665, kMph = 1609.344 / 3600;
// A factor is a quotient of two exact-looking decimals: a few ulps.
constexpr double kConv = 1e-14;

TEST(OutputUnits, TheSystemOfATypedQuantity) {
  EXPECT_EQ(UnitSystemOf("60 km/h"), UnitSystem::kSI);
  EXPECT_EQ(UnitSystemOf("16.7 m/s"), UnitSystem::kSI);
  EXPECT_EQ(UnitSystemOf("30 mph"), UnitSystem::kUS);
  EXPECT_EQ(UnitSystemOf("5 ft 7 in"), UnitSystem::kUS);
  EXPECT_EQ(UnitSystemOf("4000 lbf/in"), UnitSystem::kUS);
  EXPECT_EQ(UnitSystemOf("1.26e10 N*m^2"), UnitSystem::kSI);
  EXPECT_EQ(UnitSystemOf("0.5 ms"), std::nullopt);  // time: neither
  EXPECT_EQ(UnitSystemOf("2 %"), std::nullopt);
  EXPECT_EQ(UnitSystemOf("1 ft 2 cm"), std::nullopt);  // both
}

TEST(OutputUnits, AFileIsInTheSystemOfItsSpeedsThenOfItsLengths) {
  auto sys = [](const std::string& text) { return DetectUnitSystem(ConfigDocument::Parse(text, "t.toml")); };
  // Speeds first: two km/h against one mph, whatever the lengths.
  EXPECT_EQ(sys("a = \"1 ft\"\nb = \"2 ft\"\nc = [\"40 km/h\", \"60 km/h\", \"30 mph\"]\n"), UnitSystem::kSI);
  EXPECT_EQ(sys("a = \"1 m\"\n[[run]]\nspeed = \"30 mph\"\n"), UnitSystem::kUS);
  // A tie (or no speed): the lengths.
  EXPECT_EQ(sys("a = \"1 ft\"\nb = \"3 m\"\nc = \"4 in\"\nv = [\"30 mph\", \"50 km/h\"]\n"), UnitSystem::kUS);
  EXPECT_EQ(sys("[span]\nlength = \"30 m\"\nEI = \"3e9 lbf*in^2\"\n"), UnitSystem::kSI);  // EI is no length
  // Nothing to decide by: SI. Strings that are not quantities are ignored.
  EXPECT_EQ(sys("name = \"x\"\nt = \"0.5 ms\"\n"), UnitSystem::kSI);
}

TEST(OutputUnits, ColumnsInSiUnitsWithTheirFactors) {
  const OutputUnits si(UnitSystem::kSI);
  const OutputUnits us(UnitSystem::kUS);
  struct Case {
    const char* stem;
    OutQty q;
    const char *us, *si;
    double one_us;  ///< one US output unit in SI
    double factor;  ///< one US output unit in the SI output unit
  };
  const Case cases[] = {
      {"front_station", OutQty::kStation, "front_station_ft", "front_station_m", kFt, kFt},
      {"G1_defl", OutQty::kDisplacement, "G1_defl_in", "G1_defl_mm", kIn, kIn * 1e3},
      {"W1R_force", OutQty::kForce, "W1R_force_lbf", "W1R_force_kN", kLbf, kLbf * 1e-3},
      {"G1_shear", OutQty::kLargeForce, "G1_shear_kip", "G1_shear_kN", 1e3 * kLbf, kLbf},
      {"G1_moment", OutQty::kMoment, "G1_moment_kipft", "G1_moment_kNm", 1e3 * kLbf * kFt, kLbf * kFt},
      {"speed", OutQty::kSpeed, "speed_mph", "speed_kmh", kMph, kMph * 3.6},
      {"G1_accel", OutQty::kAcceleration, "G1_accel_g", "G1_accel_m_s2", 9.80665, 9.80665},
      {"t", OutQty::kTime, "t_s", "t_s", 1.0, 1.0},
      {"S1R_slip", OutQty::kNone, "S1R_slip", "S1R_slip", 1.0, 1.0},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(si.Column(c.stem, c.q), c.si) << c.us;
    EXPECT_EQ(us.Column(c.stem, c.q), c.us) << c.us;
    EXPECT_NEAR(si.FromSi(c.q, c.one_us), c.factor, kConv * c.factor) << c.us;
    EXPECT_NEAR(us.FromSi(c.q, c.one_us), 1.0, kConv) << c.us;
  }
  EXPECT_EQ(si.Column("peak_deflection", OutQty::kDisplacement), "peak_deflection_mm");
  EXPECT_EQ(si.Symbol(OutQty::kMoment), "kN·m");
  EXPECT_NEAR(si.FromSi(OutQty::kSpeed, 60 / 3.6), 60, kConv * 60);
  EXPECT_NEAR(si.ToSi(OutQty::kDisplacement, 25.4), kIn, kConv);
}

TEST(OutputUnits, UsOutputsPassThroughUnchanged) {
  const OutputUnits us(UnitSystem::kUS);
  EXPECT_EQ(us.FromSi(OutQty::kStation, 30.48), 30.48 / kFt);
  EXPECT_EQ(us.Column("speed", OutQty::kSpeed), "speed_mph");
  EXPECT_EQ(ParseUnitSystem("si"), UnitSystem::kSI);
  EXPECT_EQ(ParseUnitSystem("metric"), std::nullopt);
}

}  // namespace
}  // namespace vbi

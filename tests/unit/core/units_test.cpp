// units_test.cpp — quantities with units (units.hpp): values and dimensions of the forms the
// data files use, and the reasons given for strings that are not quantities.
#include "vbi/core/units.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace vbi {
namespace {

// Exact unit definitions (NIST SP 811), independent of the table in units.cpp.
constexpr double kIn = 0.0254, kFt = 0.3048, kLbm = 0.45359237, kG = 9.80665;
constexpr double kLbf = kLbm * kG;
// A quantity is a few products and sums of exact-looking decimals: a few ulps.
constexpr double kConv = 1e-14;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

// The reason ParseQuantity gives for `text`, or "" when it parses.
std::string Reason(const std::string& text) {
  try {
    ParseQuantity(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

void ExpectQuantity(const std::string& text, double si, const Dim& d) {
  SCOPED_TRACE(text);
  const Quantity q = ParseQuantity(text);
  EXPECT_NEAR(q.si, si, kConv * std::abs(si));
  EXPECT_EQ(q.dim, d) << "L^" << q.dim.L << " M^" << q.dim.M << " T^" << q.dim.T;
}

TEST(Units, CompoundLengthSumsItsTerms) {
  ExpectQuantity("5 ft 7 in", 67 * kIn, dim::kLength);
  ExpectQuantity("11 ft 6 in", 138 * kIn, dim::kLength);
  ExpectQuantity("  50 ft  ", 50 * kFt, dim::kLength);
  ExpectQuantity("1 m 20 cm 5 mm", 1.205, dim::kLength);
}

TEST(Units, StiffnessSpeedRatioAndRigidity) {
  ExpectQuantity("4000 lbf/in", 4000 * kLbf / kIn, dim::kStiffness);
  ExpectQuantity("30 mph", 30 * 1609.344 / 3600, dim::kVelocity);
  ExpectQuantity("2 %", 0.02, dim::kNone);
  ExpectQuantity("1.92e9 kip*in^2", 1.92e9 * 1000 * kLbf * kIn * kIn, dim::kFlexuralRigidity);
  ExpectQuantity("-0.75 in", -0.75 * kIn, dim::kLength);
  ExpectQuantity("10 Hz", 10, dim::kFrequency);
  ExpectQuantity("90 deg", M_PI / 2, dim::kNone);
  ExpectQuantity("850 lbm/ft", 850 * kLbm / kFt, dim::kMassPerLength);
  ExpectQuantity("70 psi", 70 * kLbf / (kIn * kIn), dim::kPressure);
  ExpectQuantity("0.5 ms", 5e-4, dim::kTime);
}

TEST(Units, UnitExpressionsWithPowersAndDenominators) {
  // lbf·s²/in is a mass (the report's lb-sec²/in).
  ExpectQuantity("1 lbf*s^2/in", kLbf / kIn, dim::kMass);
  ExpectQuantity("12 lbf*s/in", 12 * kLbf / kIn, dim::kDamping);
  // Everything after the first '/' is in the denominator.
  ExpectQuantity("3 N/m*s", 3, Dim{0, 1, -3});  // N/(m·s), not N·s/m
  ExpectQuantity("2000 kg*m^2", 2000, dim::kInertia);
  ExpectQuantity("9.80665 m/s^2", kG, dim::kAcceleration);
  // lbf = lbm·g exactly.
  ExpectQuantity("1 lbf", 1 * kLbm * kG, dim::kForce);
}

TEST(Units, UnknownUnitIsNamedWithTheKnownOnes) {
  const std::string r = Reason("5 furlong");
  EXPECT_TRUE(Contains(r, "unknown unit 'furlong' in \"5 furlong\""));
  EXPECT_TRUE(Contains(r, "known: m mm"));
  EXPECT_TRUE(Contains(Reason("4000 lbf/inch"), "unknown unit 'inch'"));
  EXPECT_TRUE(Contains(Reason("4000 lbf*/in"), "unknown unit ''"));
}

TEST(Units, MissingUnitAndMissingNumber) {
  EXPECT_EQ(Reason("4000"), "a number needs a unit");
  EXPECT_EQ(Reason("5 ft 7"), "a number needs a unit");
  EXPECT_TRUE(Contains(Reason("ft"), "expected a number at 'ft'"));
  EXPECT_EQ(Reason(""), "empty quantity");
  EXPECT_EQ(Reason("   "), "empty quantity");
}

TEST(Units, MixedDimensionsAreRejected) {
  EXPECT_EQ(Reason("5 ft 3 s"), "terms of a compound quantity must share one dimension");
  EXPECT_EQ(Reason("6360 lbf 2 lbm"), "terms of a compound quantity must share one dimension");
}

TEST(Units, NonFiniteValuesAreRejected) {
  EXPECT_EQ(Reason("nan ft"), "value is not finite");
  EXPECT_EQ(Reason("inf lbf"), "value is not finite");
  EXPECT_TRUE(Contains(Reason("1e999 m"), "expected a number"));  // out of double's range
}

TEST(Units, MalformedExpressions) {
  EXPECT_TRUE(Contains(Reason("1 lbf/in/s"), "two '/' in \"1 lbf/in/s\""));
  EXPECT_TRUE(Contains(Reason("1 kip*in^x"), "bad power 'x'"));
}

// Found by fuzzing (tests/fuzz/corpus/units/u_power_*): huge powers overflowed the dimension
// exponents (undefined behaviour) or read as 0 of a nonsense dimension.
TEST(Units, PowersAndExponentsAreBounded) {
  EXPECT_TRUE(Contains(Reason("1 ft^2147483647"), "power '2147483647' in \"1 ft^2147483647\" is out of range"));
  EXPECT_TRUE(Contains(Reason("1 m/m^-2147483648"), "out of range (-12 to 12)"));
  EXPECT_TRUE(Contains(Reason("1 m^13"), "out of range"));
  ExpectQuantity("1 m^12", 1.0, Dim{12, 0, 0});
  std::string many = "1 m^12";
  for (int i = 0; i < 8; ++i) many += "*m^12";
  EXPECT_TRUE(Contains(Reason(many), "dimension exponent beyond 99"));
  std::string tiny = "1 mm^12";
  for (int i = 0; i < 7; ++i) tiny += "*mm^12";  // 1e-288: still a double
  EXPECT_NO_THROW(ParseQuantity(tiny));
  tiny += "/km^12*km^12*km^12";                   // 1e-396: underflows to 0
  EXPECT_TRUE(Contains(Reason(tiny), "is out of range of a double"));
}

TEST(Units, DescriptionsAndSymbolsForMessagesAndHeaders) {
  EXPECT_EQ(DescribeDim(dim::kStiffness), "a stiffness (force/length), e.g. \"4000 lbf/in\"");
  EXPECT_EQ(DescribeDim(dim::kVelocity), "a speed, e.g. \"30 mph\"");
  EXPECT_TRUE(Contains(DescribeDim(Dim{4, 0, 0}), "L^4 M^0 T^0"));
  // Named SI units, as an engineer writes them (issue 18: `vbi keys` printed force [m*kg*s^-2]).
  EXPECT_EQ(SiSymbol(dim::kForce), "N");
  EXPECT_EQ(SiSymbol(dim::kStiffness), "N/m");
  EXPECT_EQ(SiSymbol(dim::kFlexuralRigidity), "N·m²");
  EXPECT_EQ(SiSymbol(dim::kDamping), "N·s/m");
  EXPECT_EQ(SiSymbol(Dim{4, 0, 0}), "m^4");  // no name: base units
  EXPECT_EQ(SiSymbol(dim::kNone), "1");
  EXPECT_EQ(SiSymbol(dim::kMass), "kg");
}

// ISO 8608 quantities: spatial frequency n in cycles/m and the displacement PSD Gd(n) in m^3.
TEST(Units, SpatialFrequencyAndDisplacementPsd) {
  const Quantity n = ParseQuantity("0.1 cycles/m");
  EXPECT_EQ(n.dim, dim::kSpatialFrequency);
  EXPECT_DOUBLE_EQ(n.si, 0.1);
  EXPECT_EQ(ParseQuantity("2.83 1/m").dim, dim::kSpatialFrequency);
  EXPECT_NEAR(ParseQuantity("1 cycle/ft").si, 1.0 / unit::kFoot, 1e-12);
  const Quantity g = ParseQuantity("16e-6 m^3");
  EXPECT_EQ(g.dim, dim::kDisplacementPsd);
  EXPECT_DOUBLE_EQ(g.si, 16e-6);
  EXPECT_NEAR(ParseQuantity("16 cm^3").si, 16e-6, 1e-18);
  EXPECT_TRUE(Contains(DescribeDim(dim::kSpatialFrequency), "\"0.1 cycles/m\""));
  EXPECT_TRUE(Contains(DescribeDim(dim::kDisplacementPsd), "\"16e-6 m^3\""));
}

}  // namespace
}  // namespace vbi

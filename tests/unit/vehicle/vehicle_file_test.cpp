// vehicle_file_test.cpp — reading a vehicle file (vehicle_file.hpp): what the reader builds
// from the axles (masses, c.g., damping from a ratio or a coefficient, tyres per side) and the
// error texts, which must name the file, the line and the key path of each mistake and give
// the rule, all problems of a file at once.
//
// The base file below is a made-up truck (not a real one: real vehicles live in vehicles/);
// each error test changes one value of it.
#include "vbi/vehicle/vehicle_file.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr double kIn = 0.0254, kFt = 0.3048, kLbm = 0.45359237, kG = 9.80665;
constexpr double kLbf = kLbm * kG;
// Unit conversions and a few sums and square roots: agreement to a few ulps.
constexpr double kConv = 1e-12;

constexpr const char* kFile = "class1.toml";

const std::string kBase = R"(schema = 1
kind = "vehicle"
name = "test_truck"

[[body]]
name = "frame"
dofs = ["bounce", "roll", "pitch"]
roll_radius_of_gyration = "2 ft"
pitch_radius_of_gyration = "4 ft"

[[axle]]
name = "1"
body = "frame"
position = "0 ft"
track = "6 ft"
static_load = "5000 lbf"
unsprung_mass = "600 lbm"
suspension_stiffness = "1000 lbf/in"
suspension_damping = "5 %"
tyre_stiffness = "4000 lbf/in"
tyres_per_side = 1
tyre_damping = "2 %"

[[axle]]
name = "2"
body = "frame"
position = "12 ft"
track = "6 ft 2 in"
static_load = "15000 lbf"
unsprung_mass = "1500 lbm"
suspension_stiffness = "3000 lbf/in"
suspension_damping = "12 lbf*s/in"
tyre_stiffness = "4000 lbf/in"
tyres_per_side = 2
tyre_damping = "2 %"
)";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

// `text` with the `nth` (0-based) occurrence of `from` replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to, int nth = 0) {
  std::size_t pos = text.find(from);
  for (int k = 0; k < nth && pos != std::string::npos; ++k) pos = text.find(from, pos + 1);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "\"" << from << "\" (occurrence " << nth << ") not in the base text";
    return text;
  }
  return text.replace(pos, from.size(), to);
}

// 1-based line of the `nth` occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle, int nth = 0) {
  std::size_t pos = text.find(needle);
  for (int k = 0; k < nth && pos != std::string::npos; ++k) pos = text.find(needle, pos + 1);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "\"" << needle << "\" not in the text";
    return -1;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// "class1.toml:<line>: " of the nth occurrence of `needle`.
std::string At(const std::string& text, const std::string& needle, int nth = 0) {
  return fmt::format("{}:{}: ", kFile, LineOf(text, needle, nth));
}

VehicleModel Read(const std::string& text) {
  ConfigDocument doc = ConfigDocument::Parse(text, kFile);
  VehicleModel v = ReadVehicle(doc.Root());
  doc.Finish();
  return v;
}

// The error text of reading `text` as LoadVehicleFile does (file errors first), "" if none.
std::string ErrorOf(const std::string& text) {
  ConfigDocument doc = ConfigDocument::Parse(text, kFile);
  try {
    ReadVehicle(doc.Root());
  } catch (const InputError& e) {
    try {
      doc.Finish();
    } catch (const InputError& f) {
      return f.what();
    }
    return std::string("(model) ") + e.what();
  }
  try {
    doc.Finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

const Tyre& TyreNamed(const VehicleModel& v, const std::string& name) {
  for (const auto& t : v.tyres())
    if (t.name == name) return t;
  throw std::runtime_error("no tyre " + name);
}
const Link& LinkNamed(const VehicleModel& v, const std::string& name) {
  for (const auto& l : v.links())
    if (l.name == name) return l;
  throw std::runtime_error("no link " + name);
}

TEST(VehicleFile, BaseFileBuildsBodyWheelsSuspensionsAndTyres) {
  const VehicleModel v = Read(kBase);
  EXPECT_EQ(v.name(), "test_truck");
  const std::vector<std::string> names = {"frame.bounce", "frame.roll", "frame.pitch", "1R.bounce",
                                          "1L.bounce",    "2R.bounce",  "2L.bounce"};
  EXPECT_EQ(v.dof_names(), names);
  ASSERT_EQ(v.bodies().size(), 5u);
  const RigidBody& frame = v.bodies()[0];
  // Sprung mass: the static loads over g minus the unsprung masses; c.g. at their centroid.
  const double m1 = 5000 * kLbf / kG - 600 * kLbm, m2 = 15000 * kLbf / kG - 1500 * kLbm;
  EXPECT_NEAR(frame.mass, m1 + m2, kConv * (m1 + m2));
  EXPECT_NEAR(frame.x_cg, 12 * kFt * m2 / (m1 + m2), kConv * 12 * kFt);
  EXPECT_NEAR(frame.roll_inertia, (m1 + m2) * std::pow(2 * kFt, 2), kConv * frame.roll_inertia);
  EXPECT_NEAR(frame.pitch_inertia, (m1 + m2) * std::pow(4 * kFt, 2), kConv * frame.pitch_inertia);
  // Wheels: half the axle's unsprung mass each, at ±track/2 (right is −y).
  EXPECT_NEAR(v.bodies()[1].mass, 300 * kLbm, kConv);
  EXPECT_NEAR(v.bodies()[1].y_cg, -3 * kFt, kConv);
  EXPECT_NEAR(v.bodies()[4].y_cg, 37 * kIn, kConv);
  // Static tyre loads: half the axle's static load per side.
  EXPECT_NEAR(TyreNamed(v, "1R").static_load, 2500 * kLbf, kConv * 2500 * kLbf);
  EXPECT_NEAR(TyreNamed(v, "2L").static_load, 7500 * kLbf, kConv * 7500 * kLbf);
  EXPECT_EQ(TyreNamed(v, "1L").path, "left");
  EXPECT_EQ(TyreNamed(v, "2R").path, "right");
}

TEST(VehicleFile, DampingIsARatioOfCriticalOrACoefficient) {
  const VehicleModel v = Read(kBase);
  // Axle 1: "5 %" of c_cr = 2√(k_s·m_corner), m_corner = load/(2g) − unsprung/2.
  const double ks1 = 1000 * kLbf / kIn;
  const double m_corner1 = 2500 * kLbf / kG - 300 * kLbm;
  EXPECT_NEAR(LinkNamed(v, "1R").damping, 0.05 * 2 * std::sqrt(ks1 * m_corner1),
              kConv * LinkNamed(v, "1R").damping);
  // Axle 2: "12 lbf*s/in" taken as it is, on both sides.
  EXPECT_NEAR(LinkNamed(v, "2R").damping, 12 * kLbf / kIn, kConv * 12 * kLbf / kIn);
  EXPECT_NEAR(LinkNamed(v, "2L").damping, 12 * kLbf / kIn, kConv * 12 * kLbf / kIn);
  // Tyre "2 %" of 2√(k_t·m_wheel).
  const double kt1 = 4000 * kLbf / kIn;
  EXPECT_NEAR(TyreNamed(v, "1L").damping, 0.02 * 2 * std::sqrt(kt1 * 300 * kLbm),
              kConv * TyreNamed(v, "1L").damping);
  // A coefficient for the tyre too.
  const VehicleModel c = Read(Replace(kBase, R"(tyre_damping = "2 %")", R"(tyre_damping = "3 lbf*s/in")"));
  EXPECT_NEAR(TyreNamed(c, "1R").damping, 3 * kLbf / kIn, kConv * 3 * kLbf / kIn);
}

TEST(VehicleFile, TyresPerSideMultipliesTheTyreStiffness) {
  const VehicleModel v = Read(kBase);
  const double kt = 4000 * kLbf / kIn;
  EXPECT_NEAR(TyreNamed(v, "1R").stiffness, kt, kConv * kt);      // tyres_per_side = 1
  EXPECT_NEAR(TyreNamed(v, "2R").stiffness, 2 * kt, kConv * kt);  // tyres_per_side = 2 (duals)
  EXPECT_NEAR(TyreNamed(v, "2L").stiffness, 2 * kt, kConv * kt);
  // The damping ratio applies to the combined stiffness: c = 2ζ√(2 k_t · m_wheel).
  EXPECT_NEAR(TyreNamed(v, "2L").damping, 0.02 * 2 * std::sqrt(2 * kt * 750 * kLbm),
              kConv * TyreNamed(v, "2L").damping);
  // Static loads do not depend on the tyre stiffness.
  EXPECT_NEAR(TyreNamed(v, "2L").static_load, 7500 * kLbf, kConv * 7500 * kLbf);
  // tyres_per_side defaults to 1.
  const VehicleModel d = Read(Replace(kBase, "tyres_per_side = 2\n", ""));
  EXPECT_NEAR(TyreNamed(d, "2R").stiffness, kt, kConv * kt);
}

TEST(VehicleFile, ShippedTruckCarriesItsTable16LoadsPerSide) {
  const VehicleModel v = LoadVehicleFile(VBI_SOURCE_DIR "/vehicles/brushy_creek_truck.toml");
  EXPECT_EQ(v.ndof(), 7);
  EXPECT_NEAR(TyreNamed(v, "1R").static_load, 3180 * kLbf, kConv * 3180 * kLbf);
  EXPECT_NEAR(TyreNamed(v, "1L").static_load, 3180 * kLbf, kConv * 3180 * kLbf);
  EXPECT_NEAR(TyreNamed(v, "2R").static_load, 8810 * kLbf, kConv * 8810 * kLbf);
  EXPECT_NEAR(TyreNamed(v, "2L").static_load, 8810 * kLbf, kConv * 8810 * kLbf);
}

// ------------------------------------------------------------------------------- errors

TEST(VehicleFileErrors, UnknownKeyNamesFileLineAndKey) {
  const std::string text = Replace(kBase, "tyres_per_side = 2\n", "tyres_per_side = 2\ntyre_pressure = \"70 psi\"\n");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, "tyre_pressure") + "axle[1].tyre_pressure: unknown key"));
}

TEST(VehicleFileErrors, MissingUnitNamesKeyAndExpectedDimension) {
  const std::string text = Replace(kBase, R"("4000 lbf/in")", R"("4000")");
  EXPECT_TRUE(Contains(ErrorOf(text),
                       At(text, R"("4000")") + R"(axle[0].tyre_stiffness = "4000": a number needs a )"
                       R"(unit; expected a stiffness (force/length), e.g. "4000 lbf/in")"));
}

TEST(VehicleFileErrors, WrongDimensionNamesKeyAndBothDimensions) {
  const std::string text = Replace(kBase, R"("4000 lbf/in")", R"("4000 lbf")", 1);
  EXPECT_TRUE(Contains(ErrorOf(text),
                       At(text, R"("4000 lbf")") + R"(axle[1].tyre_stiffness = "4000 lbf": wrong )"
                       R"(dimension (N); expected a stiffness (force/length))"));
}

TEST(VehicleFileErrors, NegativeMassIsRejected) {
  const std::string text = Replace(kBase, R"("600 lbm")", R"("-600 lbm")");
  EXPECT_TRUE(Contains(ErrorOf(text),
                       At(text, "-600 lbm") + R"(axle[0].unsprung_mass = "-600 lbm": must be > 0)"));
}

TEST(VehicleFileErrors, UnsprungMassMustBeLessThanStaticLoadOverG) {
  const std::string more = Replace(kBase, R"("1500 lbm")", R"("16000 lbm")");
  EXPECT_TRUE(Contains(ErrorOf(more), At(more, "16000 lbm") +
                                          R"(axle[1].unsprung_mass = "16000 lbm": must be less )"
                                          R"(than the axle's static load / g)"));
  // Equal (a weight of 5000 lbf is a mass of 5000 lbm: lbf = lbm·g exactly): no sprung mass.
  const std::string equal = Replace(kBase, R"("600 lbm")", R"("5000 lbm")");
  EXPECT_TRUE(Contains(ErrorOf(equal), At(equal, "5000 lbm") +
                                           R"(axle[0].unsprung_mass = "5000 lbm": must be less)"));
}

TEST(VehicleFileErrors, UnknownBodyNamesTheAxle) {
  const std::string text = Replace(kBase, R"(body = "frame")", R"(body = "cab")", 1);
  EXPECT_TRUE(Contains(ErrorOf(text),
                       At(text, R"(body = "cab")") +
                           R"(axle[1].body = "cab": names no [[body]] of this file)"));
}

TEST(VehicleFileErrors, PitchDofNeedsARadiusOfGyration) {
  const std::string text = Replace(kBase, "pitch_radius_of_gyration = \"4 ft\"\n", "");
  // A missing key is reported at the line of its table.
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "[[body]]") +
                                          "body[0].pitch_radius_of_gyration: missing; needed for "
                                          "the pitch dof"));
  // A radius is needed only for a dof the body has: without roll, no roll radius.
  const std::string no_roll = Replace(Replace(kBase, "roll_radius_of_gyration = \"2 ft\"\n", ""),
                                      R"(["bounce", "roll", "pitch"])", R"(["bounce", "pitch"])");
  EXPECT_EQ(ErrorOf(no_roll), "");
  EXPECT_EQ(Read(no_roll).ndof(), 6);
}

TEST(VehicleFileErrors, MissingKeyAndBadDampingAndTyresPerSide) {
  std::string text = Replace(kBase, "tyre_stiffness = \"4000 lbf/in\"\n", "");
  text = Replace(text, R"("12 lbf*s/in")", R"("12 lbf")");
  text = Replace(text, R"(suspension_damping = "5 %")", R"(suspension_damping = "150 %")");
  text = Replace(text, "tyres_per_side = 2", "tyres_per_side = 0");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, "[[axle]]") + "axle[0].tyre_stiffness: missing; expected a "
                                                 "stiffness (force/length)"));
  EXPECT_TRUE(Contains(e, At(text, "150 %") + R"(axle[0].suspension_damping = "150 %": a damping )"
                                              "ratio must be in [0 %, 100 %)"));
  EXPECT_TRUE(Contains(e, At(text, R"("12 lbf")") +
                              R"(axle[1].suspension_damping = "12 lbf": expected a ratio of )"
                              R"(critical ("5 %") or a coefficient ("10 lbf*s/in"))"));
  EXPECT_TRUE(Contains(e, At(text, "tyres_per_side = 0") +
                              "axle[1].tyres_per_side = 0: must be 1 (single) to 4"));
}

TEST(VehicleFileErrors, AllProblemsOfAFileAtOnceInLineOrder) {
  std::string text = Replace(kBase, R"("600 lbm")", R"("-600 lbm")");
  text = Replace(text, R"("1000 lbf/in")", R"("1000")");
  text = Replace(text, R"(track = "6 ft 2 in")", R"(track = "6 ft 2 s")");
  text = Replace(text, "kind = \"vehicle\"\n", "kind = \"vehicle\"\nwheelbase = \"12 ft\"\n");
  const std::string e = ErrorOf(text);
  const std::size_t p1 = e.find("wheelbase: unknown key");
  const std::size_t p2 = e.find("axle[0].unsprung_mass");
  const std::size_t p3 = e.find("axle[0].suspension_stiffness");
  const std::size_t p4 = e.find("axle[1].track");
  ASSERT_NE(p1, std::string::npos) << e;
  ASSERT_NE(p2, std::string::npos) << e;
  ASSERT_NE(p3, std::string::npos) << e;
  ASSERT_NE(p4, std::string::npos) << e;
  EXPECT_TRUE(p1 < p2 && p2 < p3 && p3 < p4) << e;
  EXPECT_TRUE(Contains(e, At(text, "6 ft 2 s") + R"(axle[1].track = "6 ft 2 s": terms of a compound )"
                                                 "quantity must share one dimension"));
  // The message is the problems only, one per line: no secondary model error.
  EXPECT_EQ(e.find("(model)"), std::string::npos) << e;
}

// ReadVehicle records file errors in the document rather than throwing unrelated model errors
// (its contract in vehicle_file.hpp): a callers' Finish() then names the real mistake.
// (The first reader built the model anyway and threw "tyre … carries no static load".)
TEST(VehicleFileErrors, ReadVehicleRecordsInsteadOfThrowingForRejectedAxleValues) {
  const struct {
    std::string from, to, key;
  } cases[] = {{"tyres_per_side = 1", "tyres_per_side = 0", "axle[0].tyres_per_side = 0"},
               {R"("1500 lbm")", R"("16000 lbm")", "axle[1].unsprung_mass"}};
  for (const auto& c : cases) {
    const std::string text = Replace(kBase, c.from, c.to);
    ConfigDocument doc = ConfigDocument::Parse(text, kFile);
    EXPECT_NO_THROW(ReadVehicle(doc.Root())) << c.to;
    try {
      doc.Finish();
      ADD_FAILURE() << "no error for " << c.to;
    } catch (const InputError& e) {
      EXPECT_TRUE(Contains(e.what(), At(text, c.to) + c.key));
    }
  }
}


// --- Nonlinear elements: [axle.friction], [axle.bump_stop], [axle.nonuniformity] -------------
const std::string kElements = R"(
[axle.friction]
kind = "leaf"
force = "400 lbf"
rate_length = "0.1 in"

[axle.bump_stop]
jounce_clearance = "1.5 in"
rebound_clearance = "2 in"
stiffness = "20000 lbf/in"

[axle.nonuniformity]
amplitude = "250 lbf"
rolling_radius = "19 in"
phase = "90 deg"
phase_left = "0 deg"
)";

TEST(VehicleFile, ElementsBecomeLinkLawsAndWheelForcesPerSide) {
  const VehicleModel v = Read(kBase + kElements);  // the sub-tables belong to the last axle
  const Link& l = LinkNamed(v, "2R");
  ASSERT_EQ(l.laws.size(), 2u);  // friction before the stops
  const LinkLaw& leaf = *l.laws[0];
  EXPECT_EQ(leaf.name(), "leaf");
  // From rest on a fresh branch the leaf force starts with slope F_c/β and tends to F_c.
  const LawStepRow start = leaf.StepRow(LawMemory{}, 0.0);
  EXPECT_NEAR(start.slope, 400 * kLbf / (0.1 * kIn), 1e-6 * start.slope);
  const LawStepRow far = leaf.StepRow(LawMemory{}, 1.0);
  EXPECT_NEAR(far.value + far.slope * 1.0, 400 * kLbf, 1e-6);
  const LinkLaw& stop = *l.laws[1];
  EXPECT_EQ(stop.name(), "bump stop");
  double state = 0;
  EXPECT_EQ(stop.OdeForce(-1.4 * kIn, 0.0, nullptr, nullptr, 1e-3, &state), 0.0);  // inside the 1.5 in
  EXPECT_NEAR(stop.OdeForce(-1.6 * kIn, 0.0, nullptr, nullptr, 1e-3, &state), -20000 * kLbf / kIn * 0.1 * kIn, 1e-6);
  EXPECT_EQ(state, -1.0);
  EXPECT_TRUE(LinkNamed(v, "1R").linear());
  EXPECT_EQ(v.link_laws().size(), 4u);  // leaf + stop on 2R and 2L
  EXPECT_NEAR(TyreNamed(v, "2R").nonuniformity.phase, M_PI / 2, 1e-12);
  EXPECT_NEAR(TyreNamed(v, "2L").nonuniformity.phase, 0.0, 1e-12);
  EXPECT_NEAR(TyreNamed(v, "2L").nonuniformity.amplitude, 250 * kLbf, 1e-9);
  EXPECT_TRUE(v.has_nonuniformity());
}

TEST(VehicleFileErrors, ElementValuesAreCheckedWithFileLineAndKey) {
  std::string text = kBase + kElements;
  text = Replace(text, R"(kind = "leaf")", R"(kind = "viscous")");
  text = Replace(text, R"("20000 lbf/in")", R"("-5 lbf/in")");
  text = Replace(text, R"(rolling_radius = "19 in")", R"(rolling_radius = "19 lbf")");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, R"("viscous")") + R"(axle[1].friction.kind = "viscous")"));
  EXPECT_TRUE(Contains(e, At(text, R"("-5 lbf/in")") + R"(axle[1].bump_stop.stiffness = "-5 lbf/in": must be > 0)"));
  EXPECT_TRUE(Contains(e, At(text, R"("19 lbf")") + R"(axle[1].nonuniformity.rolling_radius = "19 lbf")"));
}

TEST(VehicleFileErrors, RateLengthOnlyForLeafAndRequiredThere) {
  std::string coulomb = Replace(kBase + kElements, R"(kind = "leaf")", R"(kind = "coulomb")");
  EXPECT_TRUE(Contains(ErrorOf(coulomb), "axle[1].friction.rate_length = \"0.1 in\": only for kind = \"leaf\""));
  std::string leaf = Replace(kBase + kElements, "rate_length = \"0.1 in\"\n", "");
  EXPECT_TRUE(Contains(ErrorOf(leaf), "axle[1].friction.rate_length: missing"));
}

}  // namespace
}  // namespace vbi

// experiment_test.cpp — reading an experiment file (experiment.hpp): sweeps expanded into
// named runs, listed runs, findings, and the error texts (file, line, key path, value, rule).
//
// Arrays are shown in messages as toml++ prints them: [ 'a', 'b' ].
//
// ParseExperiment resolves `bridge` and `vehicle` relative to the name it is given, so the
// texts are named as if they were experiments/test.toml of the source tree (where
// ../bridges/brushy_creek.toml exists); nothing is written there.
#include "vbi/study/experiment.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

const fs::path kName = fs::path(VBI_SOURCE_DIR) / "experiments" / "test.toml";
constexpr double kMph = 0.44704;  // exact
constexpr double kConv = 1e-14;

const std::string kBase = R"(schema = 1
kind = "experiment"
name = "test"
bridge = "../bridges/brushy_creek.toml"
vehicle = "../vehicles/brushy_creek_truck.toml"

[route]
approach_length = "100 ft"

[[profile]]
name = "smooth"

[[profile]]
name = "N"
[[profile.feature]]
kind = "board"
path = "both"
position = "110 ft"
length = "24 in"
height = "0.75 in"

[[sweep]]
profiles = ["smooth", "N"]
speeds = ["10 mph", "30 mph"]
couplings = ["coupled", "one-way"]

[[run]]
profile = "N"
speed = "27.5 mph"
coupling = "forces-only"

[[run]]
name = "fast"
profile = "smooth"
speed = "60 mph"

[[finding]]
text = "deflection"
metric = "peak_deflection_in"
run = "N_30mph_coupled"
min = 0.07
max = 0.14
)";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "\"" << from << "\" not in the base text";
    return text;
  }
  return text.replace(pos, from.size(), to);
}

// "<file>:<line>: " of the first line of `text` that contains `needle`.
std::string At(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n');
  return fmt::format("{}:{}: ", kName.string(), line);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseExperiment(text, kName);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(Experiment, SweepsExpandIntoNamedRunsInOrder) {
  const ExperimentSpec e = ParseExperiment(kBase, kName);
  EXPECT_EQ(e.name, "test");
  EXPECT_TRUE(fs::equivalent(e.bridge_file, fs::path(VBI_SOURCE_DIR) / "bridges/brushy_creek.toml"));
  EXPECT_NEAR(e.approach_length, 100 * 0.3048, kConv);
  std::vector<std::string> names;
  for (const auto& r : e.runs) names.push_back(r.name);
  // Listed runs first, then each sweep: profiles × speeds × couplings, couplings innermost.
  const std::vector<std::string> expected = {
      "N_27.5mph_forces-only",  "fast",
      "smooth_10mph_coupled",   "smooth_10mph_one-way", "smooth_30mph_coupled",
      "smooth_30mph_one-way",   "N_10mph_coupled",      "N_10mph_one-way",
      "N_30mph_coupled",        "N_30mph_one-way"};
  EXPECT_EQ(names, expected);
  const RunSpec* r = e.Run("N_30mph_one-way");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->profile, "N");
  EXPECT_NEAR(r->speed, 30 * kMph, kConv);
  EXPECT_EQ(r->coupling, Coupling::kOneWay);
  EXPECT_EQ(e.Run("fast")->coupling, Coupling::kCoupled);  // the default
  EXPECT_EQ(e.Run("nope"), nullptr);
  ASSERT_EQ(e.findings.size(), 1u);
  EXPECT_EQ(e.findings[0].run, "N_30mph_coupled");
  EXPECT_EQ(e.findings[0].min, 0.07);
}

TEST(Experiment, RunNameKeepsTheSpeedAsTyped) {
  EXPECT_EQ(RunName("N", "30 mph", Coupling::kCoupled), "N_30mph_coupled");
  EXPECT_EQ(RunName("K", "60 mph", Coupling::kForcesOnly), "K_60mph_forces-only");
  EXPECT_EQ(RunName("L", "12.345 mph", Coupling::kOneWay), "L_12.345mph_one-way");
  EXPECT_EQ(RunName("smooth", "60 km/h", Coupling::kCoupled), "smooth_60kmh_coupled");
  EXPECT_EQ(RunName("smooth", "16.7 m/s", Coupling::kCoupled), "smooth_16.7mps_coupled");
  EXPECT_EQ(SpeedNamePart("20 ft/s"), "20fps");
  EXPECT_EQ(SpeedNamePart("1 km/min"), "1kmpmin");  // any other unit spelt out
}

// An SI file: runs named by the speeds as typed, outputs in SI by default.
TEST(Experiment, SiSpeedsNameTheRunsAndChooseSiOutputs) {
  std::string text = Replace(kBase, R"(speeds = ["10 mph", "30 mph"])", R"(speeds = ["40 km/h", "60 km/h"])");
  text = Replace(text, R"(speed = "27.5 mph")", R"(speed = "16.7 m/s")");
  text = Replace(text, R"(speed = "60 mph")", R"(speed = "100 km/h")");
  text = Replace(text, "run = \"N_30mph_coupled\"", "run = \"N_60kmh_coupled\"");
  const ExperimentSpec e = ParseExperiment(text, kName);
  ASSERT_NE(e.Run("N_60kmh_coupled"), nullptr);
  EXPECT_NEAR(e.Run("N_60kmh_coupled")->speed, 60 / 3.6, kConv);
  EXPECT_EQ(e.Run("N_60kmh_coupled")->speed_text, "60 km/h");
  EXPECT_NE(e.Run("smooth_40kmh_one-way"), nullptr);
  EXPECT_NE(e.Run("N_16.7mps_forces-only"), nullptr);
  // Speeds decide: four SI speeds (and one SI run) against none in US, though every length is in ft.
  EXPECT_EQ(e.output_units, UnitSystem::kSI);
  // The US file stays US.
  EXPECT_EQ(ParseExperiment(kBase, kName).output_units, UnitSystem::kUS);
}

TEST(Experiment, OutputUnitsKeyWinsOverTheFilesSystem) {
  const std::string us = Replace(kBase, "[[profile]]\nname = \"smooth\"", "[output]\nunits = \"si\"\n\n[[profile]]\nname = \"smooth\"");
  EXPECT_EQ(ParseExperiment(us, kName).output_units, UnitSystem::kSI);
  const std::string bad = Replace(kBase, "[[profile]]\nname = \"smooth\"", "[output]\nunits = \"metric\"\n\n[[profile]]\nname = \"smooth\"");
  EXPECT_TRUE(Contains(ErrorOf(bad), At(bad, "units = \"metric\"") + "output.units = \"metric\": must be one of"));
}

TEST(ExperimentErrors, TwoRunsOfOneNameAreNamedBoth) {
  // "30 mph" twice in a sweep gives N_30mph_coupled twice.
  const std::string text = Replace(kBase, R"(speeds = ["10 mph", "30 mph"])", R"(speeds = ["30 mph", "30 mph"])");
  const std::string err = ErrorOf(text);
  EXPECT_TRUE(Contains(err, At(text, "profiles = [") + "sweep[0].profiles"));
  EXPECT_TRUE(Contains(err, "run \"N_30mph_coupled\" is defined twice: by sweep[0] (profile N, speed \"30 mph\", "
                            "coupled) and by sweep[0] (profile N, speed \"30 mph\", coupled)"));
  // A [[run]] named like a sweep's run: both places named.
  const std::string named = Replace(kBase, "name = \"fast\"", "name = \"N_10mph_coupled\"");
  // ([[run]] tables are read before sweeps)
  EXPECT_TRUE(Contains(ErrorOf(named), "run \"N_10mph_coupled\" is defined twice: by run[1] (profile smooth, "
                                       "speed \"60 mph\", coupled) and by sweep[0] (profile N, speed \"10 mph\", coupled)"));
}

TEST(ExperimentErrors, UnknownProfileInARun) {
  const std::string text = Replace(kBase, "profile = \"N\"\nspeed", "profile = \"Q\"\nspeed");
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "profile = \"Q\"") +
                                          "run[0].profile = \"Q\": names no [[profile]] "
                                          "(profile \"Q\")"));
}

TEST(ExperimentErrors, UnknownProfileInASweep) {
  const std::string text = Replace(kBase, R"(profiles = ["smooth", "N"])", R"(profiles = ["smooth", "M"])");
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "profiles = [") +
                                          "sweep[0].profiles = [ 'smooth', 'M' ]: names no "
                                          "[[profile]] (profile \"M\")"));
}

TEST(ExperimentErrors, DuplicateRun) {
  // A listed run that the sweep also makes.
  const std::string text = Replace(kBase, "speed = \"27.5 mph\"\ncoupling = \"forces-only\"",
                                   "speed = \"30 mph\"\ncoupling = \"one-way\"");
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "profiles = [") +
                                          "sweep[0].profiles = [ 'smooth', 'N' ]: run "
                                          "\"N_30mph_one-way\" is defined twice"));
  // Two listed runs with the same name.
  const std::string named = Replace(kBase, "name = \"fast\"", "name = \"N_27.5mph_forces-only\"");
  EXPECT_TRUE(Contains(ErrorOf(named), "run[1].profile = \"smooth\": run "
                                       "\"N_27.5mph_forces-only\" is defined twice"));
}

TEST(ExperimentErrors, FindingNamingAnUnknownRun) {
  const std::string text = Replace(kBase, "run = \"N_30mph_coupled\"", "run = \"N_35mph_coupled\"");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, "run = \"N_35mph_coupled\"") +
                              "finding[0].run = \"N_35mph_coupled\": names no run of this "
                              "experiment (runs: N_27.5mph_forces-only, fast, smooth_10mph_coupled"));
}

TEST(ExperimentErrors, BadCouplingValue) {
  const std::string run = Replace(kBase, "coupling = \"forces-only\"", "coupling = \"two-way\"");
  EXPECT_TRUE(Contains(ErrorOf(run), At(run, "coupling = \"two-way\"") +
                                         "run[0].coupling = \"two-way\": must be one of: coupled, "
                                         "one-way, forces-only"));
  const std::string sweep = Replace(kBase, R"(couplings = ["coupled", "one-way"])",
                                    R"(couplings = ["coupled", "both"])");
  EXPECT_TRUE(Contains(ErrorOf(sweep), At(sweep, "couplings = [") +
                                           "sweep[0].couplings = [ 'coupled', 'both' ]: "
                                           "\"both\": must be coupled, one-way or forces-only"));
}

TEST(ExperimentErrors, SpeedWithoutUnitAndMissingFiles) {
  std::string text = Replace(kBase, "speed = \"60 mph\"", "speed = \"60\"");
  text = Replace(text, "../vehicles/brushy_creek_truck.toml", "../vehicles/no_such_truck.toml");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, "speed = \"60\"") + "run[1].speed = \"60\": a number needs a "
                                                       "unit; expected a speed, e.g. \"30 mph\""));
  EXPECT_TRUE(Contains(e, At(text, "vehicle = ") +
                              "vehicle = \"../vehicles/no_such_truck.toml\": file not found: " +
                              (kName.parent_path() / "../vehicles/no_such_truck.toml").string()));
}

TEST(ExperimentErrors, UnknownKeysAndABadSolverChoice) {
  std::string text = Replace(kBase, "[route]\n", "[route]\nlanes = 3\n");
  text = Replace(text, "[[profile]]\nname = \"smooth\"\n",
                 "[solver]\nnewmark = \"cubic\"\n\n[[profile]]\nname = \"smooth\"\n");
  const std::string e = ErrorOf(text);
  EXPECT_TRUE(Contains(e, At(text, "lanes") + "route.lanes: unknown key"));
  EXPECT_TRUE(Contains(e, At(text, "newmark = ") + "solver.newmark = \"cubic\": must be one of: "
                                                   "average, linear"));
}

}  // namespace
}  // namespace vbi

namespace vbi {
namespace {

// ------------------------------------------------ names that become parts of output paths

TEST(ExperimentNames, UnsafeNamesAreLocatedErrors) {
  struct Case {
    std::string from, to, needle, message;
  };
  const std::vector<Case> cases = {
      {"name = \"N\"", "name = \"../../../pwned\"", "pwned",
       "profile[1].name = \"../../../pwned\": '/' is not allowed in a name"},
      {"name = \"N\"", "name = \"K/2\"", "K/2", "profile[1].name = \"K/2\": '/' is not allowed"},
      {"name = \"test\"", "name = \"../x\"", "../x", "name = \"../x\": '/' is not allowed"},
      {"name = \"test\"", "name = \".hidden\"", ".hidden", "name = \".hidden\": must not start with '.'"},
      {"name = \"fast\"", "name = \"a..b\"", "a..b", "run[1].name = \"a..b\": must not contain \"..\""},
      {"name = \"fast\"", "name = \"my run\"", "my run", "run[1].name = \"my run\": a space is not allowed"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    std::string text = Replace(kBase, c.from, c.to);
    if (c.from == "name = \"N\"") {  // keep the runs and sweep pointing at the renamed profile
      text = Replace(text, "profiles = [\"smooth\", \"N\"]", "profiles = [\"smooth\"]");
      text = Replace(text, "profile = \"N\"\nspeed", "profile = \"smooth\"\nspeed");
      text = Replace(text, "run = \"N_30mph_coupled\"", "run = \"smooth_30mph_coupled\"");
    }
    EXPECT_TRUE(Contains(ErrorOf(text), At(text, c.to) + c.message));
  }
  // The safe set: letters, digits, _ - . +
  EXPECT_TRUE(ErrorOf(Replace(kBase, "name = \"fast\"", "name = \"v1.2_a-b+c\"")).empty());
}

// ------------------------------------------------------------ the root cause, not a symptom

TEST(ExperimentErrors, ABadRunIsReportedNotMissingRuns) {
  // An experiment whose only run or sweep is bad.
  const std::string one = Replace(Replace(kBase, R"([[sweep]]
profiles = ["smooth", "N"]
speeds = ["10 mph", "30 mph"]
couplings = ["coupled", "one-way"]
)", ""), "run = \"N_30mph_coupled\"", "run = \"fast\"");
  for (const std::string bad : {"\"30 s\"", "\"0 mph\"", "\"-30 mph\""}) {
    SCOPED_TRACE(bad);
    std::string text = Replace(one, "speed = \"27.5 mph\"", "speed = " + bad);
    text = Replace(text, "speed = \"60 mph\"", "speed = " + bad);
    const std::string e = ErrorOf(text);
    EXPECT_TRUE(Contains(e, At(text, "speed = " + bad) + "run[0].speed = " + bad));
    EXPECT_FALSE(Contains(e, "at least one [[run]]")) << e;
  }
  const std::string sweep_only = Replace(Replace(Replace(kBase, "couplings = [\"coupled\", \"one-way\"]",
                                                         "couplings = [\"coupld\"]"),
                                                 "[[run]]\nprofile = \"N\"\nspeed = \"27.5 mph\"\ncoupling = \"forces-only\"\n", ""),
                                         "[[run]]\nname = \"fast\"\nprofile = \"smooth\"\nspeed = \"60 mph\"\n", "");
  const std::string e = ErrorOf(sweep_only);
  EXPECT_TRUE(Contains(e, "sweep[0].couplings = [ 'coupld' ]: \"coupld\": must be coupled, one-way or forces-only"));
  EXPECT_FALSE(Contains(e, "at least one [[run]]")) << e;
}

TEST(ExperimentErrors, IntegersThatDoNotFitAndQuantitiesThatOverflow) {
  std::string text = Replace(kBase, "[[profile]]\nname = \"smooth\"",
                             "[solver]\noutput_every = 4294967297\n\n[[profile]]\nname = \"smooth\"");
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "4294967297") +
                                          "solver.output_every = 4294967297: too large: must be from"));
  // Finite as written, infinite in SI: 1e308 mi = 1.6e311 m.
  text = Replace(kBase, "approach_length = \"100 ft\"", "approach_length = \"1e308 mi\"");
  EXPECT_TRUE(Contains(ErrorOf(text), At(text, "1e308 mi") +
                                          "route.approach_length = \"1e308 mi\": too large: overflows to "
                                          "infinity in SI units; expected a length"));
}

TEST(ExperimentErrors, AnEmptyFileSaysSo) {
  const std::string e = ErrorOf("# only a comment\n");
  EXPECT_TRUE(Contains(e, kName.string() + ": the file is empty (no keys)"));
  EXPECT_FALSE(Contains(e, ":0:")) << e;
}

}  // namespace
}  // namespace vbi

namespace vbi {
namespace {

// A measured feature's `scale` multiplies the file's elevations (the IH-35 diagnosis's
// roughness_amplitude sets it in memory instead of writing scaled copies of the file).
TEST(Experiment, MeasuredFeatureScaleMultipliesTheElevations) {
  const std::string feature = R"([[profile.feature]]
kind = "board"
path = "both"
position = "110 ft"
length = "24 in"
height = "0.75 in")";
  const std::string measured = R"([[profile.feature]]
kind = "measured"
path = "left"
file = "data/ih35_r1_standin_left.csv")";
  const ExperimentSpec one = ParseExperiment(Replace(kBase, feature, measured), kName);
  const ExperimentSpec half = ParseExperiment(Replace(kBase, feature, measured + "\nscale = \"50 %\""), kName);
  const auto& a = one.Profile("N").features.at(0);
  const auto& b = half.Profile("N").features.at(0);
  ASSERT_EQ(a.z.size(), b.z.size());
  ASSERT_GT(a.z.size(), 10u);
  double largest = 0;
  for (std::size_t i = 0; i < a.z.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.z[i], 0.5 * a.z[i]) << i;
    largest = std::max(largest, std::abs(a.z[i]));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_EQ(b.scale, 0.5);
  EXPECT_THROW(ParseExperiment(Replace(kBase, feature, measured + "\nscale = \"-10 %\""), kName), InputError);
}

}  // namespace
}  // namespace vbi

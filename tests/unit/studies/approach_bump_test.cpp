// approach_bump_test.cpp — the approach-bump study's limits chosen in the experiment
// (`[approach_bump] limits`, `criterion`: issue 18, they were fixed at AASHTO's 0.15 / 0.33 /
// 0.75 on the tyre force), and the report's word when a step sits on a rough road.
#include "vbi/studies/approach_bump/approach_bump.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"

namespace vbi {
namespace {
namespace fs = std::filesystem;

using Scratch = testing::ScratchDir;

// Brushy Creek, the class I truck at 30 mph over a level deck and 1 and 2 in steps (3 runs),
// with `extra` after the profiles.
std::string Experiment(const std::string& extra, const std::string& step2_extra = "") {
  return fmt::format(R"(schema = 1
kind = "experiment"
name = "bump_test"
bridge = "{0}/bridges/brushy_creek.toml"
vehicle = "{0}/vehicles/class_I.toml"
tyre_envelope = "8 in"
[route]
approach_length = "100 ft"
[solver]
time_step = "1 ms"
free_vibration = "0.2 s"
steps_per_period = 0
[output]
time_series = false
[[profile]]
name = "level"
[[profile]]
name = "step_1in"
[[profile.feature]]
kind = "step"
path = "both"
position = "100 ft"
height = "1 in"
[[profile]]
name = "step_2in"
[[profile.feature]]
kind = "step"
path = "both"
position = "100 ft"
height = "2 in"
{1}
[[sweep]]
profiles = ["level", "step_1in", "step_2in"]
speeds = ["30 mph"]
{2}
)",
                     VBI_SOURCE_DIR, step2_extra, extra);
}

// The study's report section of the experiment in `text` (its runs run).
std::string BumpSection(const Scratch& s, const std::string& text, bool run = true) {
  const StudyModel m = LoadStudy(s.Write("e.toml", text));
  const std::vector<RunOutcome> runs = run ? RunStudy(m, 2) : std::vector<RunOutcome>{};
  OutputDir out(s.dir() / "out", true);
  for (const StudyUse& u : m.experiment.studies)
    if (u.study->name() == "approach_bump") return u.study->Write(m, *u.settings, runs, out).section;
  ADD_FAILURE() << "no approach_bump study";
  return "";
}

TEST(ApproachBump, LimitsAndCriterionFromTheExperiment) {
  Scratch s("vbi_bump");
  const std::string aashto = BumpSection(s, Experiment(""));
  EXPECT_NE(aashto.find("| ≤ 0.15 | ≤ 0.33 | ≤ 0.75 |"), std::string::npos) << aashto;
  EXPECT_NE(aashto.find("AASHTO LRFD dynamic load allowances"), std::string::npos);
  // EN 1991-2 4.6.1(6) near a joint (Δφ_fat = 1.3) and a user's 10 %, on the moment's DAF.
  const std::string own =
      BumpSection(s, Experiment("[approach_bump]\nlimits = [\"30 %\", \"10 %\"]\ncriterion = \"moment\"\n"));
  EXPECT_NE(own.find("| ≤ 0.1 | ≤ 0.3 |"), std::string::npos) << own;
  EXPECT_NE(own.find("the girder's moment DAF − 1"), std::string::npos) << own;
  EXPECT_EQ(own.find("≤ 0.75"), std::string::npos) << own;
  // The height for a limit on the deck impact differs from the one on the girder DAF (the
  // tyre force is amplified far more than the girder moment by a step).
  const std::string deck = BumpSection(s, Experiment("[approach_bump]\nlimits = [\"30 %\"]\n"));
  const std::string moment = BumpSection(s, Experiment("[approach_bump]\nlimits = [\"30 %\"]\ncriterion = \"moment\"\n"));
  const auto row = [](const std::string& md) { return md.substr(md.find("| class_I | step | 30 |")); };
  EXPECT_NE(row(deck).substr(0, row(deck).find('\n')), row(moment).substr(0, row(moment).find('\n')));
}

TEST(ApproachBump, BadLimitsAreLocatedErrors) {
  Scratch s("vbi_bump");
  auto error = [&](const std::string& table) {
    try {
      LoadStudy(s.Write("e.toml", Experiment(table)));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[approach_bump]\ncriterion = \"torque\"\n").find("approach_bump.criterion = \"torque\""),
            std::string::npos);
  EXPECT_NE(error("[approach_bump]\nlimits = [\"-5 %\"]\n").find("approach_bump.limits"), std::string::npos);
  EXPECT_NE(error("[approach_bump]\nlimits = [\"30 %\", \"30 %\"]\n").find("a limit is given twice"),
            std::string::npos);
}

// Issue 18: a step combined with an iso8608 road wrote no bump.csv and said nothing.
TEST(ApproachBump, AStepOnARoughRoadSaysWhyThereAreNoBumpTables) {
  Scratch s("vbi_bump");
  const std::string rough = "[[profile.feature]]\nkind = \"iso8608\"\nclass = \"A\"\nlength = \"400 ft\"\nseed = 3\npaths = \"identical\"\n";
  const std::string md = BumpSection(s, Experiment("", rough), false);
  EXPECT_NE(md.find("No bump tables"), std::string::npos) << md;
  EXPECT_NE(md.find("profile step_2in holds a step or ramp among other features"), std::string::npos) << md;
}

}  // namespace
}  // namespace vbi

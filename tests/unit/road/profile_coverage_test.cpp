// profile_coverage_test.cpp — closed-form profile features must lie where the tyres roll
// (CheckFeaturesOnRoad): a feature no tyre reaches is a located error, one partly off the
// rolled stretch a warning; implausible sizes are warnings (ImplausibleFeatures). Through
// LoadStudy: a board typed beyond the route's end is refused with its file, line and key.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/study/study.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\" not in:\n" << text;
}

ProfileSpec Board(double position, double length, std::string name = "N") {
  ProfileFeature f{"board", "both", position, length, 0.02};
  f.origin = "x.toml:20: profile[0].feature[1]";
  ProfileSpec p;
  p.name = std::move(name);
  p.features = {f};
  return p;
}

std::string ErrorOf(const std::vector<ProfileSpec>& p, const std::vector<RolledStretch>& r) {
  try {
    CheckFeaturesOnRoad(p, r, "the route");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::vector<RolledStretch> kTwoRuns = {{"N", "N_10mph", -5.0, 90.0}, {"N", "N_60mph", -5.0, 120.0}};

TEST(ProfileFeaturesOnRoad, FeaturesOnTheRoadPass) {
  EXPECT_TRUE(CheckFeaturesOnRoad({Board(30.0, 0.3)}, kTwoRuns, "r").empty());
  // A step's edge is what it changes; a measured profile is CheckProfilesCoverRoute's.
  ProfileSpec step;
  step.name = "N";
  step.features.push_back({"step", "both", 0.0, 0.0, 0.025});
  ProfileFeature measured{"measured", "both", 500.0};
  measured.s = {0.0, 1.0};
  measured.z = {0.0, 0.0};
  step.features.push_back(measured);
  EXPECT_TRUE(CheckFeaturesOnRoad({step}, kTwoRuns, "r").empty());
  // A profile no run uses is not checked.
  EXPECT_TRUE(CheckFeaturesOnRoad({Board(900.0, 0.3, "unused")}, kTwoRuns, "r").empty());
}

TEST(ProfileFeaturesOnRoad, AFeatureNoTyreReachesIsALocatedError) {
  const std::string beyond = ErrorOf({Board(300.0, 0.3)}, kTwoRuns);
  EXPECT_TRUE(Contains(beyond, "x.toml:20: profile[0].feature[1].position = 300.000 m (profile \"N\", "
                               "board at 300.000 to 300.300 m): lies beyond the end of the road: the "
                               "tyres of the 2 runs on this profile roll over stations -5.000 to "
                               "120.000 m (the route)"));
  EXPECT_TRUE(Contains(beyond, "move it (position) or lengthen the route"));
  const std::string before = ErrorOf({Board(-30.0, 0.3)}, kTwoRuns);
  EXPECT_TRUE(Contains(before, "position = -30.000 m (profile \"N\", board at -30.000 to -29.700 m): "
                               "lies before the start of the road"));
  // Every such feature at once.
  ProfileSpec two = Board(300.0, 0.3);
  two.features.push_back({"ramp", "left", -50.0, 10.0, 0.05});
  const std::string both = ErrorOf({two}, kTwoRuns);
  EXPECT_TRUE(Contains(both, "board at 300.000"));
  EXPECT_TRUE(Contains(both, "ramp at -50.000 to -40.000 m): lies before the start"));
}

TEST(ProfileFeaturesOnRoad, AFeaturePartlyOffTheRoadIsAWarningNamingTheRun) {
  // 100 to 101 m: inside the 60 mph run's stretch, beyond the 10 mph run's end (90 m).
  const std::vector<std::string> w = CheckFeaturesOnRoad({Board(89.5, 1.0)}, kTwoRuns, "the route");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Contains(w[0], "x.toml:20: profile[0].feature[1].position = 89.500 m (profile \"N\", "
                             "board at 89.500 to 90.500 m): partly off the road: run N_10mph's tyres "
                             "roll over stations -5.000 to 90.000 m (the route), so 0.500 m of its "
                             "1.000 m are not rolled over in that run"));
}

TEST(ProfileFeaturesOnRoad, ImplausibleSizesAreWarnings) {
  ProfileSpec p = Board(30.0, 10 * unit::kFoot);  // a 10 ft "board"
  p.features.push_back({"half_sine", "both", 40.0, 1.0, 0.5});  // half a metre high
  p.features.push_back({"board", "both", 50.0, 12 * unit::kInch, 0.75 * unit::kInch});  // the report's
  const std::vector<std::string> w = ImplausibleFeatures({p});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(Contains(w[0], "x.toml:20: profile[0].feature[1].length = 3.048 m (profile \"N\"): a board "
                             "this long is a raised plateau, not a plank"));
  EXPECT_TRUE(Contains(w[1], "profile \"N\" feature[1] (half_sine): height = 0.500 m"));
}

// A diagnosis candidate's feature (set by a program's overlay) is deliberate: no warning.
TEST(ProfileFeaturesOnRoad, FeaturesSetByAProgramAreNotWarnedAbout) {
  ProfileSpec p = Board(30.0, 48 * unit::kInch);  // a 4-ft patch, e.g. scale_frame_patch at its bound
  EXPECT_EQ(ImplausibleFeatures({p}).size(), 1u);
  p.features.back().by_program = true;
  EXPECT_TRUE(ImplausibleFeatures({p}).empty());
}

// Through LoadStudy: the file, line and key of the board, the stretch of the run.
TEST(ProfileFeaturesOnRoad, LoadStudyRefusesABoardBeyondTheRoute) {
  const fs::path dir = fs::temp_directory_path() / ("vbi_feature_road_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "beyond.toml";
  std::ofstream(file) << "schema = 1\nkind = \"experiment\"\nname = \"beyond\"\n"
                         "vehicle = \"" << (fs::path(VBI_SOURCE_DIR) / "vehicles/class_I.toml").string() << "\"\n"
                         "[route]\nlength = \"200 m\"\n"
                         "[[profile]]\nname = \"B\"\n[[profile.feature]]\nkind = \"board\"\npath = \"both\"\n"
                         "position = \"2000 ft\"\nlength = \"12 in\"\nheight = \"1 in\"\n"
                         "[[run]]\nprofile = \"B\"\nspeed = \"30 mph\"\n";
  try {
    LoadStudy(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), file.string() + ":9: profile[0].feature[0].position = 609.600 m "
                                   "(profile \"B\", board at 609.600 to 609.905 m): lies beyond the end "
                                   "of the road: the tyres of the 1 run on this profile roll over stations "));
    EXPECT_TRUE(Contains(e.what(), "(the first axle starts at station 0; route.length = 200.000 m; then "));
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace vbi

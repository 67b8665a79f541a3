// profile_spec_test.cpp — reading profiles: the TOML tables (values, units, and error texts
// that name file, line and key) and measured-profile CSV files (parsing, and error texts that
// name file and line).
#include "vbi/road/profile_spec.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"
#include "vbi/road/road_profile.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

constexpr double kIn = unit::kInch;
constexpr double kFt = unit::kFoot;
// Unit conversions are products of exact-looking decimals: a few ulps apart.
constexpr double kConv = 1e-12;

const fs::path kData = fs::path(VBI_SOURCE_DIR) / "tests/unit/road/data";

// EXPECT_TRUE(Contains(text, part)) prints the whole text when the part is missing.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

// A scratch folder for this test, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("vbi_road_" + std::string(info->name()) + "_" + std::to_string(getpid()) + "_" +
             std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The InputError text of reading `file`, or "" when it reads.
std::string CsvError(const fs::path& file) {
  try {
    ReadProfileCsv(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// Reads all profiles of a TOML text named `name`; returns Finish()'s error text ("" if none).
std::string TomlError(const std::string& text, const fs::path& name,
                      std::vector<ProfileSpec>* out = nullptr) {
  try {
    ConfigDocument doc = ConfigDocument::Parse(text, name);
    std::vector<ProfileSpec> specs = ReadProfiles(doc.Root());
    doc.Finish();
    if (out) *out = std::move(specs);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// CSV

TEST(road_ProfileCsv, ReadsTheTestFileInSi) {
  const ProfileSamples p = ReadProfileCsv(kData / "measured_small.csv");
  ASSERT_EQ(p.s.size(), 4u);
  ASSERT_EQ(p.z.size(), 4u);
  const double s[] = {0, 10, 20, 30}, z[] = {0, 1, -1, 0.5};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.s[i], s[i] * kFt, kConv);
    EXPECT_NEAR(p.z[i], z[i] * kIn, kConv);
  }
}

TEST(road_ProfileCsv, AcceptsEachUnitCommentsBlankLinesSpacesAndCrlf) {
  ScratchDir dir;
  const fs::path f = dir.Write("units.csv",
                               "# comment\r\n\r\n station_m , elevation_mm \r\n"
                               "0, 0\r\n 1.5 ,+2\r\n# another\r\n3,-1e1\r\n");
  const ProfileSamples p = ReadProfileCsv(f);
  ASSERT_EQ(p.s.size(), 3u);
  EXPECT_DOUBLE_EQ(p.s[1], 1.5);
  EXPECT_DOUBLE_EQ(p.z[1], 0.002);
  EXPECT_DOUBLE_EQ(p.z[2], -0.01);
  const ProfileSamples q = ReadProfileCsv(dir.Write("in.csv", "station_in,elevation_m\n0,0\n12,1\n"));
  EXPECT_NEAR(q.s[1], 1 * kFt, kConv);
  EXPECT_DOUBLE_EQ(q.z[1], 1.0);
}

TEST(road_ProfileCsv, BadLinesAreAllReportedWithFileAndLine) {
  ScratchDir dir;
  const fs::path f = dir.Write("bad.csv",
                               "station_ft,elevation_in\n"  // 1
                               "0,0\n"                      // 2
                               "1,2,3\n"                    // 3: three columns
                               "2,abc\n"                    // 4: not a number
                               "3,nan\n"                    // 5: NaN
                               "2,1\n"                      // 6: fine (after 0 on line 2)
                               "1.5,1\n"                    // 7: station goes back
                               "4\n"                        // 8: one column
                               ",1\n");                     // 9: empty station
  const std::string e = CsvError(f);
  const std::string name = f.string();
  EXPECT_TRUE(Contains(e, name + ":3: 3 fields, but the header (line 1) has 2 columns"));
  EXPECT_TRUE(Contains(e, name + ":4: elevation \"abc\" is not a number; expected a number"));
  EXPECT_TRUE(Contains(e, name + ":5: elevation \"nan\" is not finite; expected a finite number"));
  EXPECT_TRUE(Contains(e, name + ":7: station 1.5 is not greater than 2 (line 6); stations must "
                                 "strictly increase"));
  EXPECT_TRUE(Contains(e, name + ":8: 1 field, but the header (line 1) has 2 columns"));
  EXPECT_TRUE(Contains(e, name + ":9: station \"\" is empty; expected a number"));
  EXPECT_EQ(e.find(":6:"), std::string::npos) << e;
}

TEST(road_ProfileCsv, HeaderErrors) {
  ScratchDir dir;
  EXPECT_TRUE(Contains(CsvError(dir.Write("u.csv", "station_yd,elevation_in\n0,0\n1,1\n")),
              "u.csv:1: unknown unit \"yd\" in column \"station_yd\"; accepted units: "
                        "m, mm, ft, in"));
  EXPECT_TRUE(Contains(CsvError(dir.Write("n.csv", "# c\nx_ft,elevation_in\n0,0\n1,1\n")),
              "n.csv:2: column 1 is \"x_ft\"; expected the header"));
  EXPECT_TRUE(Contains(CsvError(dir.Write("nohead.csv", "0,0\n1,1\n")),
              "nohead.csv:1: column 1 is \"0\""));
  EXPECT_TRUE(Contains(CsvError(dir.Write("three.csv", "station_m,elevation_m,x\n")),
              "three.csv:1: header \"station_m,elevation_m,x\" has 3 columns"));
  EXPECT_TRUE(Contains(CsvError(dir.Write("empty.csv", "# nothing\n")), "empty.csv: no header"));
  EXPECT_TRUE(Contains(CsvError(dir.Write("one.csv", "station_m,elevation_m\n0,0\n")),
              "one.csv:1: 1 data row(s) after the header; expected at least 2"));
  EXPECT_TRUE(Contains(CsvError(dir.path() / "missing.csv"),
              "missing.csv: cannot open the profile file"));
}

// ---------------------------------------------------------------------------------------------
// TOML

TEST(road_ReadProfile, ReadsTheFormatOfTheExperimentFiles) {
  // Named as if it lay in the data folder, so that "measured_small.csv" resolves there.
  const std::string text = R"(
[[profile]]
name = "N"
description = "a board on both paths, a measured left path"
[[profile.feature]]
kind = "board"
path = "both"
position = "110 ft"
length = "12 in"
height = "0.75 in"
[[profile.feature]]
kind = "measured"
path = "left"
file = "measured_small.csv"
offset = "100 ft"
[[profile.feature]]
kind = "step"
path = "right"
position = "0.5 m"
height = "-10 mm"

[[profile]]
name = "smooth"
)";
  std::vector<ProfileSpec> specs;
  ASSERT_EQ(TomlError(text, kData / "experiment.toml", &specs), "");
  ASSERT_EQ(specs.size(), 2u);
  const ProfileSpec& n = specs[0];
  EXPECT_EQ(n.name, "N");
  EXPECT_EQ(n.description, "a board on both paths, a measured left path");
  ASSERT_EQ(n.features.size(), 3u);
  EXPECT_EQ(n.features[0].kind, "board");
  EXPECT_EQ(n.features[0].path, "both");
  EXPECT_NEAR(n.features[0].s0, 110 * kFt, kConv);
  EXPECT_NEAR(n.features[0].length, 12 * kIn, kConv);
  EXPECT_NEAR(n.features[0].height, 0.75 * kIn, kConv);
  EXPECT_EQ(n.features[1].kind, "measured");
  EXPECT_NEAR(n.features[1].s0, 100 * kFt, kConv);
  ASSERT_EQ(n.features[1].s.size(), 4u);
  EXPECT_NEAR(n.features[1].z[1], 1 * kIn, kConv);
  EXPECT_EQ(n.features[1].file.filename(), "measured_small.csv");
  EXPECT_EQ(n.features[2].length, 0.0);
  EXPECT_DOUBLE_EQ(n.features[2].height, -0.01);
  EXPECT_TRUE(specs[1].features.empty());
  EXPECT_EQ(specs[1].description, "");

  // And it evaluates: the measured profile is 0.5 in at 105 ft and 0.9 in at 110.5 ft, where
  // the board adds 0.75 in.
  RoadProfile left(n, "left", 0.0), right(n, "right", 0.0);
  EXPECT_NEAR(left.Elevation(105 * kFt), 0.5 * kIn, kConv);
  EXPECT_NEAR(left.Elevation(110.5 * kFt), 0.9 * kIn + 0.75 * kIn, kConv);
  EXPECT_NEAR(right.Elevation(110.5 * kFt), 0.75 * kIn - 0.01, kConv);
}

TEST(road_ReadProfile, ErrorsNameFileLineAndKeyAllAtOnce) {
  const std::string text =
      "[[profile]]\n"               // 1
      "name = \"bad\"\n"            // 2
      "[[profile.feature]]\n"       // 3
      "kind = \"board\"\n"          // 4
      "path = \"both\"\n"           // 5
      "position = \"110 ft\"\n"     // 6
      "length = \"12 lbf\"\n"       // 7: wrong dimension
      "height = \"0.75 in\"\n"      // 8
      "[[profile.feature]]\n"       // 9
      "kind = \"board\"\n"          // 10
      "path = \"left\"\n"           // 11
      "position = \"120 ft\"\n"     // 12
      "length = \"-12 in\"\n"       // 13: negative
      "height = \"0.75\"\n"         // 14: no unit
      "heigth = \"1 in\"\n"         // 15: unknown key
      "[[profile.feature]]\n"       // 16
      "kind = \"bumpy\"\n"          // 17: unknown kind
      "path = \"middle\"\n"         // 18: unknown path
      "position = \"1 ft\"\n"       // 19
      "[[profile.feature]]\n"       // 20
      "kind = \"ramp\"\n"           // 21: no path, no position
      "length = \"1 ft\"\n"         // 22
      "height = \"1 in\"\n";        // 23
  const std::string e = TomlError(text, "exp.toml");
  EXPECT_TRUE(Contains(e, "exp.toml:7: profile[0].feature[0].length = \"12 lbf\": wrong "
                           "dimension (N); expected a length, e.g. \"50 ft\""));
  EXPECT_TRUE(Contains(e, "exp.toml:13: profile[0].feature[1].length = \"-12 in\": must be > 0"));
  EXPECT_TRUE(Contains(e, "exp.toml:14: profile[0].feature[1].height = \"0.75\": a number needs "
                           "a unit"));
  EXPECT_TRUE(Contains(e, "exp.toml:15: profile[0].feature[1].heigth: unknown key"));
  EXPECT_TRUE(Contains(e, "exp.toml:17: profile[0].feature[2].kind = \"bumpy\": must be one of: "
                           "board, step, half_sine, full_sine, ramp, measured"));
  EXPECT_TRUE(Contains(e, "exp.toml:18: profile[0].feature[2].path = \"middle\": must be one of: "
                           "left, right, both"));
  EXPECT_TRUE(Contains(e, "exp.toml:20: profile[0].feature[3].path: missing; expected one of: "
                           "left, right, both"));
  EXPECT_TRUE(Contains(e, "exp.toml:20: profile[0].feature[3].position: missing; expected a "
                           "length"));
  // An unknown kind is one mistake: its position is not also an "unknown key".
  EXPECT_EQ(e.find("feature[2].position"), std::string::npos) << e;
}

TEST(road_ReadProfile, KeysOfAnotherKindAreUnknown) {
  const std::string text = R"([[profile]]
name = "s"
[[profile.feature]]
kind = "step"
path = "both"
position = "1 ft"
height = "1 in"
length = "1 ft"
)";
  EXPECT_TRUE(Contains(TomlError(text, "exp.toml"),
              "exp.toml:8: profile[0].feature[0].length: unknown key"));
}

TEST(road_ReadProfile, MeasuredFileProblemsNameBothFiles) {
  ScratchDir dir;
  dir.Write("bad.csv", "station_ft,elevation_in\n0,0\n1;2\n2,1\n");
  const std::string text = R"([[profile]]
name = "m"
[[profile.feature]]
kind = "measured"
path = "right"
file = "bad.csv"
[[profile.feature]]
kind = "measured"
path = "left"
file = "nowhere.csv"
offset = "3 lbf"
)";
  const std::string e = TomlError(text, dir.path() / "exp.toml");
  const std::string toml = (dir.path() / "exp.toml").string();
  EXPECT_TRUE(Contains(e, toml + ":6: profile[0].feature[0].file = \"bad.csv\": malformed "
                                  "profile file:\n  " +
                           (dir.path() / "bad.csv").string() + ":3: 1 field, but the header (line 1) has 2 columns"));
  EXPECT_TRUE(Contains(e, toml + ":10: profile[0].feature[1].file = \"nowhere.csv\": file not "
                                  "found"));
  EXPECT_TRUE(Contains(e, toml + ":11: profile[0].feature[1].offset = \"3 lbf\": wrong dimension"));
}

TEST(road_ReadProfile, DuplicateNamesAndMissingName) {
  const std::string text = R"([[profile]]
name = "A"
[[profile]]
description = "no name"
[[profile]]
name = "A"
)";
  const std::string e = TomlError(text, "exp.toml");
  EXPECT_TRUE(Contains(e, "exp.toml:6: profile[2].name = \"A\": a profile of this name is "
                           "already defined (profile[0], line 1)"));
  EXPECT_TRUE(Contains(e, "exp.toml:3: profile[1].name: missing; expected a string"));
}

}  // namespace
}  // namespace vbi

// config_test.cpp — reading TOML data files (config.hpp): values with units, key paths of
// nested tables, paths relative to the file, and the error texts: file, line, key path,
// value and rule, every problem of a file in one exception, unknown keys included.
#include "vbi/core/config.hpp"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

constexpr double kIn = 0.0254, kFt = 0.3048;
constexpr double kConv = 1e-14;  // unit conversion: a few ulps

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

// Finish()'s error text, "" when there is none.
std::string FinishError(const ConfigDocument& doc) {
  try {
    doc.Finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// A scratch folder, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("vbi_config_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(Config, ReadsQuantitiesStringsAndNestedTables) {
  const ConfigDocument doc = ConfigDocument::Parse(R"(name = "test"
track = "5 ft 7 in"
count = 3
flag = true
stations = ["1 ft", "2 ft"]
[solver]
time_step = "0.5 ms"
[[axle]]
k = "4000 lbf/in"
[[axle]]
k = "2 kN/mm"
)",
                                                   "cfg.toml");
  const ConfigTable root = doc.Root();
  EXPECT_EQ(root.String("name"), "test");
  EXPECT_NEAR(root.Quantity("track", dim::kLength), 67 * kIn, kConv);
  EXPECT_EQ(root.Integer("count"), 3);
  EXPECT_TRUE(root.BoolOr("flag", false));
  const std::vector<double> st = root.QuantityArray("stations", dim::kLength);
  ASSERT_EQ(st.size(), 2u);
  EXPECT_NEAR(st[1], 2 * kFt, kConv);
  const ConfigTable solver = root.Table("solver");
  EXPECT_EQ(solver.key_path(), "solver");
  EXPECT_NEAR(solver.Quantity("time_step", dim::kTime), 5e-4, kConv);
  // Absent keys: the fallback, or nothing.
  EXPECT_EQ(solver.QuantityOr("free_vibration", dim::kTime, 1.5), 1.5);
  EXPECT_FALSE(solver.OptionalQuantity("end", dim::kTime).has_value());
  EXPECT_EQ(root.StringOr("description", "none"), "none");
  const std::vector<ConfigTable> axles = root.Tables("axle");
  ASSERT_EQ(axles.size(), 2u);
  EXPECT_EQ(axles[1].key_path(), "axle[1]");
  EXPECT_NEAR(axles[1].Quantity("k", dim::kStiffness), 2e6, kConv * 2e6);
  axles[0].Quantity("k", dim::kStiffness);
  EXPECT_EQ(FinishError(doc), "");
}

TEST(Config, UnknownKeyIsReportedWithItsLineAndKeyPath) {
  const ConfigDocument doc = ConfigDocument::Parse(R"(schema = 1
name = "x"
lenght = "5 ft"
[span]
length = "50 ft"
colour = "red"
[[gauge]]
station = "1 ft"
[[gauge]]
station = "2 ft"
statoin = "3 ft"
[extra]
a = 1
)",
                                                   "cfg.toml");
  const ConfigTable root = doc.Root();
  root.IntegerOr("schema", 1);
  root.String("name");
  root.Table("span").Quantity("length", dim::kLength);
  for (const auto& g : root.Tables("gauge")) g.Quantity("station", dim::kLength);
  const std::string e = FinishError(doc);
  EXPECT_TRUE(Contains(e, "cfg.toml:3: lenght: unknown key"));
  EXPECT_TRUE(Contains(e, "cfg.toml:6: span.colour: unknown key"));
  EXPECT_TRUE(Contains(e, "cfg.toml:11: gauge[1].statoin: unknown key"));
  // A table nobody asked for is one unknown key, not one per entry.
  EXPECT_TRUE(Contains(e, "cfg.toml:12: extra: unknown key"));
  EXPECT_EQ(e.find("extra.a"), std::string::npos) << e;
}

TEST(Config, AllErrorsOfAFileAtOnceInLineOrder) {
  const ConfigDocument doc = ConfigDocument::Parse(R"(kind = "bridge"
mass = "4000"
stiffness = "4000 lbf"
length = 50
gap = "-2 ft"
form = "beam"
elements = "ten"
typo = 1
)",
                                                   "cfg.toml");
  const ConfigTable root = doc.Root();
  root.String("kind");
  root.Quantity("mass", dim::kMass);
  root.Quantity("stiffness", dim::kStiffness);
  root.Quantity("length", dim::kLength);
  root.Quantity("gap", dim::kLength, Check::kPositive);
  root.Choice("form", {"fe", "modal"});
  root.Integer("elements");
  root.Quantity("width", dim::kLength);  // missing
  const std::string e = FinishError(doc);
  const std::vector<std::string> expected = {
      "cfg.toml:1: width: missing; expected a length, e.g. \"50 ft\"",
      "cfg.toml:2: mass = \"4000\": a number needs a unit; expected a mass",
      "cfg.toml:3: stiffness = \"4000 lbf\": wrong dimension (N); expected a stiffness",
      "cfg.toml:4: length = 50: must be a string with a unit: a length",
      "cfg.toml:5: gap = \"-2 ft\": must be > 0",
      "cfg.toml:6: form = \"beam\": must be one of: fe, modal",
      "cfg.toml:7: elements = \"ten\": must be an integer",
      "cfg.toml:8: typo: unknown key"};
  std::size_t last = 0;
  for (const auto& part : expected) {
    const std::size_t at = e.find(part);
    EXPECT_NE(at, std::string::npos) << "\"" << part << "\" not in:\n" << e;
    if (at == std::string::npos) continue;
    EXPECT_GE(at, last) << "out of line order: " << part << "\n" << e;
    last = at;
  }
  // One problem per line of the message.
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), static_cast<long>(expected.size()) - 1) << e;
}

TEST(Config, NaNQuantityNamesTheKey) {
  const ConfigDocument doc = ConfigDocument::Parse("span = \"nan ft\"\n", "cfg.toml");
  doc.Root().Quantity("span", dim::kLength);
  EXPECT_TRUE(Contains(FinishError(doc), "cfg.toml:1: span = \"nan ft\": value is not finite; "
                                         "expected a length"));
}

TEST(Config, PathResolvesRelativeToTheFilesFolder) {
  ScratchDir dir;
  const fs::path csv = dir.Write("data/profile.csv", "station_ft,elevation_in\n0,0\n1,0\n");
  const fs::path toml = dir.Write("experiments/a.toml",
                                  "file = \"../data/profile.csv\"\n"
                                  "absolute = \"" + csv.string() + "\"\n"
                                  "missing = \"nope.csv\"\n");
  const ConfigDocument doc = ConfigDocument::Load(toml);
  const ConfigTable root = doc.Root();
  const fs::path p = root.Path("file");
  EXPECT_EQ(p, dir.path() / "experiments" / "../data/profile.csv");
  EXPECT_TRUE(fs::equivalent(p, csv));
  EXPECT_EQ(root.Path("absolute"), csv);
  root.Path("missing");
  // Independent of the working directory: the message shows the resolved path.
  EXPECT_TRUE(Contains(FinishError(doc), toml.string() + ":3: missing = \"nope.csv\": file not "
                                         "found: " + (dir.path() / "experiments/nope.csv").string()));
}

TEST(Config, KeysInTheOrderWrittenAndValuesAsToml) {
  const ConfigDocument doc = ConfigDocument::Parse(R"([set]
"z.b" = "300 lbf"
"a.c" = 3
"m" = ["a", "b"]
"t" = { ratio = "3 %" }
)",
                                                   "o.toml");
  const ConfigTable set = doc.Root().Table("set");
  EXPECT_EQ(set.Keys(), (std::vector<std::string>{"z.b", "a.c", "m", "t"}));
  EXPECT_EQ(set.TomlText("z.b"), "\"300 lbf\"");
  EXPECT_EQ(set.TomlText("a.c"), "3");
  EXPECT_EQ(set.TomlText("m"), "[ \"a\", \"b\" ]");
  EXPECT_EQ(set.TomlText("t"), "{ ratio = \"3 %\" }");
  EXPECT_EQ(set.TomlText("none"), "");
  EXPECT_EQ(set.LineOf("a.c"), 3);
  EXPECT_EQ(FinishError(doc), "");  // Keys() counts every key as read
}

TEST(Config, PathArrayAndTheFileReferencesOfADocument) {
  ScratchDir dir;
  dir.Write("vehicles/a.toml", "");
  dir.Write("vehicles/b.toml", "");
  dir.Write("data/p.csv", "");
  const fs::path toml = dir.Write("experiments/e.toml",
                                  "vehicles = [\"../vehicles/a.toml\", \"../vehicles/b.toml\", \"nope.toml\"]\n"
                                  "[[profile]]\nfile = \"../data/p.csv\"\n");
  const ConfigDocument doc = ConfigDocument::Load(toml);
  const ConfigTable root = doc.Root();
  const std::vector<fs::path> v = root.PathArray("vehicles");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(fs::equivalent(v[1], dir.path() / "vehicles/b.toml"));
  root.Tables("profile")[0].Path("file");
  EXPECT_TRUE(Contains(FinishError(doc), toml.string() + ":1: vehicles = [ '../vehicles/a.toml', "
                                         "'../vehicles/b.toml', 'nope.toml' ]: file not found: "));
  const std::vector<FileReference> refs = doc.file_references();
  ASSERT_EQ(refs.size(), 4u);
  EXPECT_EQ(refs[0].key_path, "vehicles[0]");
  EXPECT_EQ(refs[2].key_path, "vehicles[2]");
  EXPECT_EQ(refs[3].key_path, "profile[0].file");
  EXPECT_TRUE(fs::equivalent(refs[3].file, dir.path() / "data/p.csv"));
}

TEST(Config, ToTomlWritesTheDocumentExactlyWithReplacedStrings) {
  const char* text = R"(# comments are not kept
name = "x"
ratio = 0.14
tiny = 1e-7
whole = 12.0
count = 3
list = [0.1, 0.2, "a"]
vehicles = ["../v/a.toml", "../v/b.toml"]
[[profile]]
name = "N"
[[profile.feature]]
file = "../data/p.csv"
height = 0.3
)";
  const ConfigDocument doc = ConfigDocument::Parse(text, "e.toml");
  const std::string out = doc.ToToml({{"profile[0].feature[0].file", "data/p.csv"},
                                      {"vehicles[1]", "vehicles/b.toml"}});
  EXPECT_TRUE(Contains(out, "ratio = 0.14\n"));  // shortest exact form, not 0.14000000000000001
  EXPECT_TRUE(Contains(out, "whole = 12.0\n"));  // still a float
  EXPECT_TRUE(Contains(out, "file = \"data/p.csv\""));
  EXPECT_TRUE(Contains(out, "\"../v/a.toml\", \"vehicles/b.toml\""));
  EXPECT_FALSE(Contains(out, "comments"));
  // Read back: every value the same, bit for bit; written again: the same text.
  const ConfigDocument back = ConfigDocument::Parse(out, "back.toml");
  EXPECT_EQ(back.Root().NumberOr("ratio", 0), 0.14);
  EXPECT_EQ(back.Root().NumberOr("tiny", 0), 1e-7);
  EXPECT_EQ(back.Root().NumberOr("whole", 0), 12.0);
  EXPECT_EQ(back.Root().Integer("count"), 3);
  EXPECT_EQ(back.ToToml(), out);
}

TEST(Config, MissingFileAndSyntaxErrorNameTheFile) {
  try {
    ConfigDocument::Load("/nonexistent/vbi/x.toml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/vbi/x.toml: file not found");
  }
  try {
    ConfigDocument::Parse("name = \"x\"\nlength = \"5 ft\n", "cfg.toml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "cfg.toml:2: TOML syntax error"));
  }
}

}  // namespace
}  // namespace vbi

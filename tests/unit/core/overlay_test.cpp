// overlay_test.cpp — overlays (overlay.hpp) and their application by ConfigDocument: key
// paths, targets, set / replace / create / append, value typing, every error case with its
// message (the entry's origin and key), errors of the readers about values an overlay set,
// paths set by an overlay, overlay files (reader errors, writer, round trip), removals (unset).
#include "vbi/core/overlay.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

constexpr double kFt = 0.3048, kLbfPerIn = 4.4482216152605 / 0.0254;
constexpr double kConv = 1e-12;  // unit conversion, relative

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string FinishError(const ConfigDocument& doc) {
  return ErrorOf([&] { doc.Finish(); });
}

class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("vbi_overlay_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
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

// A small vehicle-like document.
constexpr const char* kVehicle = R"(name = "truck"
[[axle]]
name = "front"
tyre_stiffness = "4000 lbf/in"
[[axle]]
name = "rear"
tyre_stiffness = "4500 lbf/in"
[damping]
ratio = "2 %"
)";

// Applies `overlay`'s entries for a vehicle file with stem "truck" to kVehicle.
ConfigDocument Apply(const ModelOverlay& overlay, const char* text = kVehicle) {
  return ConfigDocument::Parse(text, "vehicles/truck.toml", overlay.EntriesFor("vehicle", "truck"));
}

// ----------------------------------------------------------------------------- key paths

TEST(Overlay, KeyPathsAsTheMessagesPrintThem) {
  const std::vector<KeyStep> s = ParseKeyPath("profile[0].feature[2].height");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].name, "profile");
  EXPECT_EQ(s[0].indices, std::vector<std::size_t>{0});
  EXPECT_EQ(s[1].name, "feature");
  EXPECT_EQ(s[1].indices, std::vector<std::size_t>{2});
  EXPECT_EQ(s[2].name, "height");
  EXPECT_TRUE(s[2].indices.empty());
  EXPECT_EQ(ParseKeyPath("a[1][2]")[0].indices, (std::vector<std::size_t>{1, 2}));

  EXPECT_TRUE(Contains(ErrorOf([] { ParseKeyPath("axle[x].k", "--set"); }),
                       "--set: key axle[x].k: axle[...]: an index is a 0-based integer in brackets"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseKeyPath("axle..k"); }), "expected a key name"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseKeyPath("axle.k."); }), "ends without a key name"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseKeyPath("axle[1]k"); }), "expected '.' or '[' after axle"));
}

TEST(Overlay, TargetsAndOneEntryPerKey) {
  ModelOverlay o;
  o.Set("vehicle.axle[1].tyre_stiffness", "5000 lbf/in", "--set");
  o.Set("vehicle:class_V.axle[0].tyre_stiffness", "4200 lbf/in", "--set");
  o.Set("bridge.damping.ratio", "3 %", "--set");
  o.Set("experiment.run[0].speed", "20 mph", "--set");
  ASSERT_EQ(o.entries().size(), 4u);
  EXPECT_EQ(o.entries()[1].target, "vehicle:class_V");
  EXPECT_EQ(o.entries()[1].key, "axle[0].tyre_stiffness");
  EXPECT_EQ(o.entries()[1].FullKey(), "vehicle:class_V.axle[0].tyre_stiffness");
  // Per document: the vehicle-wide entry and the one for this stem, in order.
  EXPECT_EQ(o.EntriesFor("vehicle", "class_V").size(), 2u);
  EXPECT_EQ(o.EntriesFor("vehicle", "class_I").size(), 1u);
  EXPECT_EQ(o.EntriesFor("bridge").size(), 1u);
  EXPECT_EQ(o.EntriesFor("experiment").front().value, "20 mph");

  // The same key again (spelled with a leading zero): replaced in place, new origin.
  o.Set("vehicle.axle[01].tyre_stiffness", "5100 lbf/in", "overlay.toml:3");
  ASSERT_EQ(o.entries().size(), 4u);
  EXPECT_EQ(o.entries()[0].value, "5100 lbf/in");
  EXPECT_EQ(o.entries()[0].origin, "overlay.toml:3");

  // Merge: the other's entries after (so they win), same keys replaced.
  ModelOverlay later;
  later.Set("bridge.damping.ratio", "4 %", "--set").Set("bridge.spans[0].mass", "1 kg/m", "--set");
  o.Merge(later);
  ASSERT_EQ(o.entries().size(), 5u);
  EXPECT_EQ(o.entries()[2].value, "4 %");
  EXPECT_EQ(o.entries()[4].FullKey(), "bridge.spans[0].mass");

  // A copy is independent (a plain value).
  ModelOverlay copy = o;
  copy.Set("bridge.name", "x", "test");
  EXPECT_EQ(o.entries().size(), 5u);
  EXPECT_EQ(copy.entries().size(), 6u);
}

TEST(Overlay, BadTargetsNameTheOrigin) {
  ModelOverlay o;
  EXPECT_TRUE(Contains(ErrorOf([&] { o.Set("road.x", "1", "--set"); }),
                       "--set road.x: target \"road\": a key starts with experiment., bridge., "
                       "vehicle. or vehicle:<file stem>."));
  EXPECT_TRUE(Contains(ErrorOf([&] { o.Set("bridge", "1", "overlay.toml:7"); }),
                       "overlay.toml:7: bridge: needs a key after the target"));
  EXPECT_TRUE(Contains(ErrorOf([&] { o.Set("vehicle:.axle[0].k", "1", "--set"); }),
                       "vehicle:<file stem> needs the stem of a vehicle file"));
  EXPECT_TRUE(Contains(ErrorOf([&] { o.Set("vehicle.axle[-1].k", "1", "--set"); }),
                       "--set vehicle.axle[-1].k: axle[...]: an index is a 0-based integer"));
  EXPECT_TRUE(o.empty());
  // --set needs KEY=VALUE; spaces around both are trimmed; '=' in the value is kept.
  EXPECT_TRUE(Contains(ErrorOf([&] { SetFromCommandLine(o, "bridge.damping.ratio"); }),
                       "--set bridge.damping.ratio: expected KEY=VALUE"));
  SetFromCommandLine(o, " experiment.description = a = b ");
  ASSERT_EQ(o.entries().size(), 1u);
  EXPECT_EQ(o.entries()[0].key, "description");
  EXPECT_EQ(o.entries()[0].value, "a = b");
  EXPECT_EQ(o.entries()[0].origin, "--set");
}

// --------------------------------------------------------------------------- application

TEST(Overlay, SetsReplacesCreatesAndAppends) {
  ModelOverlay o;
  o.Set("vehicle.axle[1].tyre_stiffness", "5000 lbf/in", "--set");     // replace
  o.Set("vehicle.axle[0].friction.force", "300 lbf", "--set");         // create a table and key
  o.Set("vehicle.axle[2].name", "tag", "--set");                       // append a [[axle]]
  o.Set("vehicle.axle[2].tyre_stiffness", "3000 lbf/in", "--set");     // ... and fill it
  o.Set("vehicle.stations[0]", "1 ft", "--set");                       // create an array
  o.Set("vehicle.stations[1]", "2 ft", "--set");                       // append a value
  o.Set("vehicle.stations[0]", "1.5 ft", "--set2");                    // replace in place (same key)
  const ConfigDocument doc = Apply(o);
  const ConfigTable root = doc.Root();
  EXPECT_EQ(root.String("name"), "truck");
  const std::vector<ConfigTable> axles = root.Tables("axle");
  ASSERT_EQ(axles.size(), 3u);
  EXPECT_NEAR(axles[0].Quantity("tyre_stiffness", dim::kStiffness), 4000 * kLbfPerIn, 4000 * kLbfPerIn * kConv);
  EXPECT_NEAR(axles[1].Quantity("tyre_stiffness", dim::kStiffness), 5000 * kLbfPerIn, 5000 * kLbfPerIn * kConv);
  EXPECT_NEAR(axles[0].Table("friction").Quantity("force", dim::kForce), 300 * 4.4482216152605, 1e-9);
  EXPECT_EQ(axles[2].String("name"), "tag");
  EXPECT_NEAR(axles[2].Quantity("tyre_stiffness", dim::kStiffness), 3000 * kLbfPerIn, 3000 * kLbfPerIn * kConv);
  EXPECT_EQ(axles[1].String("name"), "rear");
  EXPECT_EQ(axles[0].String("name"), "front");
  const std::vector<double> st = root.QuantityArray("stations", dim::kLength);
  ASSERT_EQ(st.size(), 2u);
  EXPECT_NEAR(st[0], 1.5 * kFt, kConv);
  EXPECT_NEAR(st[1], 2.0 * kFt, kConv);
  root.Table("damping").Quantity("ratio", dim::kNone);
  EXPECT_EQ(FinishError(doc), "");
}

TEST(Overlay, ValuesAreTomlWhenTheyParseOtherwiseStrings) {
  ModelOverlay o;
  o.Set("vehicle.i", "3", "t").Set("vehicle.f", "2.5", "t").Set("vehicle.b", "true", "t");
  o.Set("vehicle.q", "\"x\"", "t").Set("vehicle.a", "[\"a\", \"b\"]", "t");
  o.Set("vehicle.load", "300 lbf", "t").Set("vehicle.pct", "3 %", "t").Set("vehicle.law", "coulomb", "t");
  o.Set("vehicle.t", "{ ratio = \"3 %\" }", "t");
  const ConfigDocument doc = Apply(o);
  const ConfigTable root = doc.Root();
  EXPECT_EQ(root.Integer("i"), 3);
  EXPECT_EQ(root.NumberOr("f", 0), 2.5);
  EXPECT_TRUE(root.BoolOr("b", false));
  EXPECT_EQ(root.String("q"), "x");
  EXPECT_EQ(root.StringArray("a"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(root.String("load"), "300 lbf");
  EXPECT_EQ(root.String("pct"), "3 %");
  EXPECT_EQ(root.String("law"), "coulomb");
  EXPECT_EQ(root.Table("t").String("ratio"), "3 %");
  // As written to files.
  EXPECT_EQ(TomlValueText("3"), "3");
  EXPECT_EQ(TomlValueText(" 2.5 "), "2.5");
  EXPECT_EQ(TomlValueText("0.1"), "0.1");
  EXPECT_EQ(TomlValueText("true"), "true");
  EXPECT_EQ(TomlValueText("\"x\""), "\"x\"");
  EXPECT_EQ(TomlValueText("300 lbf"), "\"300 lbf\"");
  EXPECT_EQ(TomlValueText("a \"quoted\" \\ word"), "\"a \\\"quoted\\\" \\\\ word\"");
  EXPECT_EQ(TomlValueText("[\"a\", \"b\"]"), "[ \"a\", \"b\" ]");
}

TEST(Overlay, EntriesThatCannotBeAppliedNameOriginKeyAndTheFile) {
  auto error = [](const std::string& key, const std::string& value) {
    ModelOverlay o;
    o.Set(key, value, "--set");
    return ErrorOf([&] { Apply(o); });
  };
  EXPECT_EQ(error("vehicle.axle[3].name", "x"),
            "--set vehicle.axle[3].name = \"x\": index 3 is beyond the end of axle (2 entries; "
            "axle[2] appends one) (applied to vehicles/truck.toml)");
  EXPECT_EQ(error("vehicle.name[0]", "x"),
            "--set vehicle.name[0] = \"x\": name is a string, not an array (applied to "
            "vehicles/truck.toml)");
  EXPECT_EQ(error("vehicle.axle[0].name.first", "x"),
            "--set vehicle.axle[0].name.first = \"x\": axle[0].name is a string, not a table "
            "(applied to vehicles/truck.toml)");
  EXPECT_EQ(error("vehicle.damping[0].ratio", "1 %"),
            "--set vehicle.damping[0].ratio = \"1 %\": damping is a table, not an array (applied "
            "to vehicles/truck.toml)");
  ModelOverlay o;
  o.Set("vehicle.tags[0]", "a", "--set").Set("vehicle.tags[1].x", "1", "overlay.toml:4");
  EXPECT_EQ(ErrorOf([&] { Apply(o); }),
            "overlay.toml:4: vehicle.tags[1].x = 1: tags is an array of values; a table cannot be "
            "appended to it (applied to vehicles/truck.toml)");
  // Every such entry at once.
  ModelOverlay two;
  two.Set("vehicle.axle[5].name", "x", "--set").Set("vehicle.name.x", "1", "--set");
  const std::string both = ErrorOf([&] { Apply(two); });
  EXPECT_TRUE(Contains(both, "--set vehicle.axle[5].name"));
  EXPECT_TRUE(Contains(both, "\n--set vehicle.name.x = 1: name is a string, not a table"));
}

TEST(Overlay, ReaderErrorsAboutOverlayValuesNameTheOrigin) {
  ModelOverlay o;
  o.Set("vehicle.axle[1].tyre_stiffness", "-5 lbf/in", "--set");
  o.Set("vehicle.damping.ratioo", "3 %", "overlay.toml:4");
  o.Set("vehicle.axle[2].name", "third", "overlay.toml:5");
  const ConfigDocument doc = Apply(o);
  const ConfigTable root = doc.Root();
  root.String("name");
  for (const ConfigTable& a : root.Tables("axle")) {
    a.String("name");
    a.Quantity("tyre_stiffness", dim::kStiffness, Check::kPositive);
  }
  root.Table("damping").Quantity("ratio", dim::kNone);
  const std::string e = FinishError(doc);
  EXPECT_TRUE(Contains(e, "--set vehicle.axle[1].tyre_stiffness = \"-5 lbf/in\": must be > 0 "
                          "(applied to vehicles/truck.toml)"));
  // An unknown key an overlay created: the origin, not a line of the file.
  EXPECT_TRUE(Contains(e, "overlay.toml:4: vehicle.damping.ratioo = \"3 %\": unknown key (applied to "
                          "vehicles/truck.toml)"));
  // A key missing from a table an overlay appended.
  EXPECT_TRUE(Contains(e, "overlay.toml:5: vehicle.axle[2].tyre_stiffness: missing; expected a "
                          "stiffness"));
  EXPECT_FALSE(Contains(e, "vehicles/truck.toml:"));  // no file line is blamed
}

TEST(Overlay, AKeyMissingFromAnAppendedTableSaysTheIndexIsOutOfRange) {
  // Issue 18: --set "bridge.span[3].EI=..." on a three-span bridge said only
  // "span[3].length: missing"; the likely mistake is the index (0-based: 0..2).
  constexpr const char* kBridge = "[[span]]\nlength = \"20 m\"\n[[span]]\nlength = \"20 m\"\n"
                                  "[[span]]\nlength = \"20 m\"\n";
  ModelOverlay o;
  o.Set("bridge.span[3].EI", "3e9 N*m^2", "--set");
  const ConfigDocument doc = ConfigDocument::Parse(kBridge, "bridges/b.toml", o.EntriesFor("bridge"));
  for (const ConfigTable& s : doc.Root().Tables("span")) {
    s.Quantity("length", dim::kLength);
    s.QuantityOr("EI", dim::kFlexuralRigidity, 1.0);
  }
  EXPECT_EQ(FinishError(doc),
            "--set bridge.span[3].length: missing; expected a length, e.g. \"50 ft\"; index 3 is out of "
            "range (span: 0..2, indices are 0-based): span[3] appends a new entry, which needs every "
            "required key (applied to bridges/b.toml)");
  // Appending is still what an index one past the end does: a complete new entry is read.
  ModelOverlay whole;
  whole.Set("bridge.span[3].length", "10 m", "--set");
  const ConfigDocument ok = ConfigDocument::Parse(kBridge, "bridges/b.toml", whole.EntriesFor("bridge"));
  const auto spans = ok.Root().Tables("span");
  ASSERT_EQ(spans.size(), 4u);
  EXPECT_DOUBLE_EQ(spans[3].Quantity("length", dim::kLength), 10.0);
  for (std::size_t k = 0; k < 3; ++k) spans[k].Quantity("length", dim::kLength);
  EXPECT_EQ(FinishError(ok), "");
}

TEST(Overlay, FilePathsResolveFromTheEntrysBase) {
  ScratchDir dir;
  dir.Write("models/a.csv", "x\n");
  dir.Write("elsewhere/b.csv", "x\n");
  const fs::path model = dir.Write("models/m.toml", "file = \"a.csv\"\n");
  ModelOverlay none;
  EXPECT_EQ(ConfigDocument::Load(model).Root().Path("file"), dir.path() / "models/a.csv");
  // A program's entry (no base): like a value written in the file.
  ModelOverlay program;
  program.Set("experiment.file", "a.csv", "diagnose");
  EXPECT_EQ(ConfigDocument::Load(model, program.EntriesFor("experiment")).Root().Path("file"),
            dir.path() / "models/a.csv");
  // An overlay file's entry: from the overlay's folder.
  ModelOverlay file;
  file.Set("experiment.file", "b.csv", "o.toml:3", dir.path() / "elsewhere");
  const ConfigDocument doc = ConfigDocument::Load(model, file.EntriesFor("experiment"));
  EXPECT_EQ(doc.Root().Path("file"), dir.path() / "elsewhere/b.csv");
  ASSERT_EQ(doc.file_references().size(), 1u);
  EXPECT_EQ(doc.file_references()[0].key_path, "file");
  // Missing: the origin is named.
  ModelOverlay bad;
  bad.Set("experiment.file", "nope.csv", "o.toml:3", dir.path() / "elsewhere");
  const ConfigDocument d2 = ConfigDocument::Load(model, bad.EntriesFor("experiment"));
  d2.Root().Path("file");
  EXPECT_TRUE(Contains(FinishError(d2), "o.toml:3: experiment.file = \"nope.csv\": file not found: "));
}

// -------------------------------------------------------------------------- overlay files

TEST(Overlay, FileReaderReportsLocatedErrors) {
  ScratchDir dir;
  const fs::path f = dir.Write("o.toml", R"(schema = 1
kind = "overlay"
[set]
"bridge.damping.ratio" = "3 %"
"road.x" = 1
"vehicle.axle[x].k" = "1 lbf/in"
unknown = 2
)");
  const std::string e = ErrorOf([&] { ReadOverlayFile(f); });
  const std::string file = f.string();
  EXPECT_TRUE(Contains(e, file + ":5: set.road.x = 1: target \"road\": a key starts with experiment."));
  EXPECT_TRUE(Contains(e, file + ":6: set.vehicle.axle[x].k = \"1 lbf/in\": axle[...]: an index is"));
  EXPECT_TRUE(Contains(e, file + ":7: set.unknown = 2: target \"unknown\""));
  const fs::path g = dir.Write("g.toml", "kind = \"overlay\"\nexperiment = \"nope.toml\"\n"
                                         "[set]\nvehicle.axle = 1\n");
  const std::string eg = ErrorOf([&] { ReadOverlayFile(g); });
  EXPECT_TRUE(Contains(eg, g.string() + ":2: experiment = \"nope.toml\": file not found"));
  EXPECT_TRUE(Contains(eg, g.string() + ":4: set.vehicle = { axle = 1 }: needs a key after the "
                                        "target, e.g. vehicle.name; a key path is quoted"));
  const fs::path h = dir.Write("h.toml", "kind = \"vehicle\"\n");
  const std::string eh = ErrorOf([&] { ReadOverlayFile(h); });
  EXPECT_TRUE(Contains(eh, h.string() + ":1: kind = \"vehicle\": must be \"overlay\""));
  EXPECT_TRUE(Contains(eh, "set: missing; expected a [set] table"));
}

TEST(Overlay, FileRoundTripGivesTheSameModel) {
  ScratchDir dir;
  const fs::path experiment = dir.Write("experiments/e.toml", "name = \"e\"\n");
  ModelOverlay o;
  o.set_description("friction on the rear axle");
  o.set_experiment(experiment);
  o.Set("vehicle.axle[1].friction.force", "300 lbf", "--set");
  o.Set("vehicle.axle[1].friction.law", "coulomb", "diagnose");
  o.Set("vehicle.axle[2].name", "tag", "diagnose");
  o.Set("vehicle:truck.damping.ratio", "0.05", "diagnose");
  o.Set("vehicle.flags", "[true, false]", "diagnose");
  o.Set("vehicle.note", "say \"hi\"", "diagnose");
  const fs::path file = dir.path() / "overlays/o.toml";
  fs::create_directories(file.parent_path());
  WriteOverlayFile(o, file);
  const std::string text = ReadText(file);
  EXPECT_TRUE(Contains(text, "experiment = \"../experiments/e.toml\"\n"));
  EXPECT_TRUE(Contains(text, "\"vehicle.axle[1].friction.force\" = \"300 lbf\"  # --set\n"));
  EXPECT_FALSE(Contains(text, dir.path().string()));  // no absolute path

  const ModelOverlay back = ReadOverlayFile(file);
  EXPECT_EQ(back.description(), o.description());
  EXPECT_EQ(fs::weakly_canonical(back.experiment()), fs::weakly_canonical(experiment));
  ASSERT_EQ(back.entries().size(), o.entries().size());
  for (std::size_t i = 0; i < o.entries().size(); ++i) {
    EXPECT_EQ(back.entries()[i].FullKey(), o.entries()[i].FullKey());
    EXPECT_EQ(back.entries()[i].origin, fmt::format("{}:{}", file.string(), 9 + i));
  }
  // Applied: the same document.
  EXPECT_EQ(Apply(back).ToToml(), Apply(o).ToToml());
  EXPECT_NE(Apply(back).ToToml(), Apply(ModelOverlay{}).ToToml());
}

// ----------------------------------------------------------------------------- removals

// A friction law with a leaf's rate length, as a diagnosis of its own updated model sees it.
constexpr const char* kLeafVehicle = R"(name = "truck"
[[axle]]
name = "front"
[axle.friction]
kind = "leaf"
force = "300 lbf"
rate_length = "0.05 in"
[damping]
ratio = "2 %"
)";

TEST(Overlay, UnsetRemovesAKeyOrATableBeforeValuesAreSet) {
  ModelOverlay o;
  o.Set("vehicle.axle[0].friction.kind", "coulomb", "diagnose");  // set first in the overlay ...
  o.Unset("vehicle.axle[0].friction.rate_length", "diagnose");    // ... the removal still goes first
  o.Unset("vehicle.axle[0].bump_stop", "diagnose");               // not there: nothing to remove
  o.Unset("vehicle.axle[5].friction", "diagnose");                // no such axle: nothing either
  o.Unset("vehicle.damping", "diagnose");                         // a whole table
  const std::vector<OverlayEntry> es = o.EntriesFor("vehicle", "truck");
  ASSERT_EQ(es.size(), 5u);
  EXPECT_TRUE(es[0].unset);
  EXPECT_FALSE(es.back().unset);
  EXPECT_EQ(es[0].Describe(), "diagnose: unset vehicle.axle[0].friction.rate_length");
  const ConfigDocument doc = Apply(o, kLeafVehicle);
  const ConfigTable f = doc.Root().Tables("axle").at(0).Table("friction");
  EXPECT_EQ(f.String("kind"), "coulomb");
  EXPECT_FALSE(f.Has("rate_length"));
  EXPECT_FALSE(doc.Root().Has("damping"));
  // The same key set again replaces the removal (one entry per key).
  o.Set("vehicle.damping.ratio", "5 %", "--set");
  EXPECT_NEAR(Apply(o, kLeafVehicle).Root().Table("damping").Quantity("ratio", dim::kNone), 0.05, 1e-15);
}

// Tables an overlay created say where they come from; a program's (no base folder) is told
// apart from the user's --set and overlay files.
TEST(Overlay, TablesCreatedByAnOverlayNameItsOrigin) {
  ModelOverlay o;
  o.Set("vehicle.axle[2].name", "tag", "vbi diagnose");                  // a program: no base
  o.Set("vehicle.axle[3].name", "tag2", "--set", ".");                   // the command line
  const ConfigDocument doc = Apply(o);
  const std::vector<ConfigTable> axles = doc.Root().Tables("axle");
  ASSERT_EQ(axles.size(), 4u);
  EXPECT_EQ(axles[0].Origin(), "vehicles/truck.toml:2: axle[0]");
  EXPECT_FALSE(axles[0].SetByProgram());
  EXPECT_EQ(axles[2].Origin(), "vbi diagnose: vehicle.axle[2]");
  EXPECT_TRUE(axles[2].SetByProgram());
  EXPECT_EQ(axles[3].Origin(), "--set vehicle.axle[3]");
  EXPECT_FALSE(axles[3].SetByProgram());
}

TEST(Overlay, UnsetOfAnArrayElementIsAnErrorNamingTheEntry) {
  ModelOverlay o;
  o.Unset("vehicle.axle[0]", "overlay.toml:3");
  const std::string e = ErrorOf([&] { Apply(o); });
  EXPECT_TRUE(Contains(e, "overlay.toml:3: unset vehicle.axle[0]"));
  EXPECT_TRUE(Contains(e, "cannot be removed"));
  EXPECT_TRUE(Contains(ErrorOf([&] { o.Unset("wheel.axle[0].x", "--unset"); }), "--unset wheel.axle[0].x"));
}

TEST(Overlay, FileWithUnsetRoundTrips) {
  ScratchDir dir;
  ModelOverlay o;
  o.Unset("vehicle.axle[0].friction.rate_length", "diagnose");
  o.Set("vehicle.axle[0].friction.kind", "coulomb", "diagnose");
  const fs::path file = dir.path() / "o.toml";
  WriteOverlayFile(o, file);
  const std::string text = ReadText(file);
  EXPECT_TRUE(Contains(text, "[unset]"));
  EXPECT_TRUE(Contains(text, "\"vehicle.axle[0].friction.rate_length\" = true  # diagnose\n"));
  const ModelOverlay back = ReadOverlayFile(file);
  ASSERT_EQ(back.entries().size(), 2u);
  EXPECT_EQ(Apply(back, kLeafVehicle).ToToml(), Apply(o, kLeafVehicle).ToToml());
  // [unset] alone is a valid overlay; a value other than true is a located error.
  const fs::path only = dir.Write("u.toml", "schema = 1\nkind = \"overlay\"\n[unset]\n\"vehicle.damping\" = true\n");
  EXPECT_EQ(ReadOverlayFile(only).entries().size(), 1u);
  const fs::path bad = dir.Write("b.toml", "schema = 1\nkind = \"overlay\"\n[unset]\n\"vehicle.damping\" = 1\n");
  const std::string e = ErrorOf([&] { ReadOverlayFile(bad); });
  EXPECT_TRUE(Contains(e, "b.toml:4"));
  EXPECT_TRUE(Contains(e, "expected true"));
}

}  // namespace
}  // namespace vbi

// key_reference_test.cpp — the key registry (core/key_reference.hpp) against the readers: every
// key a reader asks for while loading every shipped file has an entry of its file kind with the
// type the reader asked for, and docs/reference.md is the generator's output.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/key_reference.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/study/key_tables.hpp"
#include "vbi/study/study.hpp"
#include "vbi/vehicle/vehicle_file.hpp"

namespace vbi {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> Files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Loads every shipped data file the way the CLI does, under an audit.
KeyAudit::Keys AuditShippedFiles() {
  KeyAudit audit;
  for (const auto& f : Files("bridges")) LoadBridgeFile(f);
  for (const auto& f : Files("vehicles")) LoadVehicleFile(f);
  for (const auto& f : Files("experiments")) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str().find("kind = \"overlay\"") != std::string::npos) {
      const ModelOverlay o = ReadOverlayFile(f);
      LoadStudy(o.experiment(), {}, o);
    } else {
      LoadStudy(f);
    }
  }
  return audit.keys();
}

TEST(KeyReference, EveryKeyReadHasAnEntryOfItsType) {
  const KeyAudit::Keys keys = AuditShippedFiles();
  ASSERT_GT(keys.size(), 50u);
  std::map<std::pair<std::string, std::string>, std::string> reg;
  for (const KeyTable& t : AllKeyTables())
    for (const KeyDoc& k : t.keys) reg[{std::string(t.kind), std::string(k.path)}] = k.type;
  std::string missing;
  for (const auto& [kp, types] : keys) {
    auto it = reg.find(kp);
    if (it == reg.end()) {
      missing += "\n  " + kp.first + ": " + kp.second + " (" + *types.begin() + ")";
      continue;
    }
    EXPECT_TRUE(types.count(it->second))
        << kp.first << ": " << kp.second << ": the registry says " << it->second
        << ", the reader asks for " << *types.begin();
  }
  EXPECT_TRUE(missing.empty()) << "keys read without a registry entry (add them to the "
                                  "reader's *_keys.cpp table):" << missing;
}

TEST(KeyReference, NoEntryTwice) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const KeyTable& t : AllKeyTables())
    for (const KeyDoc& k : t.keys)
      EXPECT_TRUE(seen.insert({std::string(t.kind), std::string(k.path)}).second)
          << t.kind << ": " << k.path << " is listed twice";
}

TEST(KeyReference, DocsReferenceIsUpToDate) {
  std::ifstream in("docs/reference.md");
  ASSERT_TRUE(in) << "docs/reference.md missing: ./build/vbi keys --markdown > docs/reference.md";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == KeyReferenceMarkdown())
      << "docs/reference.md is not the generator's output: regenerate it with\n"
         "  ./build/vbi keys --markdown > docs/reference.md";
}

// The entry of `kind`/`path` in the registry (empty meaning when there is none).
KeyDoc Entry(std::string_view kind, std::string_view path) {
  for (const KeyTable& t : AllKeyTables())
    for (const KeyDoc& k : t.keys)
      if (t.kind == kind && k.path == path) return k;
  ADD_FAILURE() << kind << ": " << path << ": no entry";
  return {};
}

// Issue 18: the reference said the opposite of the readers. The readers' behaviour is tested
// beside them (vehicle_file_test: TyresPerSideMultipliesTheTyreStiffness; fe_girder_test:
// RayleighDampingHitsTheRatioAtF1AndF3); these are the entries docs/reference.md prints.
TEST(KeyReference, EntriesSayWhatTheReadersDo) {
  const KeyDoc kt = Entry("vehicle", "axle[].tyre_stiffness");
  EXPECT_NE(kt.meaning.find("ONE tyre"), std::string_view::npos) << kt.meaning;
  EXPECT_EQ(kt.meaning.find("together"), std::string_view::npos) << kt.meaning;
  const KeyDoc n = Entry("vehicle", "axle[].tyres_per_side");
  EXPECT_NE(n.meaning.find("multiplies tyre_stiffness"), std::string_view::npos) << n.meaning;
  EXPECT_EQ(n.meaning.find("already their sum"), std::string_view::npos) << n.meaning;
  const KeyDoc f = Entry("bridge", "damping.frequencies");
  EXPECT_EQ(f.default_value, "f1 and f3");
  // Units as an engineer writes them, not base units (force [m*kg*s^-2]).
  EXPECT_EQ(DescribeType("force"), "force [N], e.g. \"6360 lbf\"");
  EXPECT_EQ(DescribeType("stiffness (force/length)"), "stiffness (force/length) [N/m], e.g. \"4000 lbf/in\"");
}

TEST(KeyReference, Patterns) {
  EXPECT_EQ(KeyPattern("profile[2].feature[10].height"), "profile[].feature[].height");
  EXPECT_EQ(KeyPattern("name"), "name");
  EXPECT_EQ(DimName(dim::kLength), "length");
  EXPECT_EQ(DescribeType("length"), "length [m], e.g. \"50 ft\"");
}

}  // namespace
}  // namespace vbi

// docs_test.cpp — the shipped Markdown documents are readable and whole: every table is one block that
// starts with a header row and its separator, and every docs/<name>.md a file names exists
// (issue 18: bridges/README.md's table was cut in two by a paragraph; impact.md linked to a
// docs/impact.md that never existed).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vbi {
namespace {
namespace fs = std::filesystem;

// Every Markdown file a user reads: the top-level README, docs/, and the data folders' READMEs.
std::vector<fs::path> MarkdownFiles() {
  const fs::path root = VBI_SOURCE_DIR;
  std::vector<fs::path> out = {root / "README.md"};
  for (const char* dir : {"bridges", "vehicles", "experiments"}) out.push_back(root / dir / "README.md");
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") out.push_back(e.path());
  return out;
}

// The problems of the tables of a Markdown text: a table row that begins a block (after a
// line that is not a row) must be a header followed by a separator row (|---|---|), with as
// many cells as the separator. Fenced code blocks are skipped.
std::vector<std::string> TableProblems(std::istream& in) {
  static const std::regex separator(R"(^\|(\s*:?-+:?\s*\|)+\s*$)");
  auto cells = [](const std::string& row) {
    int n = 0;
    bool code = false;
    for (std::size_t i = 1; i < row.size(); ++i) {
      if (row[i] == '`') code = !code;
      if (row[i] == '|' && !code && row[i - 1] != '\\') ++n;
    }
    return n;
  };
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<std::string> problems;
  bool fence = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].starts_with("```")) fence = !fence;
    if (fence || !lines[i].starts_with("|")) continue;
    const bool starts_block = i == 0 || !lines[i - 1].starts_with("|");
    if (!starts_block) continue;
    if (i + 1 >= lines.size() || !std::regex_match(lines[i + 1], separator))
      problems.push_back("line " + std::to_string(i + 1) +
                         ": a table row with no header and separator above it (a table cut in two?)");
    else if (cells(lines[i]) != cells(lines[i + 1]))
      problems.push_back("line " + std::to_string(i + 1) + ": the header has " + std::to_string(cells(lines[i])) +
                         " cells, the separator " + std::to_string(cells(lines[i + 1])));
  }
  return problems;
}

TEST(Docs, TheCheckFindsATableCutInTwo) {
  std::istringstream good("| a | b |\n|---|---|\n| 1 | 2 |\n\ntext\n");
  EXPECT_TRUE(TableProblems(good).empty());
  // bridges/README.md before issue 18: a paragraph between the rows of one table.
  std::istringstream cut("| a | b |\n|---|---|\n| 1 | 2 |\n\nConventions: ...\n\n| 3 | 4 |\n");
  const auto p = TableProblems(cut);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("line 7:", 0), 0u) << p[0];
  std::istringstream code("```\n| not a table\n```\n");
  EXPECT_TRUE(TableProblems(code).empty());
}

TEST(Docs, EveryTableIsWhole) {
  for (const fs::path& f : MarkdownFiles()) {
    std::ifstream in(f);
    ASSERT_TRUE(in) << f;
    for (const std::string& p : TableProblems(in)) ADD_FAILURE() << f.string() << ":" << p;
  }
}

// Every `docs/<name>.md` the sources, the documents and the data files name exists (issue 18:
// vbi impact's report linked to a docs/impact.md that never existed).
TEST(Docs, EveryDocumentNamedExists) {
  const fs::path root = VBI_SOURCE_DIR;
  static const std::regex named(R"(docs/[A-Za-z0-9_]+\.md)");
  int names = 0;
  for (const char* dir : {"src", "docs", "bridges", "vehicles", "experiments"})
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".md" && ext != ".toml")) continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it) {
        ++names;
        EXPECT_TRUE(fs::exists(root / it->str())) << e.path().string() << " names " << it->str() << ", which does not exist";
      }
    }
  EXPECT_GT(names, 50);  // the scan reads what it should
}

}  // namespace
}  // namespace vbi

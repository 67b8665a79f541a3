// csv_table_test.cpp — the generic CSV reader: metadata, header, located problems.
#include "vbi/core/csv_table.hpp"

#include <gtest/gtest.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

std::string ProblemText(std::string_view text) {
  CsvProblems p("f.csv");
  ParseNumericCsv(text, "f.csv", p);
  try {
    p.ThrowIfAny();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, MetadataHeaderRowsAndLines) {
  CsvProblems p("f.csv");
  const NumericCsv n = ParseNumericCsv("# site: creek\r\n#  rate 1 kHz\n\na,b\n1,2\n# note\n+3,4e-1\n",
                                       "f.csv", p);
  EXPECT_TRUE(p.empty());
  ASSERT_EQ(n.metadata.size(), 2u);
  EXPECT_EQ(n.metadata[0], "site: creek");
  EXPECT_EQ(n.metadata[1], "rate 1 kHz");
  EXPECT_EQ(n.header_line, 4);
  ASSERT_EQ(n.nrows(), 2);
  EXPECT_EQ(n.lines[1], 7);
  EXPECT_DOUBLE_EQ(n.at(1, 0), 3.0);
  EXPECT_DOUBLE_EQ(n.at(1, 1), 0.4);
  EXPECT_EQ(n.Column("b"), 1);
}

TEST(CsvTable, QuotedFieldsKeepCommas) {
  std::vector<std::string> f;
  ASSERT_TRUE(SplitCsvLine(R"(a, "b,c" ,"d""e")", f));
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1], "b,c");
  EXPECT_EQ(f[2], "d\"e");
  EXPECT_FALSE(SplitCsvLine(R"(a,"b)", f));
}

TEST(CsvTable, ProblemsNameLineAndColumn) {
  const std::string t = ProblemText("a,b\n1,x\n2,\n3,nan\n4,5,6\n");

  EXPECT_NE(t.find("f.csv:2: column 2 \"b\": \"x\" is not a number"), std::string::npos) << t;
  EXPECT_NE(t.find("f.csv:3: column 2 \"b\": \"\" is empty"), std::string::npos) << t;
  EXPECT_NE(t.find("f.csv:4: column 2 \"b\": \"nan\" is not finite"), std::string::npos) << t;
  EXPECT_NE(t.find("f.csv:5: 3 fields, but the header (line 1) has 2 columns"), std::string::npos) << t;
  EXPECT_NE(ProblemText("a,a\n1,2\n").find("f.csv:1: column 2 \"a\": repeated column name"),
            std::string::npos);
  EXPECT_NE(ProblemText("# only\n").find("f.csv: no header row"), std::string::npos);
}

// A spreadsheet's UTF-8 byte-order mark is not part of the first column's name; a huge field
// is cut in the message (its start, its end and the rule kept), hex is not a number.
TEST(CsvTable, ByteOrderMarkHugeFieldsAndHex) {
  CsvProblems p("f.csv");
  const NumericCsv n = ParseNumericCsv("\xEF\xBB\xBFt_s,b\n1,2\n", "f.csv", p);
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(n.Column("t_s"), 0);
  const std::string t = ProblemText("a,b\n1," + std::string(10'000'000, '7') + "x\n");
  EXPECT_LT(t.size(), 600u);
  EXPECT_NE(t.find("characters cut"), std::string::npos) << t;
  EXPECT_NE(t.find("is not a number"), std::string::npos) << t;
  EXPECT_NE(ProblemText("a\n0x26\n").find("\"0x26\" is not a number"), std::string::npos);
}

TEST(CsvTable, ManyProblemsAreCounted) {
  std::string text = "a\n";
  for (int i = 0; i < 30; ++i) text += "x\n";
  const std::string t = ProblemText(text);
  EXPECT_NE(t.find("... and 10 more problems"), std::string::npos) << t;
}

}  // namespace
}  // namespace vbi

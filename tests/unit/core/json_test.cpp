// json_test.cpp — result-file JSON (core/json.hpp): figures as the reports print them, null for
// what could not be computed, texts escaped by the library (a message may quote anything).
#include <cmath>

#include <gtest/gtest.h>

#include "vbi/core/json.hpp"

namespace vbi {
namespace {

TEST(Json, FiguresHaveSixSignificantDigitsAndNonFiniteIsNull) {
  EXPECT_EQ(JsonFigure(61.111111111).dump(), "61.1111");
  EXPECT_EQ(JsonFigure(0.030211).dump(), "0.030211");
  EXPECT_EQ(JsonFigure(-91732.6123).dump(), "-91732.6");
  EXPECT_TRUE(JsonFigure(NAN).is_null());
  EXPECT_TRUE(JsonFigure(INFINITY).is_null());
  EXPECT_TRUE(JsonFigure(-INFINITY).is_null());
}

TEST(Json, TextsAreEscapedKeysKeepTheirOrderAndBadUtf8IsReplaced) {
  Json j;
  j["z"] = "a \"quoted\" line\nand a tab\t and \\";
  j["a"] = std::string("bytes \xff\xfe of a file");
  const std::string t = JsonText(j);
  EXPECT_LT(t.find("\"z\""), t.find("\"a\""));  // insertion order, not sorted
  EXPECT_NE(t.find(R"(a \"quoted\" line\nand a tab\t and \\)"), std::string::npos) << t;
  EXPECT_EQ(t.back(), '\n');
  const Json back = Json::parse(t);  // what it wrote reads back
  EXPECT_EQ(back["z"], j["z"]);
  EXPECT_NE(back["a"].get<std::string>().find("bytes"), std::string::npos);
}

}  // namespace
}  // namespace vbi

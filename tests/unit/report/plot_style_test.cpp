// plot_style_test.cpp — legend order, series styles, DAF axes (report/plot_style.hpp).
#include "vbi/report/plot_style.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vbi {
namespace {

TEST(PlotStyle, LegendsReadNumbersAsNumbers) {
  // Issue 18: sorted as text, step_5mm came after step_40mm.
  std::vector<std::string> v = {"step_40mm", "step_5mm", "smooth", "step_12mm", "step_100mm"};
  std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) { return NaturalLess(a, b); });
  EXPECT_EQ(v, (std::vector<std::string>{"smooth", "step_5mm", "step_12mm", "step_40mm", "step_100mm"}));
  EXPECT_TRUE(NaturalLess("class_III 30 mph", "class_III 100 mph"));
  EXPECT_FALSE(NaturalLess("a", "a"));
  EXPECT_TRUE(NaturalLess("a", "ab"));
}

TEST(PlotStyle, ThirtySeriesLookDifferent) {
  std::set<std::string> seen;
  for (int k = 0; k < kDistinctSeries; ++k) EXPECT_TRUE(seen.insert(SeriesStyle(k)).second) << k;
  EXPECT_EQ(SeriesStyle(0), SeriesStyle(kDistinctSeries));
}

TEST(PlotStyle, ADafAxisIsNeverAMagnifiedRoundOff) {
  // Issue 18: an axis from 0.997 to 1.001 drew a 0.4 % spread as a slope.
  auto r = DafAxisRange(0.997, 1.001);
  EXPECT_DOUBLE_EQ(r.first, 0.95);
  EXPECT_DOUBLE_EQ(r.second, 1.05);
  r = DafAxisRange(1.0, 1.4);
  EXPECT_DOUBLE_EQ(r.first, 0.95);
  EXPECT_NEAR(r.second, 1.42, 1e-12);
}

}  // namespace
}  // namespace vbi

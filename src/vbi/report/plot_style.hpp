// plot_style.hpp — what makes a plot of many series readable at a glance (issue 18: 16 series
// in repeated colours, legends sorted as text, a DAF axis stretched from 0.997 to 1.001):
// legend order that reads numbers as numbers, a distinct look per series, and value axes that
// do not blow round-off up into a slope.
#pragma once

#include <string>
#include <string_view>
#include <utility>

namespace vbi {

/// "Natural" order: digit runs compare as numbers ("step_5mm" < "step_12mm" < "step_40mm",
/// "30 mph" < "100 mph"), everything else character by character.
bool NaturalLess(std::string_view a, std::string_view b);

/// Number of series SeriesStyle tells apart (distinct colour and dash pattern).
inline constexpr int kDistinctSeries = 30;
/// gnuplot line style of series k: one of ten colours (a colour-blind-safe set) and, after
/// each ten, the next dash pattern ("lc rgb '#0072b2' dt 1"); repeats after kDistinctSeries.
std::string SeriesStyle(int k);

/// The range of a DAF axis showing values lo..hi: at least 0.95 to 1.05 (DAFs that differ in
/// the third decimal are one value for a bridge engineer), widened to the data with a margin.
std::pair<double, double> DafAxisRange(double lo, double hi);

}  // namespace vbi

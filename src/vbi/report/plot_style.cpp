// plot_style.cpp — legend order, series styles and DAF axis ranges (plot_style.hpp).
#include "vbi/report/plot_style.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

namespace vbi {

bool NaturalLess(std::string_view a, std::string_view b) {
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie])) ++ie;
      while (je < b.size() && digit(b[je])) ++je;
      // Compare the numbers without leading zeros: by length, then digit by digit.
      std::string_view na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      while (na.size() > 1 && na.front() == '0') na.remove_prefix(1);
      while (nb.size() > 1 && nb.front() == '0') nb.remove_prefix(1);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

std::string SeriesStyle(int k) {
  // Okabe & Ito's colour-blind-safe colours, black dropped, plus three darker ones.
  static const char* const kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00",
                                         "#56b4e9", "#8c564b", "#f0e442", "#7f7f7f", "#1f1f7a"};
  const int n = k % kDistinctSeries;
  return fmt::format("lc rgb '{}' dt {}", kColours[n % 10], 1 + n / 10);
}

std::pair<double, double> DafAxisRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.95, 1.05};
  const double margin = 0.05 * std::max(hi - lo, 0.0);
  return {std::min(0.95, lo - margin), std::max(1.05, hi + margin)};
}

}  // namespace vbi

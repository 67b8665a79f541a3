// option_checks.cpp — validators of command-line option values (option_checks.hpp).
#include "vbi/commandline/option_checks.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "vbi/core/csv_table.hpp"

namespace vbi::cli {
namespace {

// The value as a message shows it: quoted, at most 60 characters (a huge value is cut).
std::string Shown(const std::string& v) {
  constexpr std::size_t kMax = 60;
  if (v.size() <= kMax) return fmt::format("\"{}\"", v);
  return fmt::format("\"{}...\" ({} characters)", v.substr(0, kMax), v.size());
}

bool AllDigits(const std::string& s, std::size_t from) {
  return s.size() > from && s.find_first_not_of("0123456789", from) == std::string::npos;
}

// A decimal floating-point number: digits, one '.', an exponent; no hex, inf or nan words.
bool DecimalNumber(const std::string& s, double* v) {
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(*v);
}

std::string Bound(double x) { return fmt::format("{:g}", x); }

}  // namespace

CLI::Validator Integer(long long lo, long long hi, const std::string& what) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        const std::string rule = fmt::format("must be a whole number from {} to {} ({})", lo, hi, what);
        const std::size_t from = !v.empty() && v[0] == '-' ? 1 : 0;
        if (!AllDigits(v, from)) return fmt::format("{}: {}, in decimal digits", Shown(v), rule);
        errno = 0;
        const long long x = std::strtoll(v.c_str(), nullptr, 10);
        if (errno == ERANGE || x < lo || x > hi) return fmt::format("{}: {}", Shown(v), rule);
        return {};
      },
      fmt::format("INT in [{}, {}]", lo, hi));
}

CLI::Validator Unsigned64(const std::string& what) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        const std::string rule = fmt::format("must be a whole number from 0 to {} ({}), in decimal digits",
                                             std::numeric_limits<unsigned long long>::max(), what);
        if (!AllDigits(v, 0)) return fmt::format("{}: {}", Shown(v), rule);
        errno = 0;
        std::strtoull(v.c_str(), nullptr, 10);
        if (errno == ERANGE) return fmt::format("{}: {}", Shown(v), rule);
        return {};
      },
      "UINT64");
}

CLI::Validator Number(double lo, double hi, bool lo_open, const std::string& what) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        std::string range = fmt::format("{} {}", lo_open ? ">" : ">=", Bound(lo));
        if (!std::isinf(hi)) range += fmt::format(" and <= {}", Bound(hi));
        const std::string rule = fmt::format("must be a finite decimal number {} ({})", range, what);
        double x = 0;
        if (!DecimalNumber(v, &x) || x < lo || (lo_open && x == lo) || x > hi)
          return fmt::format("{}: {}", Shown(v), rule);
        return {};
      },
      "NUMBER");
}

CLI::Validator QuantityOf(const Dim& d, bool positive, const std::string& example) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        std::string what = DescribeDim(d);  // "a length, e.g. ..." -> "a length"
        what = what.substr(0, what.find(", e.g."));
        const std::string rule = fmt::format("expected {} (finite, {}) with its unit, e.g. \"{}\"", what,
                                             positive ? "> 0" : ">= 0", example);
        Quantity q;
        try {
          q = ParseQuantity(v);
        } catch (const std::invalid_argument& e) {
          return fmt::format("{}: {}; {}", Shown(v), CutForMessage(e.what(), 200), rule);  // it may quote v
        }
        if (!(q.dim == d) || !std::isfinite(q.si) || (positive ? !(q.si > 0) : !(q.si >= 0)))
          return fmt::format("{}: {}", Shown(v), rule);
        return {};
      },
      "QUANTITY");
}

CLI::Validator NonEmpty(const std::string& example) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        if (v.empty()) return fmt::format("\"\": must not be empty, e.g. {}", example);
        return {};
      },
      "TEXT");
}

CLI::Validator ExistingFile() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        namespace fs = std::filesystem;
        std::error_code ec;
        if (v.empty()) return "\"\": an empty file name; give a file";
        const fs::file_status st = fs::status(v, ec);
        if (!fs::exists(st)) return fmt::format("{}: file does not exist", Shown(v));
        if (fs::is_directory(st)) return fmt::format("{}: is a folder, not a file", Shown(v));
        return {};
      },
      "FILE");
}

CLI::Validator AnyText() {
  return CLI::Validator([](std::string&) -> std::string { return {}; }, "TEXT");
}

CLI::Validator List(const CLI::Validator& item, const std::string& example) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        const std::string rule = fmt::format("expected a comma-separated list, e.g. \"{}\"", example);
        std::set<std::string> seen;
        std::stringstream ss(v);
        int n = 0;
        for (std::string x; std::getline(ss, x, ',');) {
          const auto b = x.find_first_not_of(' '), e = x.find_last_not_of(' ');
          if (b == std::string::npos) return fmt::format("{}: an empty item; {}", Shown(v), rule);
          std::string t = x.substr(b, e - b + 1);
          if (!seen.insert(t).second) return fmt::format("{}: {} is listed twice", Shown(v), Shown(t));
          // (an item validator of CLI11's own, IsMember, quotes the item whole: cut)
          if (const std::string p = item(t); !p.empty()) return fmt::format("{}: item {}", Shown(v), CutForMessage(p, 200));
          ++n;
        }
        if (n == 0 || v.back() == ',') return fmt::format("{}: {}", Shown(v), n == 0 ? "an empty list; " + rule : "an empty item; " + rule);
        return {};
      },
      "LIST");
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string x; std::getline(ss, x, ',');) {
    const auto b = x.find_first_not_of(' '), e = x.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(x.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace vbi::cli

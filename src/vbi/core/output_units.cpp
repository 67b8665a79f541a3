// output_units.cpp — unit systems of outputs (see output_units.hpp for the table).
#include "vbi/core/output_units.hpp"

#include <array>
#include <cctype>
#include <stdexcept>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

constexpr double kLbm = 0.45359237;
constexpr double kKip = 1000 * unit::kPoundForce;

struct QtyUnits {
  OutQty q;
  double us_si, si_si;                  // SI value of one output unit
  const char *us_symbol, *si_symbol;    // text and axis labels
  const char *us_suffix, *si_suffix;    // column names
  const char *us_expr, *si_expr;        // unit expressions (units.hpp grammar; "g" = gravity)
};

const std::array<QtyUnits, 13>& Units() {
  constexpr double in = unit::kInch, ft = unit::kFoot, lbf = unit::kPoundForce;
  static const std::array<QtyUnits, 13> t = {{
      {OutQty::kTime, 1.0, 1.0, "s", "s", "s", "s", "s", "s"},
      {OutQty::kNone, 1.0, 1.0, "", "", "", "", "1", "1"},
      {OutQty::kStation, ft, 1.0, "ft", "m", "ft", "m", "ft", "m"},
      {OutQty::kDisplacement, in, 1e-3, "in", "mm", "in", "mm", "in", "mm"},
      {OutQty::kForce, lbf, 1e3, "lbf", "kN", "lbf", "kN", "lbf", "kN"},
      {OutQty::kLargeForce, kKip, 1e3, "kip", "kN", "kip", "kN", "kip", "kN"},
      {OutQty::kMoment, kKip * ft, 1e3, "kip·ft", "kN·m", "kipft", "kNm", "kip*ft", "kN*m"},
      {OutQty::kSpeed, unit::kMph, 1 / 3.6, "mph", "km/h", "mph", "kmh", "mph", "km/h"},
      {OutQty::kAcceleration, unit::kGravity, 1.0, "g", "m/s²", "g", "m_s2", "g", "m/s^2"},
      {OutQty::kStiffness, lbf / in, 1e3, "lbf/in", "kN/m", "lbf_in", "kN_m", "lbf/in", "kN/m"},
      {OutQty::kDamping, lbf / in, 1e3, "lbf·s/in", "kN·s/m", "lbf_s_in", "kN_s_m", "lbf*s/in", "kN*s/m"},
      {OutQty::kMass, kLbm, 1.0, "lbm", "kg", "lbm", "kg", "lbm", "kg"},
      {OutQty::kInertia, kLbm * ft * ft, 1.0, "lbm·ft²", "kg·m²", "lbm_ft2", "kg_m2", "lbm*ft^2", "kg*m^2"},
  }};
  return t;
}

const QtyUnits& Of(OutQty q) {
  for (const auto& u : Units())
    if (u.q == q) return u;
  VBI_CHECK(false, "output quantity without units");
  return Units().front();
}

// Unit names by system (units.cpp's table); the others (s, ms, min, h, Hz, rad, deg, %,
// cycles) belong to neither.
constexpr std::string_view kUsNames[] = {"in", "ft", "mi", "lbm", "slug", "lbf", "lb",
                                         "kip", "psi", "ksi", "mph"};
constexpr std::string_view kSiNames[] = {"m", "cm", "mm", "km", "kg", "g", "t", "N",
                                         "kN", "MN", "Pa", "kPa", "MPa", "GPa"};

bool IsIn(std::string_view name, const auto& list) {
  for (std::string_view n : list)
    if (n == name) return true;
  return false;
}

}  // namespace

std::string_view ToString(UnitSystem s) { return s == UnitSystem::kSI ? "si" : "us"; }

std::optional<UnitSystem> ParseUnitSystem(std::string_view text) {
  if (text == "si") return UnitSystem::kSI;
  if (text == "us") return UnitSystem::kUS;
  return std::nullopt;
}

std::optional<UnitSystem> UnitSystemOf(std::string_view text) {
  bool us = false, si = false;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::string_view word = text.substr(i, j - i);
    i = j;
    if (word.empty() || std::isdigit(static_cast<unsigned char>(word.front())) ||
        word.front() == '-' || word.front() == '+' || word.front() == '.')
      continue;  // a number
    // A unit expression: names joined by * and /, each with an optional ^n.
    std::size_t a = 0;
    while (a <= word.size()) {
      std::size_t b = word.find_first_of("*/", a);
      if (b == std::string_view::npos) b = word.size();
      std::string_view name = word.substr(a, b - a);
      name = name.substr(0, name.find('^'));
      us = us || IsIn(name, kUsNames);
      si = si || IsIn(name, kSiNames);
      a = b + 1;
    }
  }
  if (us == si) return std::nullopt;
  return us ? UnitSystem::kUS : UnitSystem::kSI;
}

UnitSystem DetectUnitSystem(const ConfigDocument& doc) {
  int speed_us = 0, speed_si = 0, length_us = 0, length_si = 0;
  for (const std::string& s : doc.StringValues()) {
    Quantity q;
    try {
      q = ParseQuantity(s);
    } catch (const std::invalid_argument&) {
      continue;  // not a quantity
    }
    const std::optional<UnitSystem> sys = UnitSystemOf(s);
    if (!sys) continue;
    const bool us = *sys == UnitSystem::kUS;
    if (q.dim == dim::kVelocity) (us ? speed_us : speed_si)++;
    if (q.dim == dim::kLength) (us ? length_us : length_si)++;
  }
  if (speed_us != speed_si) return speed_us > speed_si ? UnitSystem::kUS : UnitSystem::kSI;
  if (length_us != length_si) return length_us > length_si ? UnitSystem::kUS : UnitSystem::kSI;
  return UnitSystem::kSI;
}

double OutputUnits::FromSi(OutQty q, double si) const {
  const QtyUnits& u = Of(q);
  return si / (system_ == UnitSystem::kSI ? u.si_si : u.us_si);
}

double OutputUnits::ToSi(OutQty q, double value) const {
  const QtyUnits& u = Of(q);
  return value * (system_ == UnitSystem::kSI ? u.si_si : u.us_si);
}

std::string OutputUnits::Symbol(OutQty q) const {
  return system_ == UnitSystem::kSI ? Of(q).si_symbol : Of(q).us_symbol;
}

std::string OutputUnits::Suffix(OutQty q) const {
  return system_ == UnitSystem::kSI ? Of(q).si_suffix : Of(q).us_suffix;
}

std::string OutputUnits::Expr(OutQty q) const {
  return system_ == UnitSystem::kSI ? Of(q).si_expr : Of(q).us_expr;
}

std::string OutputUnits::Column(std::string_view stem, OutQty q) const {
  if (q == OutQty::kNone) return std::string(stem);
  return std::string(stem) + "_" + Suffix(q);
}

}  // namespace vbi

// units.cpp — the unit table and the quantity parser (see units.hpp for the grammar).
#include "vbi/core/units.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

namespace vbi {
namespace {

struct UnitDef {
  double factor;  // SI value of one unit
  Dim dim;
};

const std::unordered_map<std::string, UnitDef>& Table() {
  using namespace dim;
  constexpr double in = unit::kInch, ft = unit::kFoot, lbf = unit::kPoundForce;
  constexpr double lbm = 0.45359237;
  static const std::unordered_map<std::string, UnitDef> t = {
      // length
      {"m", {1.0, kLength}}, {"cm", {0.01, kLength}}, {"mm", {1e-3, kLength}},
      {"km", {1e3, kLength}}, {"in", {in, kLength}}, {"ft", {ft, kLength}},
      {"mi", {1609.344, kLength}},
      // mass
      {"kg", {1.0, kMass}}, {"g", {1e-3, kMass}}, {"t", {1e3, kMass}},
      {"lbm", {lbm, kMass}}, {"slug", {lbf / ft, kMass}},
      // time
      {"s", {1.0, kTime}}, {"ms", {1e-3, kTime}}, {"min", {60.0, kTime}}, {"h", {3600.0, kTime}},
      {"Hz", {1.0, kFrequency}},
      // force ("lb" is a pound-force here: the report's loads are weights)
      {"N", {1.0, kForce}}, {"kN", {1e3, kForce}}, {"MN", {1e6, kForce}},
      {"lbf", {lbf, kForce}}, {"lb", {lbf, kForce}}, {"kip", {1e3 * lbf, kForce}},
      // pressure
      {"Pa", {1.0, kPressure}}, {"kPa", {1e3, kPressure}}, {"MPa", {1e6, kPressure}},
      {"GPa", {1e9, kPressure}}, {"psi", {lbf / (in * in), kPressure}},
      {"ksi", {1e3 * lbf / (in * in), kPressure}},
      // speed
      {"mph", {unit::kMph, kVelocity}},
      // dimensionless
      {"rad", {1.0, kNone}}, {"deg", {std::numbers::pi / 180.0, kNone}}, {"%", {0.01, kNone}},
      {"1", {1.0, kNone}},
      // a count: spatial frequencies n in "cycles/m" (ISO 8608); 1 cycle = 1, not 2π rad
      {"cycle", {1.0, kNone}}, {"cycles", {1.0, kNone}},
  };
  return t;
}

// Largest |power| of one unit name ("m^4", "s^-2"), and of the whole expression's dimension
// exponents: far beyond any physical quantity, small enough that the exponent sums can never
// overflow an int and the factor stays finite ("in^2147483647" was once read as 0 of L^2^31).
constexpr int kMaxPower = 12;
constexpr int kMaxExponent = 99;

// Parses one unit expression such as "lbf*s^2/in" into factor and dimension.
UnitDef ParseUnitExpr(std::string_view expr, std::string_view whole) {
  UnitDef out{1.0, dim::kNone};
  int sign = +1;
  std::size_t i = 0;
  while (i <= expr.size()) {
    std::size_t j = expr.find_first_of("*/", i);
    if (j == std::string_view::npos) j = expr.size();
    std::string_view tok = expr.substr(i, j - i);
    int power = 1;
    if (auto c = tok.find('^'); c != std::string_view::npos) {
      std::string_view p = tok.substr(c + 1);
      auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), power);
      if (ec != std::errc() || ptr != p.data() + p.size())
        throw std::invalid_argument(fmt::format("bad power '{}' in \"{}\"", p, whole));
      if (power < -kMaxPower || power > kMaxPower)
        throw std::invalid_argument(fmt::format("power '{}' in \"{}\" is out of range (-{} to {})",
                                                p, whole, kMaxPower, kMaxPower));
      tok = tok.substr(0, c);
    }
    auto it = Table().find(std::string(tok));
    if (tok.empty() || it == Table().end())
      throw std::invalid_argument(fmt::format(
          "unknown unit '{}' in \"{}\" (known: m mm cm km in ft mi kg g t lbm slug s ms min h Hz "
          "N kN MN lbf lb kip Pa kPa MPa GPa psi ksi mph rad deg % cycles, joined by * and /, powers ^n)",
          tok, whole));
    const int e = sign * power;
    out.factor *= std::pow(it->second.factor, e);
    out.dim.L += e * it->second.dim.L;
    out.dim.M += e * it->second.dim.M;
    out.dim.T += e * it->second.dim.T;
    for (int x : {out.dim.L, out.dim.M, out.dim.T})
      if (x < -kMaxExponent || x > kMaxExponent)
        throw std::invalid_argument(fmt::format(
            "\"{}\" has a dimension exponent beyond {} (no physical quantity has)", whole,
            kMaxExponent));
    if (j == expr.size()) break;
    // Everything after the first '/' is in the denominator: "lbf*s^2/in*ft" = lbf·s²/(in·ft).
    if (expr[j] == '/') {
      if (sign < 0) throw std::invalid_argument(fmt::format("two '/' in \"{}\"", whole));
      sign = -1;
    }
    i = j + 1;
  }
  return out;
}

}  // namespace

Quantity ParseQuantity(std::string_view text) {
  const std::string_view ws = " \t";
  std::size_t pos = 0;
  Quantity q;
  bool first = true;
  auto skip = [&] {
    while (pos < text.size() && ws.find(text[pos]) != std::string_view::npos) ++pos;
  };
  skip();
  if (pos == text.size()) throw std::invalid_argument("empty quantity");
  while (pos < text.size()) {
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(text.data() + pos, text.data() + text.size(), value);
    if (ec != std::errc())
      throw std::invalid_argument(fmt::format("expected a number at '{}'", text.substr(pos)));
    if (!std::isfinite(value)) throw std::invalid_argument("value is not finite");
    pos = static_cast<std::size_t>(ptr - text.data());
    skip();
    std::size_t end = text.find_first_of(ws, pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view u = text.substr(pos, end - pos);
    if (u.empty()) throw std::invalid_argument("a number needs a unit");
    UnitDef def = ParseUnitExpr(u, text);
    // Powers within range can still multiply to 0 or infinity ("mm^12*mm^12/km^12*km^12...").
    if (!std::isnormal(def.factor))
      throw std::invalid_argument(fmt::format("the unit \"{}\" is out of range of a double", u));
    if (!first && !(def.dim == q.dim))
      throw std::invalid_argument("terms of a compound quantity must share one dimension");
    q.si += value * def.factor;
    // A value that is finite as written but not in SI ("1e308 kip*in^2" = 2.9e309 N*m^2).
    if (!std::isfinite(q.si))
      throw std::invalid_argument("too large: overflows to infinity in SI units");
    q.dim = def.dim;
    first = false;
    pos = end;
    skip();
  }
  return q;
}

std::string DescribeDim(const Dim& d) {
  struct Named {
    Dim d;
    const char* text;
  };
  static const Named names[] = {
      {dim::kNone, "a dimensionless value, e.g. \"2 %\""},
      {dim::kLength, "a length, e.g. \"50 ft\""},
      {dim::kMass, "a mass, e.g. \"500 kg\""},
      {dim::kTime, "a time, e.g. \"0.5 ms\""},
      {dim::kFrequency, "a frequency, e.g. \"10 Hz\""},
      {dim::kVelocity, "a speed, e.g. \"30 mph\""},
      {dim::kForce, "a force, e.g. \"6360 lbf\""},
      {dim::kStiffness, "a stiffness (force/length), e.g. \"4000 lbf/in\""},
      {dim::kDamping, "a damping coefficient (force/velocity), e.g. \"10 lbf*s/in\""},
      {dim::kMassPerLength, "a mass per length, e.g. \"1500 kg/m\""},
      {dim::kInertia, "a mass moment of inertia, e.g. \"2000 kg*m^2\""},
      {dim::kFlexuralRigidity, "a bending stiffness EI, e.g. \"3e9 N*m^2\""},
      {dim::kPressure, "a pressure or modulus, e.g. \"29000 ksi\""},
      {dim::kSpatialFrequency, "a spatial frequency, e.g. \"0.1 cycles/m\""},
      {dim::kDisplacementPsd, "a displacement PSD Gd(n) (length^3), e.g. \"16e-6 m^3\""},
  };
  for (const auto& n : names)
    if (n.d == d) return n.text;
  return fmt::format("a quantity of dimension L^{} M^{} T^{}", d.L, d.M, d.T);
}

std::string SiSymbol(const Dim& d) {
  // The named SI units an engineer reads (N, N/m, N·m²), then the base units of any other.
  struct Named {
    Dim d;
    const char* symbol;
  };
  static const Named names[] = {
      {dim::kForce, "N"},           {dim::kStiffness, "N/m"},          {dim::kDamping, "N·s/m"},
      {dim::kFlexuralRigidity, "N·m²"}, {dim::kPressure, "Pa"},         {dim::kFrequency, "Hz"},
      {dim::kVelocity, "m/s"},      {dim::kAcceleration, "m/s²"},      {dim::kMassPerLength, "kg/m"},
      {dim::kInertia, "kg·m²"},     {dim::kSpatialFrequency, "cycles/m"}, {dim::kDisplacementPsd, "m³"},
  };
  for (const auto& n : names)
    if (n.d == d) return n.symbol;
  std::string s;
  auto add = [&](const char* sym, int e) {
    if (e == 0) return;
    if (!s.empty()) s += "*";
    s += sym;
    if (e != 1) s += "^" + std::to_string(e);
  };
  add("m", d.L);
  add("kg", d.M);
  add("s", d.T);
  return s.empty() ? "1" : s;
}

}  // namespace vbi

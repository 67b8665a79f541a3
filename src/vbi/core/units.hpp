// units.hpp — quantities with units, as written in the data files ("50 ft", "6360 lbf",
// "4000 lbf/in", "30 mph", "2 %", "5 ft 7 in"), converted once to SI (m, kg, s, N, rad).
//
// Grammar: a quantity is one or more "<number> <unit-expression>" terms of the same
// dimension, summed ("5 ft 7 in"). A unit expression has no spaces: unit names joined by
// '*' or '/', each with an optional '^n' power ("lbf*s/in", "kip*ft^2", "kg/m"); all names after the first
// '/' are in the denominator.
#pragma once

#include <string>
#include <string_view>

namespace vbi {

/// Physical dimension as integer exponents of length, mass and time.
struct Dim {
  int L = 0, M = 0, T = 0;
  constexpr bool operator==(const Dim&) const = default;
  constexpr Dim operator*(const Dim& o) const { return {L + o.L, M + o.M, T + o.T}; }
  constexpr Dim operator/(const Dim& o) const { return {L - o.L, M - o.M, T - o.T}; }
};

namespace dim {
inline constexpr Dim kNone{0, 0, 0};            ///< dimensionless (ratio, %, angle)
inline constexpr Dim kLength{1, 0, 0};          ///< m
inline constexpr Dim kMass{0, 1, 0};            ///< kg
inline constexpr Dim kTime{0, 0, 1};            ///< s
inline constexpr Dim kFrequency{0, 0, -1};      ///< Hz = 1/s
inline constexpr Dim kVelocity{1, 0, -1};       ///< m/s
inline constexpr Dim kAcceleration{1, 0, -2};   ///< m/s^2
inline constexpr Dim kForce{1, 1, -2};          ///< N
inline constexpr Dim kStiffness{0, 1, -2};      ///< N/m
inline constexpr Dim kDamping{0, 1, -1};        ///< N·s/m
inline constexpr Dim kMassPerLength{-1, 1, 0};  ///< kg/m
inline constexpr Dim kInertia{2, 1, 0};         ///< kg·m² (mass moment of inertia)
inline constexpr Dim kFlexuralRigidity{3, 1, -2};  ///< N·m² (EI)
inline constexpr Dim kPressure{-1, 1, -2};      ///< Pa
inline constexpr Dim kSpatialFrequency{-1, 0, 0};  ///< cycles/m (n, ISO 8608)
inline constexpr Dim kDisplacementPsd{3, 0, 0};    ///< m^3 = m^2/(cycles/m): Gd(n), ISO 8608
}  // namespace dim

/// A parsed quantity: value in SI and its dimension.
struct Quantity {
  double si = 0.0;
  Dim dim{};
};

/// Parses a quantity string. Throws std::invalid_argument with a user-facing reason.
Quantity ParseQuantity(std::string_view text);

/// Human name of a dimension with an example, for error messages:
/// e.g. "a stiffness (force/length), e.g. \"4000 lbf/in\"".
std::string DescribeDim(const Dim& d);

/// SI unit symbol of a dimension for messages and the key reference: the named unit when
/// there is one ("N", "N/m", "N·m²", "Pa", "Hz"), else base units ("kg", "m^4", "1").
std::string SiSymbol(const Dim& d);

/// Conversion factors for outputs (value_in_unit = si / factor).
namespace unit {
inline constexpr double kInch = 0.0254;
inline constexpr double kFoot = 0.3048;
inline constexpr double kPoundForce = 4.4482216152605;
inline constexpr double kMph = 0.44704;
inline constexpr double kGravity = 9.80665;  ///< standard gravity [m/s²]
}  // namespace unit

}  // namespace vbi

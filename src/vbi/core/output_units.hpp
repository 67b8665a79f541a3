// output_units.hpp — the unit system of what vbi writes: one home for the choice (SI or US
// customary), for the unit of every kind of output quantity and for the unit suffixes of CSV
// column names. Inside, vbi is SI (docs/units.md); outputs are in the unit system of the
// experiment file unless `[output] units` or `--units` says otherwise.
//
//   quantity       US            SI
//   station        ft            m          route stations, spans, lengths
//   displacement   in            mm         deflections, axle–frame, profile elevations
//   force          lbf           kN         tyre forces, static loads, link forces
//   large force    kip           kN         girder shears and support reactions
//   moment         kip·ft        kN·m       girder bending moments
//   speed          mph           km/h
//   acceleration   g             m/s²       deck accelerations
//   stiffness      lbf/in        kN/m
//   damping        lbf·s/in      kN·s/m
//   mass           lbm           kg
//   inertia        lbm·ft²       kg·m²      (mass moment of inertia)
//   time           s             s
//   none           —             —          ratios, states (columns without suffix)
//
// Column names end in `_<suffix>`: `G1_defl_in` ↔ `G1_defl_mm`, `W1R_force_lbf` ↔
// `W1R_force_kN`, `G1_moment_kipft` ↔ `G1_moment_kNm`, `G1_accel_g` ↔ `G1_accel_m_s2`,
// `front_station_ft` ↔ `front_station_m`, `speed_mph` ↔ `speed_kmh`. Time histories and
// metrics are SI inside (coupling/time_history.hpp: each channel has a name stem and an
// OutQty); writers name and convert them with `Column` / `FromSi`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vbi {

class ConfigDocument;

/// The unit system of outputs.
enum class UnitSystem { kUS, kSI };

/// "si" | "us".
std::string_view ToString(UnitSystem s);
/// "si" → kSI, "us" → kUS; nullopt otherwise.
std::optional<UnitSystem> ParseUnitSystem(std::string_view text);

/// The unit system a quantity text is written in ("60 km/h" → SI, "30 mph" → US, "5 ft 7 in"
/// → US); nullopt when its units belong to neither (s, Hz, %, deg) or to both.
std::optional<UnitSystem> UnitSystemOf(std::string_view quantity_text);

/// The default output system of a data file, from the units typed in its quantities: the
/// system most of its speeds are typed in; on a tie (or no speed), the system most of its
/// lengths are typed in; on a tie again, SI. Strings that are not quantities are ignored.
UnitSystem DetectUnitSystem(const ConfigDocument& doc);

/// Kinds of output quantities (the table in the file header).
/// kTime is seconds in both systems; kNone is a number without unit (a ratio, a state): its
/// columns have no suffix.
enum class OutQty {
  kStation, kDisplacement, kForce, kLargeForce, kMoment, kSpeed, kAcceleration, kStiffness,
  kDamping, kMass, kInertia, kTime, kNone
};


/// The units outputs are written in.
class OutputUnits {
 public:
  explicit OutputUnits(UnitSystem s = UnitSystem::kUS) : system_(s) {}
  UnitSystem system() const { return system_; }
  bool si() const { return system_ == UnitSystem::kSI; }

  /// An SI value [m, N, N·m, m/s, ...] in the output unit of `q`.
  double FromSi(OutQty q, double si) const;
  /// A value in the output unit of `q` in SI.
  double ToSi(OutQty q, double value) const;
  /// Unit for text, tables and axis labels: "in" | "mm", "kip·ft" | "kN·m", "km/h".
  std::string Symbol(OutQty q) const;
  /// Unit as an expression of the units grammar, for CSV unit fields: "kip*ft" | "kN*m"
  /// ("g" is the standard gravity here, as in the US columns).
  std::string Expr(OutQty q) const;
  /// Unit for column names: "in" | "mm", "kipft" | "kNm", "kmh", "m_s2".
  std::string Suffix(OutQty q) const;
  /// `stem` + "_" + Suffix(q); `stem` alone for kNone.
  std::string Column(std::string_view stem, OutQty q) const;

 private:
  UnitSystem system_;
};

}  // namespace vbi

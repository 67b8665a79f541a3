// influence_output.hpp — influence lines of a bridge, for `vbi influence`.
//
// Files (into the caller's OutputDir; the caller commits it):
//   influence.csv  station_<m|ft> of a unit downward force (every FE node and points between),
//                  then per section `<s>_defl_<mm|in>_per_<kN|kip>` (not at supports),
//                  `<s>_moment_<kNm|kipft>_per_<kN|kip>` (not at the deck ends), the shear
//                  `<s>_shear` (at an interior support `<s>_shear_left`, `<s>_shear_right`;
//                  per unit force: no unit) and per support `<support>_reaction` (no unit).
//                  Signs: deflection down, moment sagging +, V = dM/dx, reactions up.
//   influence.gp / influence.svg   four panels (deflection, moment, shear, reaction) against
//                  the load station; at most kMaxInfluencePlotted sections drawn (all in the CSV).
// Console: per section and response the extreme ordinates and where the force gives them.
// The sections are the bridge file's (ResponseSectionsOf: defaults, `[sections] every`,
// `[[section]]`); the lines come from bridge/influence_lines.hpp (exact statics).
#pragma once

#include <ostream>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"

namespace vbi {

/// Sections drawn per panel of influence.svg (more crowd the legend; the CSV has them all).
inline constexpr int kMaxInfluencePlotted = 12;

/// Writes the influence lines of `spec` with `per_element` load stations per FE element
/// (1 = the nodes only). Throws InputError for a bad spec.
void WriteInfluenceLines(const BridgeSpec& spec, int per_element, OutputDir& out, std::ostream& console,
                         UnitSystem units);

}  // namespace vbi

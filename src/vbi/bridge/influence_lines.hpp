// influence_lines.hpp — static influence lines of a girder: the response at each section
// (deflection, bending moment, shear on both sides) and each support reaction to a unit
// downward force moved along the deck, solved on the full FE girder (K u = f).
//
// Signs as the girder responses (girder_responses.hpp): deflection down, moment sagging +,
// shear V = dM/dx, reactions up. Per unit force: deflection [m/N], moment [m], shear and
// reactions [-]. Hermite elements are nodally exact for point forces on a beam of uniform EI
// per element and the moment, shear and reactions come from exact statics of the loaded
// element, so these lines equal the three-moment (Müller-Breslau) ones at every load station;
// a deflection is exact at the nodes (tests/verification/influence_lines_test.cpp).
#pragma once

#include <vector>

#include "vbi/bridge/girder_responses.hpp"

namespace vbi {

/// Ordinates of every response of a GirderResponses, one set per load station.
struct InfluenceLines {
  std::vector<double> stations;              ///< load stations [m from the deck start]
  std::vector<GirderResponseValues> values;  ///< per station: responses to 1 N there
};

/// Load stations for influence lines: every FE node and `per_element − 1` evenly spaced
/// points inside each element (per_element >= 1), in station order.
std::vector<double> InfluenceStations(const FeGirder& fe, int per_element);

/// The influence lines of `responses` at `stations` (unit downward force of 1 N).
InfluenceLines ComputeInfluenceLines(const GirderResponses& responses, const std::vector<double>& stations);

}  // namespace vbi

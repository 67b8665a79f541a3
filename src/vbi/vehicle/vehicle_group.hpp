// vehicle_group.hpp — several vehicles as one model: vehicles in lanes side by side and in
// convoys, crossing together at one speed. Each vehicle keeps its own bodies, links and tyres;
// the group's coordinates are theirs one after another (block-diagonal M, C, K; B of all the
// tyres), so nothing but the deck couples them: every tyre rides on the same deflected
// profile and loads the same girder (coupling/crossing.hpp).
//
// Placement in the group's vehicle axes (vehicle_model.hpp: x positive REARWARD from the
// group's reference, y positive to the LEFT): a member's point (x, y) moves to
// (x + behind, y + offset). The group's reference is the first member's first axle, so a
// member with behind = 0 runs beside it (another lane) and one with behind > 0 follows it.
#pragma once

#include <string>
#include <vector>

#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

/// One member of a group.
struct PlacedVehicle {
  const VehicleModel* vehicle = nullptr;
  std::string prefix;   ///< put before its body, link and tyre names ("T2_" → tyre T2_1R)
  double behind = 0;    ///< its first axle's distance behind the group's reference [m], >= 0
  double offset = 0;    ///< lateral shift of its centreline [m, + left]
};

/// The group as one vehicle named `name`. Static tyre loads are each member's. Throws
/// InputError when the group is empty or two members' names clash (prefixes must differ).
VehicleModel GroupVehicles(const std::vector<PlacedVehicle>& members, const std::string& name);

/// Distance from a vehicle's first axle to its last (its wheelbase) [m].
double AxleSpread(const VehicleModel& v);

}  // namespace vbi

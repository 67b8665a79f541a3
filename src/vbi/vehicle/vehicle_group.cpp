// vehicle_group.cpp — several vehicles as one model (vehicle_group.hpp).
#include "vbi/vehicle/vehicle_group.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {

double AxleSpread(const VehicleModel& v) {
  double lo = 0, hi = 0;
  for (std::size_t i = 0; i < v.tyres().size(); ++i) {
    const double x = v.tyres()[i].point.x;
    lo = i == 0 ? x : std::min(lo, x);
    hi = i == 0 ? x : std::max(hi, x);
  }
  return hi - lo;
}

VehicleModel GroupVehicles(const std::vector<PlacedVehicle>& members, const std::string& name) {
  if (members.empty()) throw InputError(fmt::format("vehicle group {}: no vehicles", name));
  std::vector<RigidBody> bodies;
  std::vector<Link> links;
  std::vector<Tyre> tyres;
  std::set<std::string> body_names, tyre_names;
  for (const PlacedVehicle& m : members) {
    VBI_CHECK(m.vehicle != nullptr, "GroupVehicles: a member without a vehicle");
    const int first_body = static_cast<int>(bodies.size());
    for (RigidBody b : m.vehicle->bodies()) {
      b.name = m.prefix + b.name;
      if (!body_names.insert(b.name).second)
        throw InputError(fmt::format("vehicle group {}: two bodies named {} (give the vehicles different names)",
                                     name, b.name));
      b.x_cg += m.behind;
      b.y_cg += m.offset;
      b.index[0] = b.index[1] = b.index[2] = -1;  // numbered again by the group
      bodies.push_back(std::move(b));
    }
    auto place = [&](BodyPoint p) {
      p.body += first_body;
      p.x += m.behind;
      p.y += m.offset;
      return p;
    };
    for (Link l : m.vehicle->links()) {
      l.name = m.prefix + l.name;
      l.a = place(l.a);
      l.b = place(l.b);
      links.push_back(std::move(l));
    }
    for (Tyre t : m.vehicle->tyres()) {
      t.name = m.prefix + t.name;
      if (!tyre_names.insert(t.name).second)
        throw InputError(fmt::format("vehicle group {}: two tyres named {} (give the vehicles different names)",
                                     name, t.name));
      t.point = place(t.point);
      tyres.push_back(std::move(t));
    }
  }
  return VehicleModel(name, std::move(bodies), std::move(links), std::move(tyres));
}

}  // namespace vbi

// influence_lines.cpp — static influence lines by one static solve per load station.
#include "vbi/bridge/influence_lines.hpp"

#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {

std::vector<double> InfluenceStations(const FeGirder& fe, int per_element) {
  VBI_CHECK(per_element >= 1, fmt::format("InfluenceStations: per_element = {} < 1", per_element));
  const std::vector<double>& x = fe.node_stations();
  std::vector<double> out;
  for (std::size_t n = 0; n + 1 < x.size(); ++n)
    for (int k = 0; k < per_element; ++k) out.push_back(x[n] + (x[n + 1] - x[n]) * k / per_element);
  if (!x.empty()) out.push_back(x.back());
  return out;
}

InfluenceLines ComputeInfluenceLines(const GirderResponses& responses, const std::vector<double>& stations) {
  InfluenceLines il;
  il.stations = stations;
  il.values.resize(stations.size());
  std::vector<PointForce> load(1);
  for (std::size_t k = 0; k < stations.size(); ++k) {
    load[0] = {stations[k], 1.0};
    responses.Static(load, il.values[k]);
  }
  return il;
}

}  // namespace vbi

// channels.cpp — channel ids of a model and the simulated SI signal of each (channels.hpp).
#include "vbi/compare/channels.hpp"

#include <map>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

std::string AxleOf(std::string_view name) {
  if (name.size() < 2) return "";
  const char s = name.back();
  if (s != 'R' && s != 'L') return "";
  return std::string(name.substr(0, name.size() - 1));
}

std::string ChannelDef::ExpectedUnit() const {
  if (dim == dim::kForce) return "a force (N, kN, lbf, kip)";
  return "a length (m, mm, cm, in, ft)";
}

ModelChannels::ModelChannels(const std::vector<std::string>& tyres,
                             const std::vector<std::pair<std::string, std::string>>& links,
                             const std::vector<std::string>& gauges) {
  auto add = [&](ChannelDef d) {
    if (!Find(d.id)) defs_.push_back(std::move(d));
  };
  // Tyres, then axle sums in order of first appearance.
  std::vector<std::string> axles;
  std::map<std::string, std::vector<std::string>> axle_cols;
  for (const std::string& t : tyres) {
    const std::string col = "W" + t + "_force";
    add({"W" + t, ChannelKind::kTyreForce, dim::kForce, "force", {col}, false});
    const std::string a = AxleOf(t);
    if (a.empty()) continue;
    if (!axle_cols.count(a)) axles.push_back(a);
    axle_cols[a].push_back(col);
  }
  for (const std::string& a : axles)
    add({"W" + a, ChannelKind::kAxleForce, dim::kForce, "force", axle_cols[a], false});
  for (const std::string& g : gauges)
    add({g, ChannelKind::kGauge, dim::kLength, "defl", {g + "_defl"}, false});
  std::vector<std::string> link_axles;
  std::map<std::string, std::vector<std::string>> link_cols;
  for (const auto& [name, kind] : links) {
    const std::string col = "S" + name + "_" + kind;
    add({"S" + name, ChannelKind::kLink, dim::kLength, kind, {col}, false});
    if (kind != "suspension") continue;
    const std::string a = AxleOf(name);
    if (a.empty()) continue;
    if (!link_cols.count(a)) link_axles.push_back(a);
    link_cols[a].push_back(col);
  }
  for (const std::string& a : link_axles)
    add({"S" + a, ChannelKind::kAxleLink, dim::kLength, "suspension", link_cols[a], true});
  add({"front_station", ChannelKind::kPosition, dim::kLength, "", {"front_station"}, false});
}

ModelChannels ModelChannels::Of(const VehicleModel& v, const std::vector<std::string>& gauges) {
  std::vector<std::string> tyres;
  for (const auto& t : v.tyres()) tyres.push_back(t.name);
  std::vector<std::pair<std::string, std::string>> links;
  for (const auto& l : v.links()) links.emplace_back(l.name, l.kind);
  return ModelChannels(tyres, links, gauges);
}

const ChannelDef* ModelChannels::Find(std::string_view id) const {
  for (const ChannelDef& d : defs_)
    if (d.id == id) return &d;
  return nullptr;
}

std::string ModelChannels::ListIds() const {
  std::string s;
  for (const ChannelDef& d : defs_) s += (s.empty() ? "" : " ") + d.id;
  return s;
}

int SimulatedSeries::Index(std::string_view id) const {
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return static_cast<int>(i);
  return -1;
}

SimulatedSeries SimulatedChannels(const TimeHistory& h, const ModelChannels& m,
                                  const std::vector<std::string>& ids) {
  SimulatedSeries s;
  const int ct = h.layout.time, cs = h.layout.front_station;
  if (ct < 0 || cs < 0) throw InputError("simulated time history has no time or station channel");
  const int n = h.nrows();
  s.t.resize(static_cast<std::size_t>(n));
  s.front_station.resize(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    s.t[static_cast<std::size_t>(r)] = h.at(r, ct);
    s.front_station[static_cast<std::size_t>(r)] = h.at(r, cs);
  }
  for (const std::string& id : ids) {
    const ChannelDef* d = m.Find(id);
    if (!d)
      throw InputError(fmt::format("channel \"{}\" is not one of this model's: {}", id, m.ListIds()));
    std::vector<int> cols;
    for (const std::string& c : d->sources) {
      const int k = h.Find(c);
      if (k < 0)
        throw InputError(fmt::format("channel \"{}\": the simulated time history has no channel "
                                     "\"{}\"", id, c));
      cols.push_back(k);
    }
    std::vector<double> v(static_cast<std::size_t>(n), 0.0);
    const double scale = 1.0 / (d->mean ? double(cols.size()) : 1.0);
    for (int r = 0; r < n; ++r) {
      double sum = 0;
      for (int k : cols) sum += h.at(r, k);
      v[static_cast<std::size_t>(r)] = sum * scale;
    }
    s.ids.push_back(id);
    s.kinds.push_back(d->kind);
    s.values.push_back(std::move(v));
  }
  return s;
}

}  // namespace vbi

// candidates.cpp — the candidate effects as overlay entries (candidates.hpp).
#include "vbi/diagnose/candidates.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "vbi/compare/channels.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

std::vector<std::pair<std::string, double>> StaticSpringLoadsByAxle(const VehicleModel& v) {
  std::vector<std::string> axles;
  std::vector<double> sum, count;
  const Eigen::VectorXd& sag = v.static_sag();
  for (int l = 0; l < static_cast<int>(v.links().size()); ++l) {
    const Link& link = v.links()[l];
    if (link.kind != "suspension") continue;
    const std::string axle = AxleOf(link.name).empty() ? link.name : AxleOf(link.name);
    std::size_t k = 0;
    while (k < axles.size() && axles[k] != axle) ++k;
    if (k == axles.size()) {
      axles.push_back(axle);
      sum.push_back(0);
      count.push_back(0);
    }
    sum[k] += link.stiffness * std::abs(v.LinkRows().row(l).dot(sag));
    count[k] += 1;
  }
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < axles.size(); ++k) out.push_back({axles[k], sum[k] / count[k]});
  return out;
}

std::vector<double> StaticSpringLoads(const VehicleModel& v) {
  std::vector<double> out;
  for (const auto& [name, load] : StaticSpringLoadsByAxle(v)) out.push_back(load);
  return out;
}

std::vector<CandidateParameter> LeafFrictionParameters() {
  constexpr double in = 0.0254;
  return {{"ratio", "%", 100, 0.0, 0.15, 0.03}, {"rate_length", "in", 1 / in, 0.01 * in, 1.0 * in, 0.1 * in}};
}

std::vector<std::vector<double>> LeafFrictionStarts() {
  constexpr double in = 0.0254;
  return {{0.03, 0.05 * in}, {0.08, 0.05 * in}, {0.08, 0.3 * in}};
}

CandidateEffect TyreEnvelopingCandidate(double own_envelope, const std::string& origin,
                                        std::string description) {
  constexpr double in = 0.0254;
  return {"tyre_enveloping", std::move(description),
          {{"length", "in", 1 / in, 0.0, 16 * in, std::clamp(own_envelope, 0.0, 16 * in)}},
          [=](const std::vector<double>& x) {
            ModelOverlay o;
            o.Set("experiment.tyre_envelope", fmt::format("{:.8g} m", x[0]), origin);
            return o;
          }};
}

std::vector<CandidateEffect> StandardCandidates(const StudyModel& m,
                                                const std::vector<int>& run_indices,
                                                const CandidateHints& hints) {
  std::vector<CandidateEffect> c;
  const std::string origin = "vbi diagnose";
  c.push_back({"none", "the model as it is", {}, [](const std::vector<double>&) { return ModelOverlay{}; }});

  const std::string vtarget = "vehicle:" + m.experiment.vehicle_file.stem().string();
  // The vehicle file's [[axle]] and [[tandem]] tables (the default vehicle's document).
  const ConfigDocument* vdoc = nullptr;
  for (const auto& d : m.documents)
    if (d.kind == "vehicle" && d.doc.path().stem() == m.experiment.vehicle_file.stem()) {
      vdoc = &d.doc;
      break;
    }
  std::vector<std::string> axle_names, tandem_names;
  bool leaf_in_model = false;  // a friction table with a rate length: Coulomb removes it
  if (vdoc) {
    for (const char* group : {"axle", "tandem"})
      for (const auto& t : vdoc->Root().Tables(group)) {
        (group == std::string("axle") ? axle_names : tandem_names).push_back(t.Has("name") ? t.String("name") : "");
        if (t.ValueAt("friction.rate_length")) leaf_in_model = true;
      }
  }
  // Friction keys per suspension group: [[axle]] k → axle[k].friction, [[tandem]] j (its corner
  // springs, links "<tandem>R/L") → tandem[j].friction.
  std::vector<std::pair<std::string, double>> friction_keys;
  {
    const auto groups = StaticSpringLoadsByAxle(*m.vehicle);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::string key;
      for (std::size_t k = 0; k < axle_names.size() && key.empty(); ++k)
        if (axle_names[k] == groups[g].first) key = fmt::format("{}.axle[{}].friction", vtarget, k);
      for (std::size_t j = 0; j < tandem_names.size() && key.empty(); ++j)
        if (tandem_names[j] == groups[g].first) key = fmt::format("{}.tandem[{}].friction", vtarget, j);
      if (key.empty() && g < axle_names.size()) key = fmt::format("{}.axle[{}].friction", vtarget, g);
      if (!key.empty()) friction_keys.push_back({key, groups[g].second});
    }
  }
  // Over leaf friction already in the model (a diagnosis of its own updated model) the Coulomb
  // form removes the leaf's rate length (an overlay `unset`, core/overlay.hpp); nothing is
  // removed where there is none.
  c.push_back({"suspension_friction",
               "Coulomb friction on every suspension spring, slip force = ratio x the spring's static load",
               {{"ratio", "%", 100, 0.0, 0.15, 0.03}},
               [=](const std::vector<double>& x) {
                 ModelOverlay o;
                 for (const auto& [key, load] : friction_keys) {
                   o.Set(key + ".kind", "coulomb", origin);
                   o.Set(key + ".force", fmt::format("{:.6g} N", x[0] * load), origin);
                   if (leaf_in_model) o.Unset(key + ".rate_length", origin);
                 }
                 return o;
               }});
  // The same friction as Fancher's leaf hysteresis (docs/effects.md): envelopes ±ratio x the
  // static load, approached over the rate length β — a Coulomb law smoothed over β. With β free
  // it is a second parameter the BIC must pay for; it wins where the data's loops are rounded.
  c.push_back({"suspension_friction",
               "leaf-spring friction (Fancher) on every suspension spring: envelope ±ratio x the "
               "spring's static load, approached over the rate length",
               LeafFrictionParameters(),
               [=](const std::vector<double>& x) {
                 ModelOverlay o;
                 for (const auto& [key, load] : friction_keys) {
                   o.Set(key + ".kind", "leaf", origin);
                   o.Set(key + ".force", fmt::format("{:.6g} N", x[0] * load), origin);
                   o.Set(key + ".rate_length", fmt::format("{:.6g} m", x[1]), origin);
                 }
                 return o;
               },
               LeafFrictionStarts()});
  if (m.bridge) {
    c.push_back({"bridge_damping", "bridge damping ratio of critical (bridge.damping.ratio)",
                 {{"ratio", "%", 100, 0.002, 0.10, 0.02}},
                 [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   o.Set("bridge.damping.ratio", fmt::format("{:.6g} %", 100 * x[0]), origin);
                   return o;
                 }});
  }
  if (m.bridge && !m.bridge_spec.gauges.empty()) {
    const std::size_t ng = m.bridge_spec.gauges.size();
    c.push_back({"gauge_compliance",
                 "one gain and first-order lag common to every gauge (the instrument chain, [gauge.instrument])",
                 {{"gain", "%", 100, 0.8, 1.2, 1.0}, {"time_constant", "ms", 1e3, 0.0, 0.02, 0.002}},
                 [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   for (std::size_t g = 0; g < ng; ++g) {
                     o.Set(fmt::format("bridge.gauge[{}].instrument.gain", g), fmt::format("{:.8g} %", 100 * x[0]), origin);
                     o.Set(fmt::format("bridge.gauge[{}].instrument.time_constant", g),
                           fmt::format("{:.8g} ms", 1e3 * x[1]), origin);
                   }
                   return o;
                 }});
    if (!hints.gauge_measured) c.back().not_applicable = "no measured channel is a gauge";
  }
  std::vector<double> base_factor;
  for (int i : run_indices) base_factor.push_back(m.experiment.runs[i].tyre_stiffness_factor);
  c.push_back({"speed_tyre_stiffness",
               "every tyre stiffness of the diagnosed runs times a factor (the stiffness at the run's speed)",
               {{"factor", "-", 1, 0.7, 1.5, 1.0}},
               [=](const std::vector<double>& x) {
                 ModelOverlay o;
                 for (std::size_t r = 0; r < run_indices.size(); ++r)
                   o.Set(fmt::format("experiment.run[{}].tyre_stiffness_factor", run_indices[r]),
                         fmt::format("{:.8g}", base_factor[r] * x[0]), origin);
                 return o;
               }});
  bool one_way = false;
  for (int i : run_indices) one_way |= m.experiment.runs[i].coupling != Coupling::kCoupled;
  if (m.bridge && one_way) {
    c.push_back({"bridge_interaction", "the runs two-way coupled instead of one-way", {},
                 [=](const std::vector<double>&) {
                   ModelOverlay o;
                   for (int i : run_indices)
                     o.Set(fmt::format("experiment.run[{}].coupling", i), "coupled", origin);
                   return o;
                 }});
  }

  c.push_back(TyreEnvelopingCandidate(m.experiment.tyre_envelope, origin,
                                      "tyre envelope length (the profile averaged over the contact length)"));

  const std::size_t n_tandems = tandem_names.size();
  const std::size_t n_axles = axle_names.size();
  if (n_tandems > 0) {
    c.push_back({"tandem_member_mass", "walking-beam (connecting member) mass per side, every tandem",
                 {{"mass", "lbm", 1 / 0.45359237, 0.0, 500.0, 100.0}},
                 [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   for (std::size_t i = 0; i < n_tandems; ++i)
                     o.Set(fmt::format("{}.tandem[{}].member_mass", vtarget, i), fmt::format("{:.8g} kg", x[0]),
                           origin);
                   return o;
                 }});
  }

  // wheel_nonuniformity, one candidate per [[axle]]: a = A cos φ, b = A sin φ.
  {
    const double lbf = 4.4482216152605;
    for (std::size_t k = 0; k < n_axles; ++k) {
      double radius = kDefaultRollingRadius;
      for (const auto& t : m.vehicle->tyres())
        if (k < axle_names.size() && AxleOf(t.name) == axle_names[k] && t.nonuniformity.rolling_radius > 0)
          radius = t.nonuniformity.rolling_radius;
      const std::string axle = k < axle_names.size() ? axle_names[k] : std::to_string(k);
      c.push_back({"wheel_nonuniformity",
                   fmt::format("radial force variation A cos(s/R + phi) of axle {}'s wheels, R = {:.4g} in fixed; "
                               "a = A cos phi, b = A sin phi", axle, radius / 0.0254),
                   {{"a", "lbf", 1 / lbf, -1000 * lbf, 1000 * lbf, 0.0},
                    {"b", "lbf", 1 / lbf, -1000 * lbf, 1000 * lbf, 0.0}},
                   [=](const std::vector<double>& x) {
                     ModelOverlay o;
                     const std::string key = fmt::format("{}.axle[{}].nonuniformity", vtarget, k);
                     o.Set(key + ".amplitude", fmt::format("{:.8g} N", std::hypot(x[0], x[1])), origin);
                     o.Set(key + ".phase", fmt::format("{:.8g} rad", std::atan2(x[1], x[0])), origin);
                     o.Set(key + ".rolling_radius", fmt::format("{:.8g} m", radius), origin);
                     return o;
                   },
                   {{200 * lbf, 0.0}, {-200 * lbf, 0.0}, {0.0, 200 * lbf}, {0.0, -200 * lbf}}});
    }
  }

  // profile_feature: one half_sine (bump) or ramp (settlement) appended to each diagnosed
  // run's profile.
  {
    std::vector<std::pair<std::size_t, std::size_t>> targets;  // profile index, its feature count
    for (int i : run_indices) {
      const std::string& name = m.experiment.runs[i].profile;
      for (std::size_t p = 0; p < m.experiment.profiles.size(); ++p)
        if (m.experiment.profiles[p].name == name) {
          bool have = false;
          for (const auto& t : targets) have |= t.first == p;
          if (!have) targets.push_back({p, m.experiment.profiles[p].features.size()});
        }
    }
    const double in = 0.0254;
    double x_lo = hints.route_begin, x_hi = std::isfinite(hints.route_end) ? hints.route_end : x_lo + 200.0;
    if (!(x_hi > x_lo + 1)) x_hi = x_lo + 1;
    const double onset = std::isfinite(hints.onset_station) ? std::clamp(hints.onset_station, x_lo, x_hi)
                                                            : 0.5 * (x_lo + x_hi);
    std::vector<std::vector<double>> scan;
    for (double dx : {-3.0, -2.0, -1.0, -0.5, 0.0, 0.5})
      for (double h : {0.5 * in, -0.5 * in}) scan.push_back({std::clamp(onset + dx, x_lo, x_hi), h, 1.0});
    for (std::string kind : {"half_sine", "ramp"}) {
      c.push_back({"profile_feature",
                   fmt::format("one {} ({}) on the road: leading edge, height, length", kind,
                               kind == "ramp" ? "a settlement: the height is kept after it" : "a bump"),
                   {{"position", "ft", 1 / 0.3048, x_lo, x_hi, onset},
                    {"height", "in", 1 / in, -3 * in, 3 * in, 0.5 * in},
                    {"length", "ft", 1 / 0.3048, 0.3, 6.0, 1.0}},
                   [=](const std::vector<double>& x) {
                     ModelOverlay o;
                     for (const auto& [p, n] : targets) {
                       const std::string key = fmt::format("experiment.profile[{}].feature[{}]", p, n);
                       o.Set(key + ".kind", kind, origin);
                       o.Set(key + ".path", "both", origin);
                       o.Set(key + ".position", fmt::format("{:.8g} m", x[0]), origin);
                       o.Set(key + ".height", fmt::format("{:.8g} m", x[1]), origin);
                       o.Set(key + ".length", fmt::format("{:.8g} m", x[2]), origin);
                     }
                     return o;
                   },
                   scan});
    }
  }
  return c;
}

void CheckCandidateNames(const std::vector<std::string>& asked, const std::vector<CandidateEffect>& candidates) {
  std::vector<std::string> names = {"none"};
  for (const auto& c : candidates)
    if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
  for (const auto& a : asked)
    if (std::find(names.begin(), names.end(), a) == names.end())
      throw InputError(fmt::format("--candidates: \"{}\" is not a candidate of this diagnosis; the "
                                   "candidates are: {}", a, fmt::join(names, ", ")));
}

}  // namespace vbi

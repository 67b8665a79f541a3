#include "vbi/study/experiment.hpp"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <set>

#include <fnmatch.h>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/estimates.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/names.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

const std::vector<std::string> kCouplings = {"coupled", "one-way", "forces-only"};
const std::vector<std::string> kMetrics = {"peak_wheel_force_ratio", "peak_deflection_in",
                                           "first_frequency_hz", "peak_force_change_pct",
                                           "peak_axle_frame_in", "peak_deck_force_ratio"};

ExperimentSpec Read(const ConfigDocument& doc) {
  ConfigTable root = doc.Root();
  ExperimentSpec e;
  e.file = doc.path();
  if (root.IntegerOr("schema", 1) != 1) root.Error("schema", "only schema = 1 is known");
  if (root.String("kind") != "experiment") root.Error("kind", "must be \"experiment\"");
  e.name = root.String("name");
  if (root.Has("name")) CheckName(root, "name", e.name);
  e.description = root.StringOr("description", "");
  ReadEstimates(root);  // [[estimate]]: checked here, listed by the report
  if (root.Has("bridge")) e.bridge_file = root.Path("bridge");
  // Traffic: several vehicles in every run (lanes side by side, convoys one behind another).
  const std::vector<ConfigTable> traffic = root.Tables("traffic");
  for (std::size_t k = 0; k < traffic.size(); ++k) {
    const ConfigTable& t = traffic[k];
    TrafficSpec v;
    v.name = t.StringOr("name", fmt::format("T{}", k + 1));
    if (t.Has("name")) CheckName(t, "name", v.name);
    for (const TrafficSpec& o : e.traffic)
      if (o.name == v.name) t.Error("name", "another [[traffic]] entry has this name");
    v.vehicle = t.Path("vehicle");
    v.lane_offset = t.QuantityOr("lane_offset", dim::kLength, 0.0);
    if (t.Has("load_fraction")) {
      v.load_fraction = t.Quantity("load_fraction", dim::kNone, Check::kPositive);
      if (v.load_fraction > 1.0) t.Error("load_fraction", "must be <= 100 % (share of each wheel force)");
    }
    if (t.Has("position") && t.Has("gap")) t.Error("gap", "give either position or gap, not both");
    if (k == 0 && t.Has("gap")) t.Error("gap", "the first [[traffic]] entry leads: it has no vehicle ahead");
    if (t.Has("gap")) v.gap = t.Quantity("gap", dim::kLength, Check::kNonNegative);
    else v.position = t.QuantityOr("position", dim::kLength, 0.0, Check::kNonNegative);
    if (k == 0 && v.position != 0.0)
      t.Error("position", "the first [[traffic]] entry is the reference (position 0): put the others behind it");
    e.traffic.push_back(v);
  }
  if (!e.traffic.empty() && !root.Has("vehicle")) e.vehicle_file = e.traffic.front().vehicle;
  else e.vehicle_file = root.Path("vehicle");

  ConfigTable route = root.Table("route");
  if (e.has_bridge()) {
    e.approach_length = route.Quantity("approach_length", dim::kLength, Check::kPositive);
  } else {
    e.route_length = route.Quantity("length", dim::kLength, Check::kPositive);
  }

  e.tyre_envelope = root.QuantityOr("tyre_envelope", dim::kLength, 0.0, Check::kNonNegative);

  if (auto st = root.OptionalTable("solver")) {
    SolverSpec& s = e.solver;
    s.integrator = st->Choice("integrator", {"newmark", "cvode"}, std::string("newmark"));
    std::string nm = st->Choice("newmark", {"average", "linear"}, std::string("average"));
    s.beta = nm == "linear" ? 1.0 / 6.0 : 0.25;
    s.time_step = st->QuantityOr("time_step", dim::kTime, s.time_step, Check::kPositive);
    s.free_vibration = st->QuantityOr("free_vibration", dim::kTime, s.free_vibration,
                                      Check::kNonNegative);
    s.bridge_form = st->Has("bridge_form") ? st->Choice("bridge_form", {"fe", "modal"}) : "";
    s.rtol = st->NumberOr("cvode_rtol", s.rtol);
    s.atol = st->QuantityOr("cvode_atol", dim::kLength, s.atol, Check::kPositive);
    s.output_every = static_cast<int>(st->IntegerOr("output_every", 1));
    if (s.output_every < 1) st->Error("output_every", "must be >= 1");
    if (!(s.rtol > 0 && s.rtol < 1e-2)) st->Error("cvode_rtol", "must be in (0, 1e-2)");
    s.steps_per_period = static_cast<int>(st->IntegerOr("steps_per_period", s.steps_per_period));
    if (s.steps_per_period < 0) st->Error("steps_per_period", "must be >= 0 (0 = no check)");
    s.max_steps = st->IntegerOr("max_steps", s.max_steps);
    if (s.max_steps < 1) st->Error("max_steps", "must be >= 1");
    s.max_history_mb = st->IntegerOr("max_history_mb", s.max_history_mb);
    if (s.max_history_mb < 1) st->Error("max_history_mb", "must be >= 1 (MiB)");
  }

  if (auto ot = root.OptionalTable("output")) {
    e.solver.write_time_series = ot->BoolOr("time_series", true);
    e.solver.write_plots = ot->BoolOr("plots", true);
  }
  e.output_units = DetectUnitSystem(doc);
  if (auto ot = root.OptionalTable("output"); ot && ot->Has("units"))
    e.output_units = ParseUnitSystem(ot->Choice("units", {"si", "us"})).value_or(e.output_units);
  if (auto rt = root.OptionalTable("report")) {
    e.report.runs = rt->StringArray("runs");
    e.report.plots = rt->Choice("plots", {"report", "all", "none"}, std::string("report"));
    e.report.png = rt->BoolOr("png", false);
  }
  e.profiles = ReadProfiles(root);
  std::set<std::string> profile_names;
  for (const auto& p : e.profiles) profile_names.insert(p.name);
  for (const auto& t : root.Tables("profile"))
    if (t.Has("name")) CheckName(t, "name", t.String("name"));

  // Runs, listed one by one and as sweeps (profiles × speeds × couplings).
  // Where each run was defined, for the message when two runs share a name.
  std::vector<std::string> origins;
  auto add_run = [&](const ConfigTable& t, const std::string& key, const std::string& profile,
                     double speed, const std::string& speed_text, const std::string& coupling, std::optional<std::string> name,
                     std::optional<std::string> integrator, const std::filesystem::path& vehicle,
                     double kt_factor) {
    if (!profile_names.count(profile))
      t.Error(key, fmt::format("names no [[profile]] (profile \"{}\")", profile));
    RunSpec r;
    r.profile = profile;
    r.speed = speed;
    r.speed_text = speed_text;
    r.coupling = ParseCoupling(coupling);
    r.integrator = integrator;
    r.vehicle = vehicle.empty() ? e.vehicle_file : vehicle;
    r.tyre_stiffness_factor = kt_factor;
    r.name = name ? *name : RunName(profile, speed_text, r.coupling);
    if (!name && !vehicle.empty()) r.name = vehicle.stem().string() + "_" + r.name;
    // A derived name is safe when its parts are (checked where they are read); this
    // catches the rest, e.g. a vehicle file stem with a space.
    if (const std::string p = NameProblem(r.name); !p.empty() && (name || NameProblem(profile).empty()))
      t.Error(name ? "name" : key, name ? p : fmt::format("run name \"{}\": {}", r.name, p));
    const std::string origin =
        fmt::format("{} (profile {}, speed \"{}\", {}{})", t.key_path(), profile, speed_text, coupling,
                    vehicle.empty() ? "" : ", vehicle " + vehicle.filename().string());
    for (std::size_t k = 0; k < e.runs.size(); ++k)
      if (e.runs[k].name == r.name)
        t.Error(key, fmt::format("run \"{}\" is defined twice: by {} and by {}; give one a name "
                                 "(run[].name) or write its speed differently",
                                 r.name, origins[k], origin));
    origins.push_back(origin);
    e.runs.push_back(r);
  };
  for (const auto& t : root.Tables("run")) {
    std::string profile = t.String("profile");
    double speed = t.Quantity("speed", dim::kVelocity, Check::kPositive);
    std::string coupling = t.Choice("coupling", kCouplings, std::string("coupled"));
    std::optional<std::string> name;
    if (t.Has("name")) name = t.String("name");
    std::optional<std::string> integ;
    if (t.Has("integrator")) integ = t.Choice("integrator", {"newmark", "cvode"});
    std::filesystem::path vehicle;
    if (t.Has("vehicle")) vehicle = t.Path("vehicle");
    if (t.Has("vehicle") && !e.traffic.empty())
      t.Error("vehicle", "the runs carry the [[traffic]] vehicles; a run cannot name its own");
    const double ktf = t.NumberOr("tyre_stiffness_factor", 1.0);
    if (!(ktf > 0)) t.Error("tyre_stiffness_factor", "must be > 0");
    const std::vector<std::string> typed = t.WrittenStrings("speed");
    if (std::isfinite(speed))
      add_run(t, "profile", profile, speed, typed.empty() ? "" : typed.front(), coupling, name, integ,
              vehicle, ktf);
  }
  for (const auto& t : root.Tables("sweep")) {
    std::vector<std::string> profiles = t.StringArray("profiles");
    std::vector<double> speeds = t.QuantityArray("speeds", dim::kVelocity, Check::kPositive);
    const std::vector<std::string> speed_texts = t.WrittenStrings("speeds");
    std::vector<std::string> couplings = t.StringArray("couplings");
    // Vehicles of the sweep (files relative to the experiment); default: the experiment's.
    std::vector<std::filesystem::path> vehicles = t.PathArray("vehicles");
    if (!vehicles.empty() && !e.traffic.empty())
      t.Error("vehicles", "the runs carry the [[traffic]] vehicles; a sweep cannot add its own");
    if (vehicles.empty()) vehicles.push_back({});
    // Tyre stiffness factor per speed (ch. 9: 4000 lbf/in up to 30 mph, 4500 at 60 mph):
    // pairs of speeds and factors, linear between, constant outside.
    std::vector<double> kt_speeds = t.QuantityArray("tyre_stiffness_speeds", dim::kVelocity, Check::kPositive);
    std::vector<double> kt_factors;
    for (double f : t.QuantityArray("tyre_stiffness_factors", dim::kNone, Check::kPositive)) kt_factors.push_back(f);
    if (kt_speeds.size() != kt_factors.size())
      t.Error("tyre_stiffness_factors", "needs one factor per tyre_stiffness_speeds entry");
    e.sweeps.push_back({kt_speeds, kt_factors});
    auto kt_at = [&](double v) {
      if (kt_speeds.empty() || kt_speeds.size() != kt_factors.size()) return 1.0;
      if (v <= kt_speeds.front()) return kt_factors.front();
      for (std::size_t k = 1; k < kt_speeds.size(); ++k)
        if (v <= kt_speeds[k])
          return kt_factors[k - 1] + (kt_factors[k] - kt_factors[k - 1]) * (v - kt_speeds[k - 1]) /
                                         (kt_speeds[k] - kt_speeds[k - 1]);
      return kt_factors.back();
    };
    if (couplings.empty()) couplings = {"coupled"};
    for (const auto& c : couplings)
      if (std::find(kCouplings.begin(), kCouplings.end(), c) == kCouplings.end())
        t.Error("couplings", fmt::format("\"{}\": must be coupled, one-way or forces-only", c));
    if (profiles.empty()) t.Error("profiles", "missing; expected a list of profile names");
    if (speeds.empty()) t.Error("speeds", "missing; expected a list of speeds, e.g. [\"30 mph\"]");
    for (const auto& veh : vehicles)
      for (const auto& p : profiles)
        for (std::size_t k = 0; k < speeds.size(); ++k)
          for (const auto& c : couplings)
            if (std::isfinite(speeds[k]) && k < speed_texts.size() &&
                std::find(kCouplings.begin(), kCouplings.end(), c) != kCouplings.end())
              add_run(t, "profiles", p, speeds[k], speed_texts[k], c, std::nullopt, std::nullopt, veh,
                      kt_at(speeds[k]));
  }
  // Only when none is written: a [[run]] with a bad speed or a sweep with an unknown
  // coupling has its own, located error, which is the root cause.
  if (e.runs.empty() && root.Tables("run").empty() && root.Tables("sweep").empty())
    root.Error("run", "an experiment needs at least one [[run]] or [[sweep]]");

  for (const auto& t : root.Tables("finding")) {
    FindingSpec f;
    f.text = t.String("text");
    f.source = t.StringOr("source", "");
    f.metric = t.Choice("metric", kMetrics);
    f.run = t.StringOr("run", "");
    f.versus = t.StringOr("versus", "");
    // The accepted range, plain numbers in the metric's unit (the metric's name carries it).
    f.min = t.NumberOr("min", NAN);
    f.max = t.NumberOr("max", NAN);
    if (std::isnan(f.min) || std::isnan(f.max) || f.min > f.max)
      t.Error("min", "a finding needs min <= max (plain numbers in the metric's unit)");
    e.findings.push_back(f);
  }
  // The studies' own keys (study_plugin.hpp), read after the generic ones.
  for (const auto& s : Studies())
    if (auto settings = s->Read(root, e)) e.studies.push_back({s.get(), std::move(settings)});
  return e;
}

void Validate(const ExperimentSpec& e, const ConfigDocument& doc) {
  ConfigTable root = doc.Root();
  for (std::size_t i = 0; i < e.findings.size(); ++i) {
    const auto& f = e.findings[i];
    ConfigTable t = root.Tables("finding")[i];
    if (f.metric != "first_frequency_hz" && !e.Run(f.run))
      t.Error("run", fmt::format("names no run of this experiment (runs: {})",
                                 [&] {
                                   std::string s;
                                   for (const auto& r : e.runs) s += (s.empty() ? "" : ", ") + r.name;
                                   return s;
                                 }()));
    if (f.metric == "peak_force_change_pct" && !e.Run(f.versus))
      t.Error("versus", "names no run of this experiment");
  }
  if (auto rt = root.OptionalTable("report"))
    for (const auto& p : e.report.runs) {
      bool any = false;
      for (const auto& r : e.runs) any = any || fnmatch(p.c_str(), r.name.c_str(), 0) == 0;
      if (!any)
        rt->Error("runs", fmt::format("\"{}\" names no run of this experiment (runs: {})", p, [&] {
                    std::string s;
                    for (const auto& r : e.runs) s += (s.empty() ? "" : ", ") + r.name;
                    return s;
                  }()));
    }
}

}  // namespace

const ProfileSpec& ExperimentSpec::Profile(const std::string& n) const {
  for (const auto& p : profiles)
    if (p.name == n) return p;
  throw InputError(fmt::format("{}: no profile \"{}\"", file.string(), n));
}

const RunSpec* ExperimentSpec::Run(const std::string& n) const {
  for (const auto& r : runs)
    if (r.name == n) return &r;
  return nullptr;
}

std::string SpeedNamePart(std::string_view text) {
  // Common speed units by their usual short names; any other expression spelt out.
  static const std::pair<std::string_view, std::string_view> kNamed[] = {
      {"km/h", "kmh"}, {"m/s", "mps"}, {"ft/s", "fps"}, {"mi/h", "mph"}, {"mph", "mph"}};
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::string_view word = text.substr(i, j - i);
    i = j;
    auto named = std::find_if(std::begin(kNamed), std::end(kNamed),
                              [&](const auto& n) { return n.first == word; });
    if (named != std::end(kNamed)) {
      out += named->second;
      continue;
    }
    for (char c : word) {
      if (c == '/') out += 'p';
      else if (c != '*' && c != '^') out += c;
    }
  }
  return out;
}

std::string RunName(const std::string& profile, std::string_view speed_text, Coupling c) {
  return fmt::format("{}_{}_{}", profile, SpeedNamePart(speed_text), ToString(c));
}

ExperimentSpec ReadExperiment(const ConfigDocument& doc) {
  ExperimentSpec e = Read(doc);
  doc.Finish();
  Validate(e, doc);
  doc.Finish();
  return e;
}

ExperimentSpec ParseExperiment(std::string_view text, const std::filesystem::path& name) {
  return ReadExperiment(ConfigDocument::Parse(text, name));
}

ExperimentSpec LoadExperimentFile(const std::filesystem::path& path) {
  return ReadExperiment(ConfigDocument::Load(path));
}

}  // namespace vbi

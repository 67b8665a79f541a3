#include "vbi/study/study.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "vbi/bridge/make_structure.hpp"
#include "vbi/bridge/rigid_ground.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/parallel.hpp"
#include "vbi/core/units.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/vehicle/vehicle_group.hpp"
#include "vbi/vehicle/vehicle_file.hpp"

namespace vbi {

std::vector<double> StructureFrequenciesHz(const Structure& s, int n) {
  std::vector<double> f = LowestFrequenciesHz(s, n);
  f.resize(std::min<std::size_t>(f.size(), static_cast<std::size_t>(std::max(0, n))));
  return f;
}

namespace {
// Reads a vehicle document as LoadVehicleFile does: the file's own errors first.
VehicleModel ReadVehicleDocument(const ConfigDocument& doc) {
  std::optional<VehicleModel> v;
  try {
    v.emplace(ReadVehicle(doc.Root()));
  } catch (const InputError& e) {
    doc.Finish();  // file errors first, they are the likely cause
    throw InputError(fmt::format("{}: {}", doc.path().string(), e.what()));
  }
  doc.Finish();
  return std::move(*v);
}

// Warnings are printed once per process (diagnose loads one study many times).
void WarnOnce(const std::string& text) {
  static std::mutex mu;
  static std::set<std::string> said;
  std::lock_guard<std::mutex> lock(mu);
  if (said.insert(text).second) fmt::print(std::cerr, "warning: {}\n", text);
}

// Checks before a run (docs/architecture.md, "Checks before a run"): the time step resolves
// what it must, and the runs fit in time and memory. Problems are errors located at the
// solver key (or its --dt/--set origin); a step between the recommended and the required
// resolution is a warning with the reason.
void CheckSteps(const StudyModel& m, const ConfigDocument& doc,
                const std::vector<double>& bridge_hz_all) {
  const ExperimentSpec& e = m.experiment;
  const SolverSpec& s = e.solver;
  const ConfigTable root = doc.Root();
  const std::optional<ConfigTable> st = root.OptionalTable("solver");
  std::vector<std::string> errors;
  // Refuses (at `key` of [solver], or naming the default) or warns.
  auto problem = [&](bool refuse, const std::string& key, const std::string& text) {
    if (!refuse) {
      WarnOnce(fmt::format("{}: {}", e.file.string(), text));
    } else if (st && st->Has(key)) {
      st->Error(key, text);
    } else {
      errors.push_back(fmt::format("{}: solver.{} (default): {}", e.file.string(), key, text));
    }
  };
  auto ms = [](double t) { return fmt::format("{:.4g} ms", t * 1e3); };

  const int per = s.steps_per_period;
  const double record_dt = s.time_step * s.output_every;
  // The shortest period a run must resolve, with its name.
  struct Period {
    double T = INFINITY;
    std::string what;
  };
  auto shorter = [](Period& p, double T, std::string what) {
    if (T < p.T) p = {T, std::move(what)};
  };
  // Bridge: the modes the model uses (the modal form's; the FE form: the file's modes/cutoff).
  Period bridge_all, bridge_first;
  if (!bridge_hz_all.empty()) {
    std::size_t n = bridge_hz_all.size();
    if (m.bridge_spec.form != "modal" || m.bridge->ndof() > static_cast<int>(m.bridge_spec.n_modes)) {
      if (m.bridge_spec.cutoff_hz > 0) {
        n = 0;
        while (n < bridge_hz_all.size() && bridge_hz_all[n] < m.bridge_spec.cutoff_hz) ++n;
      } else {
        n = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, m.bridge_spec.n_modes)));
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      if (bridge_hz_all[k] > 0)
        shorter(bridge_all, 1 / bridge_hz_all[k], fmt::format("period of bridge mode {} ({:.4g} Hz)", k + 1, bridge_hz_all[k]));
    if (bridge_hz_all[0] > 0) shorter(bridge_first, 1 / bridge_hz_all[0], fmt::format("period of bridge mode 1 ({:.4g} Hz)", bridge_hz_all[0]));
  }
  Period vehicle;
  for (const auto& [key, v] : m.vehicles) {
    const Eigen::VectorXd f = v->NaturalFrequenciesHz();
    for (int i = 0; i < f.size(); ++i)
      if (f(i) > 0)
        shorter(vehicle, 1 / f(i), fmt::format("period of vehicle {} mode {} ({:.4g} Hz on rigid ground)", v->name(), i + 1, f(i)));
  }
  // The shortest time a tyre takes to cross a profile feature of finite length (boards,
  // sines, ramps; the tyre envelope added as the enveloping spreads it), over the runs.
  Period feature;
  const OutputUnits u(e.output_units);  // of the messages
  std::map<std::string, std::pair<double, std::string>> shortest;  // profile -> length, what
  for (const auto& p : e.profiles)
    for (const auto& f : p.features)
      if ((f.kind == "board" || f.kind == "half_sine" || f.kind == "full_sine" || f.kind == "ramp") &&
          f.length > 0) {
        const double L = f.length + e.tyre_envelope;
        auto it = shortest.find(p.name);
        if (it == shortest.end() || L < it->second.first)
          shortest[p.name] = {L, fmt::format("{} {:.4g} {} long", f.kind, u.FromSi(OutQty::kDisplacement, f.length),
                                              u.Symbol(OutQty::kDisplacement))};
      }

  double history_bytes = 0;
  std::string worst_steps;
  double worst_n = 0;
  for (const auto& r : e.runs) {
    const bool cvode = r.integrator.value_or(s.integrator) == "cvode";
    const Crossing c = MakeCrossing(m, r);
    if (auto it = shortest.find(r.profile); it != shortest.end())
      shorter(feature, it->second.first / r.speed,
              fmt::format("crossing of the shortest feature of profile {} ({}) by a tyre at {:.4g} {} (run {})",
                          r.profile, it->second.second, u.FromSi(OutQty::kSpeed, r.speed),
                          u.Symbol(OutQty::kSpeed), r.name));
    // Size: steps (Newmark) or output points (CVODE), and the recorded history.
    const double n = c.duration / (cvode ? record_dt : s.time_step);
    if (!(n <= worst_n)) {
      worst_n = n;
      worst_steps = r.name;
    }
    const double rows = c.duration / record_dt + 2;
    history_bytes += rows * CrossingRecorder(c).Take().ncols() * sizeof(double);
    // A crossing that takes fewer steps than a period check needs is no crossing.
    const double t_exit = c.duration - s.free_vibration;
    if (per > 0 && !(t_exit >= per * s.time_step))
      problem(true, "time_step",
              fmt::format("run {}: the vehicle crosses in {} at {:.4g} {}, fewer than {} steps of {}: "
                          "check the speed, or use a smaller step",
                          r.name, ms(t_exit), u.FromSi(OutQty::kSpeed, r.speed), u.Symbol(OutQty::kSpeed), per,
                          ms(s.time_step)));
  }
  if (!(worst_n <= static_cast<double>(s.max_steps)))
    problem(true, "time_step",
            fmt::format("run {} needs {:.3g} steps (its duration / the step), more than the limit "
                        "[solver] max_steps = {}: use a larger step, a shorter free_vibration or a "
                        "higher speed, or raise max_steps",
                        worst_steps, worst_n, s.max_steps));
  if (!(history_bytes <= static_cast<double>(s.max_history_mb) * 1024 * 1024))
    problem(true, "time_step",
            fmt::format("the {} runs would record {:.3g} MiB of time history, more than the limit "
                        "[solver] max_history_mb = {}: record less often (output_every), run fewer "
                        "runs at once (--run), or raise max_history_mb",
                        e.runs.size(), history_bytes / (1024.0 * 1024.0), s.max_history_mb));

  // Resolution: at least `per` steps per shortest period (a warning below), at least per/2
  // (refused below). Average-acceleration Newmark lengthens a period by about
  // (pi^2/12)(dt/T)^2: 0.8 % at T/10, 3.3 % at T/5; a tyre crossing a feature in fewer steps
  // misses its peak force.
  auto resolve = [&](double h, const char* what, const char* key, const Period& p) {
    if (per <= 0 || !std::isfinite(p.T)) return;
    const double steps = p.T / h;
    if (steps >= per) return;
    const bool refuse = steps < per / 2.0;
    // The remedy: the step (or, for the record, output_every) that gives `per` steps.
    const std::string remedy =
        std::string(key) == "output_every"
            ? fmt::format("output_every <= {:.0f}", std::max(1.0, std::floor(p.T / per / s.time_step)))
            : fmt::format("{} <= {}", key, ms(p.T / per));
    problem(refuse, key,
            fmt::format("{} {} gives {:.3g} steps per {} ({}); {} [solver] steps_per_period = {}, "
                        "refused below {:g}): use {}",
                        what, ms(h), steps, p.what, ms(p.T),
                        refuse ? "too coarse to trust (rule: at least" : "fewer than recommended (rule:",
                        per, per / 2.0, remedy));
  };
  bool any_newmark = false, any_cvode = false;
  for (const auto& r : e.runs) (r.integrator.value_or(s.integrator) == "cvode" ? any_cvode : any_newmark) = true;
  if (any_newmark) {
    Period p = vehicle;
    shorter(p, bridge_all.T, bridge_all.what);
    resolve(s.time_step, "the Newmark step", "time_step", p);
    resolve(s.time_step, "the Newmark step", "time_step", feature);
  }
  // The record (Newmark's every output_every-th step, CVODE's output interval) must resolve
  // what the outputs report: the vehicle's periods (tyre forces), the bridge's first mode
  // (deflections) and the feature crossings. CVODE itself resolves the rest to its tolerances.
  Period rec = vehicle;
  shorter(rec, bridge_first.T, bridge_first.what);
  if (any_cvode || s.output_every > 1) {
    const char* key = s.output_every > 1 ? "output_every" : "time_step";
    resolve(record_dt, "the output interval (time_step x output_every)", key, rec);
    resolve(record_dt, "the output interval (time_step x output_every)", key, feature);
  }
  doc.Finish();
  if (!errors.empty()) throw InputError(fmt::format("{}", fmt::join(errors, "\n")));
}
}  // namespace

StudyModel LoadStudy(const std::filesystem::path& file, const StudyOverrides& o,
                     const ModelOverlay& overlay) {
  StudyModel m;
  // The solver overrides are overlay entries too: validated as file values, and recorded.
  m.overlay = overlay;
  if (o.bridge_form) m.overlay.Set("experiment.solver.bridge_form", TomlQuote(*o.bridge_form), "--bridge-form");
  if (o.integrator) m.overlay.Set("experiment.solver.integrator", TomlQuote(*o.integrator), "--integrator");
  if (o.time_step) m.overlay.Set("experiment.solver.time_step", fmt::format("{} s", *o.time_step), "--dt");

  ConfigDocument exp_doc = ConfigDocument::Load(file, m.overlay.EntriesFor("experiment"));
  m.experiment = ReadExperiment(exp_doc);
  m.documents.push_back({"experiment", exp_doc});
  ExperimentSpec& e = m.experiment;
  const std::vector<RunSpec> all_runs = e.runs;
  if (!o.only_runs.empty()) {
    // Each --run is a name or a glob ('N_*', 'K_?0mph_*'); the runs in the order asked, once.
    std::vector<RunSpec> keep;
    auto add = [&](const RunSpec& r) {
      for (const auto& k : keep)
        if (k.name == r.name) return;
      keep.push_back(r);
    };
    for (const auto& pattern : o.only_runs) {
      const bool glob = pattern.find_first_of("*?[") != std::string::npos;
      std::size_t matched = 0;
      for (const auto& r : e.runs)
        if (glob ? ::fnmatch(pattern.c_str(), r.name.c_str(), 0) == 0 : r.name == pattern) {
          add(r);
          ++matched;
        }
      if (matched == 0) {
        std::vector<std::string> names;
        for (const auto& r : e.runs) names.push_back(r.name);
        throw InputError(fmt::format("{}: --run {}: {}; the runs are: {}", file.string(), pattern,
                                     glob ? "matches no run" : "no such run", fmt::join(names, ", ")));
      }
    }
    e.runs = keep;
  }
  if (e.has_bridge()) {
    ConfigDocument doc = ConfigDocument::Load(e.bridge_file, m.overlay.EntriesFor("bridge"));
    m.bridge_spec = ReadBridge(doc.Root());
    doc.Finish();
    m.documents.push_back({"bridge", doc});
    std::optional<std::string> form;
    if (!e.solver.bridge_form.empty()) form = e.solver.bridge_form;
    m.bridge = MakeStructure(m.bridge_spec, form);
    m.responses = m.bridge->Responses(ResponseSectionsOf(m.bridge_spec));  // null for a structure without section forces
    std::vector<double> gauge_stations;
    for (const auto& g : m.bridge_spec.gauges) gauge_stations.push_back(g.station);
    m.gauge_influence = std::make_unique<GaugeInfluence>(*m.bridge, gauge_stations);
  } else {
    m.bridge_spec.name = "none";
    m.bridge = std::make_unique<RigidGround>();
    for (const OverlayEntry& x : m.overlay.EntriesFor("bridge"))
      throw InputError(fmt::format("{}: {} has no bridge", x.Describe(), file.string()));
  }
  // Each vehicle file once (the default one first), the overlay applied.
  std::map<std::string, VehicleModel> read;
  auto vehicle = [&](const std::filesystem::path& p) -> const VehicleModel& {
    auto it = read.find(p.string());
    if (it != read.end()) return it->second;
    ConfigDocument doc = ConfigDocument::Load(p, m.overlay.EntriesFor("vehicle", p.stem().string()));
    VehicleModel v = ReadVehicleDocument(doc);
    m.documents.push_back({"vehicle", doc});
    return read.emplace(p.string(), std::move(v)).first->second;
  };
  m.vehicle = std::make_unique<VehicleModel>(vehicle(e.vehicle_file));
  // Every vehicle file of the experiment is read (and recorded), also those of runs --run leaves out.
  for (const auto& r : all_runs) vehicle(r.vehicle);
  if (!e.traffic.empty()) {
    // [[traffic]]: every run carries the group of its vehicles (vehicle/vehicle_group.hpp).
    std::vector<PlacedVehicle> members;
    std::vector<std::string> names;
    double previous_end = 0;  // the previous entry's last axle, behind the reference [m]
    for (std::size_t k = 0; k < e.traffic.size(); ++k) {
      const TrafficSpec& t = e.traffic[k];
      const VehicleModel& v = vehicle(t.vehicle);
      const double behind = std::isnan(t.position) ? previous_end + t.gap : t.position;
      for (std::size_t j = 0; j < members.size(); ++j)  // one lane: no two vehicles on one spot
        if (std::abs(members[j].offset - t.lane_offset) < 1e-9 &&
            behind <= members[j].behind + AxleSpread(*members[j].vehicle) &&
            members[j].behind <= behind + AxleSpread(v))
          throw InputError(fmt::format(
              "{}: traffic[{}] ({}): its axles ({:.2f} to {:.2f} m behind the lead) overlap those of "
              "traffic[{}] ({}) in the same lane (lane_offset {:.2f} m); put it behind with position or "
              "gap, or in another lane",
              file.string(), k, t.name, behind, behind + AxleSpread(v), j, e.traffic[j].name,
              members[j].behind, t.lane_offset));
      members.push_back({&v, t.name + "_", behind, t.lane_offset});
      names.push_back(t.name + ":" + v.name());
      previous_end = behind + AxleSpread(v);
      const double alpha = std::isnan(t.load_fraction) ? m.bridge_spec.girder_load_fraction : t.load_fraction;
      m.tyre_load_fraction.insert(m.tyre_load_fraction.end(), static_cast<std::size_t>(v.ntyres()), alpha);
    }
    m.vehicle = std::make_unique<VehicleModel>(GroupVehicles(members, fmt::format("{}", fmt::join(names, "+"))));
    for (const auto& r : e.runs)
      m.vehicles.try_emplace(std::make_pair(r.vehicle.string(), r.tyre_stiffness_factor),
                             std::make_unique<VehicleModel>(m.vehicle->WithTyreStiffnessFactor(r.tyre_stiffness_factor)));
  }
  for (const auto& r : e.runs) {
    const auto key = std::make_pair(r.vehicle.string(), r.tyre_stiffness_factor);
    if (m.vehicles.count(key)) continue;
    m.vehicles.emplace(key, std::make_unique<VehicleModel>(
                                vehicle(r.vehicle).WithTyreStiffnessFactor(r.tyre_stiffness_factor)));
  }
  // A vehicle:<stem> entry must name a vehicle file the experiment loads.
  std::vector<std::string> stems;
  for (const auto& d : m.documents)
    if (d.kind == "vehicle") stems.push_back("vehicle:" + d.doc.path().stem().string());
  for (const OverlayEntry& x : m.overlay.entries())
    if (x.target.starts_with("vehicle:") &&
        std::find(stems.begin(), stems.end(), x.target) == stems.end())
      throw InputError(fmt::format("{}: {} loads no vehicle file \"{}.toml\" (it loads: {})",
                                   x.Describe(), file.string(), x.target.substr(8),
                                   fmt::join(stems, ", ")));
  for (const auto& p : e.profiles)
    m.paths.emplace(p.name, std::make_pair(RoadProfile(p, "left", e.tyre_envelope),
                                           RoadProfile(p, "right", e.tyre_envelope)));
  // Measured and generated profiles cover the route, from the first axle's start to the deck's
  // (or the route's) end; beyond it they hold their end values.
  if (e.has_bridge())
    CheckProfilesCoverRoute(e.profiles, 0.0, e.approach_length + m.bridge->length(),
                            fmt::format("route.approach_length {:.3f} m + deck {:.3f} m",
                                        e.approach_length, m.bridge->length()));
  else
    CheckProfilesCoverRoute(e.profiles, 0.0, e.route_length,
                            fmt::format("route.length = {:.3f} m", e.route_length));
  // Boards, steps, ramps and sines where the tyres roll (one no tyre reaches is an error) and
  // of plausible size (warnings).
  {
    std::vector<RolledStretch> rolled;
    for (const auto& r : e.runs) {
      const auto [begin, end] = MakeCrossing(m, r).RolledStations();
      rolled.push_back({r.profile, r.name, begin, end});
    }
    const std::string route = fmt::format(
        "the first axle starts at station 0; {}; then {:g} s of free vibration",
        e.has_bridge() ? fmt::format("the deck is {:.3f} to {:.3f} m", e.approach_length,
                                     e.approach_length + m.bridge->length())
                       : fmt::format("route.length = {:.3f} m", e.route_length),
        e.solver.free_vibration);
    for (const std::string& w : CheckFeaturesOnRoad(e.profiles, rolled, route)) WarnOnce(w);
    for (const std::string& w : ImplausibleFeatures(e.profiles)) WarnOnce(w);
  }
  std::vector<double> all_hz;
  if (m.bridge->ndof() > 0) {
    // The modes the checks need (all of a small model; of a large one, sparsely, the lowest
    // six, the file's modes and those below its cutoff).
    all_hz = LowestFrequenciesHz(*m.bridge, std::max(6, m.bridge_spec.n_modes), m.bridge_spec.cutoff_hz);
    m.bridge_frequencies_hz.assign(all_hz.begin(), all_hz.begin() + std::min<std::ptrdiff_t>(6, std::ssize(all_hz)));
  }
  CheckSteps(m, exp_doc, all_hz);
  return m;
}

const VehicleModel& StudyModel::VehicleOf(const RunSpec& r) const {
  return *vehicles.at(std::make_pair(r.vehicle.string(), r.tyre_stiffness_factor));
}

bool StudyModel::single_vehicle() const {
  for (const auto& r : experiment.runs)
    if (r.vehicle != experiment.vehicle_file || r.tyre_stiffness_factor != 1.0) return false;
  return true;
}

Crossing MakeCrossing(const StudyModel& m, const RunSpec& r) {
  Crossing c;
  c.vehicle = &m.VehicleOf(r);
  c.bridge = m.bridge.get();
  const auto& paths = m.paths.at(r.profile);
  c.left = &paths.first;
  c.right = &paths.second;
  c.speed = r.speed;
  c.front_start = 0.0;
  c.bridge_start = m.experiment.approach_length;
  double x_last = 0;
  for (const auto& t : c.vehicle->tyres()) x_last = std::max(x_last, t.point.x);
  // Until the last axle leaves the deck (or, without a bridge, passes the route's end).
  const double end = m.experiment.has_bridge() ? c.bridge_start + c.bridge->length()
                                               : m.experiment.route_length;
  const double t_exit = (end + x_last - c.front_start) / r.speed;
  c.duration = t_exit + m.experiment.solver.free_vibration;
  c.load_fraction = m.bridge_spec.girder_load_fraction;
  c.tyre_load_fraction = m.tyre_load_fraction;
  c.coupling = r.coupling;
  for (const auto& g : m.bridge_spec.gauges) {
    c.gauge_names.push_back(g.name);
    c.gauge_stations.push_back(g.station);
    c.gauge_instruments.push_back(g.instrument);
  }
  c.responses = m.responses.get();
  return c;
}

namespace {
RunOutcome Simulate(const StudyModel& m, const RunSpec& r, bool record, bool metrics) {
  RunOutcome out;
  out.spec = r;
  Crossing c = MakeCrossing(m, r);
  if (!metrics) c.responses = nullptr;  // no moment/shear/reaction channels to record
  const SolverSpec& s = m.experiment.solver;
  const std::string integrator = r.integrator.value_or(s.integrator);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (integrator == "cvode") {
      CvodeCrossingOptions o;
      o.output_dt = s.time_step * s.output_every;
      o.rtol = s.rtol;
      o.atol = s.atol;
      out.history = RunCvode(c, o, &out.summary);
    } else {
      NewmarkOptions o;
      o.dt = s.time_step;
      o.beta = s.beta;
      o.gamma = s.gamma;
      o.output_every = s.output_every;
      o.record = record;
      try {
        out.history = RunNewmark(c, o, &out.summary);
      } catch (const InputError& e) {  // a step or set-up the run refuses: say which file and key
        throw InputError(fmt::format("{}: run {}: solver.time_step = {:.3g} ms: {}",
                                     m.experiment.file.string(), r.name, s.time_step * 1e3, e.what()));
      }
    }
  } catch (const SolverError& e) {  // the run failed: say which run of which experiment
    throw SolverError(fmt::format("{}: run {} ({}): {}", m.experiment.file.string(), r.name,
                                  integrator, e.what()));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.history_end = out.history.end_time();
  if (record && metrics) {
    out.metrics = ComputeRunMetrics(c, out.history, m.gauge_influence.get());
    if (c.responses) out.responses = ComputeResponseMetrics(c, out.history);
    for (const StudyUse& su : m.experiment.studies)
      if (auto seen = su.study->ObserveRun(m, *su.settings, c, out.history))
        out.study_results[std::string(su.study->name())] = std::move(seen);
  }
  return out;
}
}  // namespace

RunOutcome RunOne(const StudyModel& m, const RunSpec& r, bool record) {
  return Simulate(m, r, record, true);
}

RunOutcome RunHistory(const StudyModel& m, const RunSpec& r) { return Simulate(m, r, true, false); }

std::vector<RunOutcome> RunStudy(const StudyModel& m, int threads,
                                 const std::function<void(int, int, const RunOutcome&)>& progress,
                                 const std::function<void(RunOutcome&)>& finish) {
  const int n = static_cast<int>(m.experiment.runs.size());
  std::vector<RunOutcome> out(static_cast<std::size_t>(n));
  int done = 0;
  std::mutex mu;
  ParallelFor(n, threads, [&](int i) {
    RunOutcome r = RunOne(m, m.experiment.runs[static_cast<std::size_t>(i)]);
    if (finish) finish(r);
    std::lock_guard<std::mutex> lock(mu);
    out[static_cast<std::size_t>(i)] = std::move(r);
    ++done;
    if (progress) progress(done, n, out[static_cast<std::size_t>(i)]);
  });
  return out;
}

}  // namespace vbi

// main.cpp — the vbi command line.
//   vbi run EXPERIMENT.toml [--out DIR] [--force] [--run NAME]... [--bridge-form fe|modal]
//                           [--integrator newmark|cvode] [--dt "0.5 ms"] [--threads N]
//                           [--overlay OVERLAY.toml]... [--set KEY=VALUE]...
//   vbi run OVERLAY.toml ...          the experiment the overlay file names, with it applied
//   vbi modes BRIDGE.toml [--modes N] [--out DIR] [--force]
//   vbi influence BRIDGE.toml [--out DIR] [--per-element N]   influence lines at every section
//   vbi vehicle VEHICLE.toml          the assembled vehicle: masses, static loads, frequencies
//   vbi check FILE.toml... [--overlay F]... [--set K=V]...   reads and validates data files
//                                     (an overlay file against its experiment), every problem
//   vbi bench EXPERIMENT.toml --run NAME [--repeat N]   solve-only timing of one crossing
//                                     (an OVERLAY.toml: the experiment it names, with it)
// Exit codes: 0 ok, 2 bad input, 3 solver failure, 4 internal error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/core/units.hpp"
#include "vbi/diagnose/diagnose.hpp"
#include "vbi/diagnose/synthetic.hpp"
#include "vbi/observe/modes_output.hpp"
#include "vbi/report/study_output.hpp"
#include "vbi/study/experiment.hpp"
#include "vbi/study/key_tables.hpp"
#include "vbi/study/study.hpp"
#include "vbi/studies/study_commands.hpp"
#include "vbi/vehicle/vehicle_file.hpp"
#include "vbi/commandline/option_checks.hpp"
#include "influence_command.hpp"
#include "profile_command.hpp"

namespace fs = std::filesystem;
using namespace vbi;

namespace {

double ParseTimeOption(const std::string& text) {
  Quantity q;
  try {
    q = ParseQuantity(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--dt \"{}\": {}; expected a time, e.g. \"0.5 ms\"", text, e.what()));
  }
  if (!(q.dim == dim::kTime) || !(q.si > 0))
    throw InputError(fmt::format("--dt \"{}\": expected a positive time, e.g. \"0.5 ms\"", text));
  return q.si;
}

// An error message as printed: every line at most 1000 characters (a value of any size may
// be quoted in it; CsvProblems and the option validators cut theirs already).
std::string Printed(std::string_view message) {
  std::string out;
  for (std::size_t b = 0; b <= message.size();) {
    std::size_t e = message.find('\n', b);
    if (e == std::string_view::npos) e = message.size();
    out += CutForMessage(message.substr(b, e - b), 1000);
    if (e < message.size()) out += '\n';
    b = e + 1;
  }
  return out;
}

// A file named on the command line: exists and is a file (the project's message, exit 2).
void RequireFile(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(fmt::format("{}: file does not exist", file));
  if (fs::is_directory(file, ec))
    throw InputError(fmt::format("{}: is a folder, not a file (give a .toml file in it)", file));
}

// `--out ""` is a mistake, not a request for the default folder.
void RequireNonEmptyOut(const CLI::Option* out, const std::string& out_dir) {
  if (out->count() > 0 && out_dir.empty())
    throw InputError("--out \"\": an empty output folder; give a folder, or leave out --out "
                     "for the default");
}

// The `kind` of a data file ("experiment", "overlay", ...; "" when absent).
std::string KindOf(const std::string& file) {
  return ConfigDocument::Load(file).Root().StringOr("kind", "");
}

// The overlay of the command line: --overlay files in order, then --unset and --set entries
// (later win; removals are applied before values, core/overlay.hpp).
ModelOverlay CommandLineOverlay(const std::vector<std::string>& overlay_files,
                                const std::vector<std::string>& sets, const std::vector<std::string>& unsets) {
  ModelOverlay o;
  for (const auto& f : overlay_files) o.Merge(ReadOverlayFile(f));
  for (const auto& k : unsets) o.Unset(k, "--unset");
  for (const auto& s : sets) SetFromCommandLine(o, s);
  return o;
}

// An --overlay file's `experiment = "..."` must name the experiment the command runs: an
// overlay written for another experiment (or naming a bridge file) is refused, not ignored.
void RequireOverlaysOf(const fs::path& experiment, const std::vector<std::string>& overlay_files) {
  for (const auto& f : overlay_files) {
    const fs::path named = ReadOverlayFile(f).experiment();
    if (named.empty()) continue;
    std::error_code ec;
    if (fs::equivalent(named, experiment, ec)) continue;
    throw InputError(fmt::format("--overlay {}: its experiment = \"{}\" is not the experiment this "
                                 "command runs ({}): run `vbi run {}` for its own experiment, or remove "
                                 "its experiment line to apply it to others",
                                 f, named.string(), experiment.string(), f));
  }
}

// `file` is an experiment, or an overlay file naming one: the experiment to load and the
// overlay to apply (the file's, then the command line's).
std::pair<fs::path, ModelOverlay> ExperimentAndOverlay(const std::string& file, const ModelOverlay& command_line,
                                                       const std::vector<std::string>& overlay_files) {
  if (KindOf(file) != "overlay") {
    RequireOverlaysOf(file, overlay_files);
    return {file, command_line};
  }
  ModelOverlay o = ReadOverlayFile(file);
  if (o.experiment().empty())
    throw InputError(fmt::format("{}: an overlay file to run needs experiment = \"<file>\" "
                                 "(or: vbi run EXPERIMENT.toml --overlay {})", file, file));
  fs::path experiment = o.experiment();
  RequireOverlaysOf(experiment, overlay_files);
  o.Merge(command_line);
  return {experiment, o};
}

// The data an experiment compares with is read and checked before any run (vbi check, and
// vbi run before it spends the runs): a corrupt data file is an input error of the model.
void CheckComparisonData(const StudyModel& m) {
  for (const StudyUse& su : m.experiment.studies) su.study->Check(m, *su.settings);
}

int CmdRun(const fs::path& file, const ModelOverlay& overlay, std::string out_dir, bool force,
           const StudyOverrides& o, int threads, bool quiet) {
  const auto t0 = std::chrono::steady_clock::now();
  StudyModel m = LoadStudy(file, o, overlay);
  CheckComparisonData(m);
  if (out_dir.empty()) out_dir = (fs::path("out") / m.experiment.name).string();
  OutputDir out(out_dir, force);  // fails early if it exists
  const int n = static_cast<int>(m.experiment.runs.size());
  fmt::print(std::cerr, "{}: {} run{} on {} ({}), vehicle {}\n", m.experiment.name, n,
             n == 1 ? "" : "s", m.bridge_spec.name, m.bridge->Describe(), m.vehicle->name());
  const OutputUnits u(m.experiment.output_units);
  auto progress = [&](int done, int total, const RunOutcome& r) {
    if (!quiet)
      fmt::print(std::cerr, "  [{:>3}/{}] {:<28} peak force/static {:.3f}  peak deflection {:.4f} {}  ({:.2f} s)\n",
                 done, total, r.spec.name, r.metrics.peak_wheel_force_ratio,
                 u.FromSi(OutQty::kDisplacement, r.metrics.peak_deflection), u.Symbol(OutQty::kDisplacement),
                 r.wall_seconds);
  };
  // Each run's time series is written as it ends and its history dropped unless the report
  // reads it (a long sweep holds only the runs in progress and the shown ones).
  const RunFinisher finish(m, out);
  std::vector<RunOutcome> runs = RunStudy(m, threads, progress, [&](RunOutcome& r) { finish(r); });
  WriteStudy(m, runs, out, std::cerr);
  out.Commit();
  int inside = 0, checked = 0;
  for (const auto& f : m.experiment.findings) {
    const double v = FindingValue(m, runs, f);
    if (std::isnan(v)) {  // its run was not simulated (--run)
      fmt::print("{:<4} {:<70} (its run was not simulated)\n", "--", f.text);
      continue;
    }
    const bool ok = v >= f.min && v <= f.max;
    inside += ok;
    ++checked;
    fmt::print("{:<4} {:<70} model {:>8.4g}  range [{:g}, {:g}]\n", ok ? "ok" : "OUT", f.text, v,
               f.min, f.max);
  }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (checked > 0)
    fmt::print("{}/{} findings inside their range; ", inside, checked);
  fmt::print("wrote {} ({:.1f} s)\n", (fs::path(out_dir) / "report.md").string(), dt);
  return 0;
}

// A query: without --out it replaces its own previous answer (out/modes_<bridge>, a vbi
// output), so `vbi modes B.toml` answers every time; an explicit --out keeps the --force rule.
int CmdModes(const std::string& file, std::string out_dir, bool force, int n_modes, const std::string& units) {
  BridgeSpec spec = LoadBridgeFile(file);
  const UnitSystem system = ParseUnitSystem(units).value_or(DetectUnitSystem(ConfigDocument::Load(file)));
  if (out_dir.empty()) {
    out_dir = (fs::path("out") / ("modes_" + fs::path(file).stem().string())).string();
    force = true;
  }
  OutputDir out(out_dir, force);
  WriteModes(spec, n_modes, out, std::cout, system);
  out.Commit();
  fmt::print("wrote {}\n", out_dir);
  return 0;
}

// `vbi vehicle`: the assembled vehicle in one unit system (`--units`, default the file's).
int CmdVehicle(const std::string& file, const std::string& units) {
  VehicleModel v = LoadVehicleFile(file);
  const OutputUnits u(ParseUnitSystem(units).value_or(DetectUnitSystem(ConfigDocument::Load(file))));
  // Columns: name_<unit expression> ("mass_kg", "stiffness_kN/m").
  auto col = [&](const char* name, OutQty q) { return std::string(name) + "_" + u.Expr(q); };
  const int kd = u.si() ? 2 : 1;  // decimals of stiffness (kN/m vs lbf/in)
  fmt::print("vehicle {}: {} dof, {} tyres, {} links (units: {})\n", v.name(), v.ndof(), v.ntyres(),
             v.links().size(), ToString(u.system()));
  fmt::print("{:<14} {:>12} {:>16} {:>16} {:>10}\n", "body", col("mass", OutQty::kMass),
             col("roll_I", OutQty::kInertia), col("pitch_I", OutQty::kInertia), col("x_cg", OutQty::kStation));
  for (const auto& b : v.bodies())
    fmt::print("{:<14} {:>12.1f} {:>16.1f} {:>16.1f} {:>10.3f}\n", b.name, u.FromSi(OutQty::kMass, b.mass),
               u.FromSi(OutQty::kInertia, b.roll_inertia), u.FromSi(OutQty::kInertia, b.pitch_inertia),
               u.FromSi(OutQty::kStation, b.x_cg));
  fmt::print("\n{:<6} {:>6} {:>14} {:>16} {:>16}\n", "tyre", "path", col("static", OutQty::kForce),
             col("stiffness", OutQty::kStiffness), col("damping", OutQty::kDamping));
  for (const auto& t : v.tyres())
    fmt::print("{:<6} {:>6} {:>14.{}f} {:>16.{}f} {:>16.3f}\n", t.name, t.path,
               u.FromSi(OutQty::kForce, t.static_load), u.si() ? 3 : 1, u.FromSi(OutQty::kStiffness, t.stiffness), kd,
               u.FromSi(OutQty::kDamping, t.damping));
  fmt::print("\n{:<10} {:>16} {:>16}\n", "link", col("stiffness", OutQty::kStiffness), col("damping", OutQty::kDamping));
  for (const auto& l : v.links())
    fmt::print("{:<10} {:>16.{}f} {:>16.3f}\n", l.name, u.FromSi(OutQty::kStiffness, l.stiffness), kd,
               u.FromSi(OutQty::kDamping, l.damping));
  Eigen::VectorXd f = v.NaturalFrequenciesHz();
  fmt::print("\nnatural frequencies on rigid ground [Hz]:");
  for (int i = 0; i < f.size(); ++i) fmt::print(" {:.3f}", f(i));
  fmt::print("\n");
  return 0;
}

int CmdCheck(const std::vector<std::string>& files, const ModelOverlay& command_line,
             const std::vector<std::string>& overlay_files) {
  int bad = 0;
  for (const auto& file : files) {
    try {
      const std::string kind = KindOf(file);
      std::string note;
      if (kind == "bridge") LoadBridgeFile(file);
      else if (kind == "vehicle") LoadVehicleFile(file);
      else if (kind == "experiment") {
        RequireOverlaysOf(file, overlay_files);
        CheckComparisonData(LoadStudy(file, {}, command_line));
      }
      else if (kind == "overlay") {
        const ModelOverlay o = ReadOverlayFile(file);
        if (o.experiment().empty()) {
          note = ", names no experiment: its keys are checked when it is applied";
        } else {
          const auto [experiment, overlay] = ExperimentAndOverlay(file, command_line, overlay_files);
          CheckComparisonData(LoadStudy(experiment, {}, overlay));
          note = ", applied to " + experiment.string();
        }
      }
      else throw InputError(fmt::format("{}: kind = \"{}\": must be bridge, vehicle, experiment or overlay", file, kind));
      fmt::print("{}: ok ({}{})\n", file, kind, note);
    } catch (const InputError& e) {
      fmt::print(std::cerr, "{}\n", Printed(e.what()));
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

int CmdBench(const fs::path& file, const ModelOverlay& overlay, const StudyOverrides& o,
             const std::string& run, int repeat) {
  StudyModel m = LoadStudy(file, o, overlay);
  const RunSpec* r = m.experiment.runs.size() == 1 ? &m.experiment.runs.front() : nullptr;
  if (!r)
    throw InputError(fmt::format("{}: --run {}: bench times one run; the pattern names {}", file.string(), run,
                                 m.experiment.runs.size()));
  double best = 1e300, total = 0;
  long steps = 0;
  for (int k = 0; k < repeat; ++k) {
    RunOutcome out = RunOne(m, *r, /*record=*/false);
    best = std::min(best, out.wall_seconds);
    total += out.wall_seconds;
    steps = out.summary.steps;
  }
  fmt::print("{} on {} ({}): {} steps; best {:.3f} ms, mean {:.3f} ms over {} repeats (solve only)\n",
             run, m.bridge_spec.name, m.bridge->Describe(), steps, best * 1e3, total / repeat * 1e3, repeat);
  return 0;
}

// vbi diagnose: --measured FILE pairs with the --run names in order; --measured RUN=FILE names its run.
int CmdDiagnose(const fs::path& experiment, const ModelOverlay& overlay, const std::vector<std::string>& runs,
                const std::vector<std::string>& measured, std::string out_dir, bool force,
                const StudyOverrides& o, const std::vector<std::string>& only) {
  std::vector<MeasuredRun> mr;
  std::size_t next_run = 0;
  for (const auto& m : measured) {
    const auto eq = m.find('=');
    if (eq != std::string::npos && !fs::exists(m)) {
      mr.push_back({m.substr(0, eq), m.substr(eq + 1)});
    } else {
      if (next_run >= runs.size())
        throw InputError(fmt::format("--measured {}: which run? give --run RUN or --measured RUN={}", m, m));
      mr.push_back({runs[next_run++], m});
    }
    if (!fs::exists(mr.back().file))
      throw InputError(fmt::format("--measured {}: no such file", mr.back().file.string()));
  }
  if (mr.empty()) throw InputError("vbi diagnose needs --measured FILE (with --run RUN)");
  if (out_dir.empty()) out_dir = (fs::path("out") / ("diagnose_" + experiment.stem().string())).string();
  OutputDir out(out_dir, force);
  DiagnoseOptions opt;
  opt.overrides = o;
  opt.only = only;
  const Diagnosis d = Diagnose(experiment, overlay, mr, opt);
  WriteDiagnosis(d, out);
  out.Commit();
  fmt::print("effect: {}\n", d.effect);
  if (d.decision.suggested >= 0)
    fmt::print("suggested, not named (below the model-form floor): {}\n",
               d.candidates[static_cast<std::size_t>(d.decision.suggested)].effect.name);
  const auto& named = d.candidates[static_cast<std::size_t>(d.decision.named)];
  for (std::size_t i = 0; i < named.effect.parameters.size(); ++i)
    fmt::print("  {} = {:.4g} ± {:.2g} {}\n", named.effect.parameters[i].name,
               named.fit.x[i] * named.effect.parameters[i].display,
               named.fit.sigma[i] * named.effect.parameters[i].display, named.effect.parameters[i].unit);
  for (const auto& c : d.candidates)
    fmt::print("  candidate {:<22} NRMSE {:.4f}  BIC {:>10.1f}  ({} crossings, {:.1f} s){}\n", c.effect.name,
               c.nrmse, c.bic, c.fit.evaluations, c.seconds, c.error.empty() ? "" : "  failed: " + c.error);
  fmt::print("NRMSE {:.4f} -> {:.4f}; margin to the runner-up ΔBIC {:.1f}; {} crossings, {:.1f} s; wrote {}\n",
             d.baseline_nrmse, d.final_nrmse, d.decision.margin, d.crossings, d.seconds,
             (fs::path(out_dir) / "report.md").string());
  return 0;
}

using cli::SplitList;

// vbi synthesize: a SYNTHETIC "measured" record of one run (diagnose/synthetic.hpp).
int CmdSynthesize(const fs::path& experiment, const ModelOverlay& overlay, const std::string& run,
                  const StudyOverrides& o, SyntheticOptions so, const std::string& out_file, bool force,
                  const std::string& command) {
  StudyOverrides lo = o;
  lo.only_runs = {run};
  StudyModel m = LoadStudy(experiment, lo, overlay);
  const RunSpec* spec = nullptr;
  for (const auto& r : m.experiment.runs)
    if (r.name == run) spec = &r;
  if (!spec) throw InputError(fmt::format("{}: no run \"{}\"", experiment.string(), run));
  // Options and size before anything runs; the output file's rules before the run too.
  CheckSyntheticOptions(m, *spec, so);
  std::vector<fs::path> inputs = {experiment, m.experiment.vehicle_file, spec->vehicle};
  if (m.experiment.has_bridge()) inputs.push_back(m.experiment.bridge_file);
  for (const auto& p : m.experiment.profiles)
    for (const auto& f : p.features)
      if (!f.file.empty()) inputs.push_back(f.file);
  OutputFile file(out_file, force, fmt::format("# {}", kSyntheticSignature), inputs);
  const RunOutcome out = RunOne(m, *spec, true);
  std::vector<std::string> header = {
      fmt::format("{} (src/vbi/diagnose/synthetic.hpp)", kSyntheticSignature),
      "command: " + command,
      fmt::format("experiment {}, run {}, integrator {}, time step {} s", experiment.generic_string(), run,
                  m.experiment.solver.integrator, m.experiment.solver.time_step),
      fmt::format("noise {} of each channel's RMS (Gaussian, seed {}), sample rate {} Hz, clock offset {} s",
                  so.noise, so.seed, so.rate, so.clock_offset)};
  for (const auto& e : overlay.entries())
    header.push_back(e.unset ? fmt::format("hidden effect: unset {}", e.FullKey())
                             : fmt::format("hidden effect: {} = {}", e.FullKey(), e.value));
  if (overlay.empty()) header.push_back("hidden effect: none");
  so.header = header;
  file.Write(SyntheticCsv(m, out, so));
  file.Commit();
  fmt::print("wrote {}\n", out_file);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vbi — coupled vehicle–bridge interaction solver (report 108-1F models)"};
  app.require_subcommand(1);

  std::string file, out_dir, dt_text, bridge_form, integrator;
  bool force = false, quiet = false;
  int threads = 0, n_modes = 0, repeat = 20;
  std::vector<std::string> only_runs, files, sets, unsets, overlay_files;

  CLI::App* run = app.add_subcommand("run", "simulate an experiment and write its report");
  run->add_option("experiment", file, "experiment file (experiments/*.toml), or an overlay file naming one")
      ->required();
  run->add_option("--overlay", overlay_files, "apply an overlay file (repeatable; later ones win)")
      ->allow_extra_args(false)->check(cli::ExistingFile());
  run->add_option("--set", sets, "set a model value, KEY=VALUE, e.g. \"bridge.damping.ratio=3 %\" "
                                 "(repeatable; wins over --overlay)")->allow_extra_args(false);
  run->add_option("--unset", unsets, "remove a model key if present, KEY (repeatable; before --set)")->allow_extra_args(false);
  CLI::Option* run_out = run->add_option("--out", out_dir, "output folder (default out/<experiment name>)");
  const CLI::Validator kThreads = cli::Integer(0, 4096, "worker threads; 0 = all cores");
  const CLI::Validator kOutFolder = cli::NonEmpty("--out out/x");
  run->add_flag("--force", force, "overwrite an existing output folder");
  run->add_option("--run", only_runs, "simulate only these runs (by name, or a glob: 'N_*')")
      ->check(cli::NonEmpty("--run N_30mph_coupled"));
  run->add_option("--bridge-form", bridge_form, "override the bridge form")->check(CLI::IsMember({"fe", "modal"}));
  run->add_option("--integrator", integrator, "override the integrator")->check(CLI::IsMember({"newmark", "cvode"}));
  run->add_option("--dt", dt_text, "override the time step, with unit (\"0.5 ms\")")->check(cli::QuantityOf(dim::kTime, true, "0.5 ms"));
  run->add_option("--threads", threads, "worker threads (0 = all cores)")->check(kThreads);
  run->add_flag("--quiet", quiet, "no per-run progress lines");
  std::string plots_mode;
  bool png = false;
  run->add_option("--plots", plots_mode, "which runs get plots: report (the runs the report "
                                         "shows, default), all, none ([report] plots)")
      ->check(CLI::IsMember({"report", "all", "none"}));
  run->add_flag("--png", png, "PNG beside every SVG plot ([report] png = true)");

  CLI::App* modes = app.add_subcommand("modes", "natural frequencies [Hz] and mode shapes of a bridge");
  modes->add_option("bridge", file, "bridge file (bridges/*.toml)")->required();
  modes->add_option("--modes", n_modes, "number of modes (default: the bridge file's)")
                              ->check(cli::Integer(1, 100000, "number of modes"));
  CLI::Option* modes_out = modes->add_option("--out", out_dir, "output folder (default out/modes_<bridge>, replaced each time)");
  modes->add_flag("--force", force, "overwrite an existing output folder");

  CLI::App* vehicle = app.add_subcommand("vehicle", "print the assembled vehicle model");
  vehicle->add_option("vehicle", file, "vehicle file (vehicles/*.toml)")->required()->check(cli::ExistingFile());
  std::string units;
  const auto units_help = "unit system of the outputs: si or us (default: the file's, docs/units.md)";
  vehicle->add_option("--units", units, units_help)->check(CLI::IsMember({"si", "us"}));
  run->add_option("--units", units, units_help)->check(CLI::IsMember({"si", "us"}));
  modes->add_option("--units", units, units_help)->check(CLI::IsMember({"si", "us"}));

  CLI::App* keys = app.add_subcommand("keys", "every key of every data file kind: dimension, default, meaning");
  std::string keys_kind;
  bool keys_markdown = false;
  keys->add_option("kind", keys_kind, "bridge, vehicle, experiment, overlay, 'profile CSV' or 'measured CSV'");
  keys->add_flag("--markdown", keys_markdown, "print docs/reference.md (the same tables, with the station conventions)");

  CLI::App* check = app.add_subcommand("check", "read and validate data files");
  check->add_option("files", files, "bridge, vehicle, experiment or overlay files")->required();
  check->add_option("--overlay", overlay_files, "apply an overlay file to the experiments checked")
      ->allow_extra_args(false)->check(cli::ExistingFile());
  check->add_option("--set", sets, "set a model value of the experiments checked, KEY=VALUE")
      ->allow_extra_args(false);
  check->add_option("--unset", unsets, "remove a model key if present, KEY (repeatable; before --set)")->allow_extra_args(false);

  CLI::App* bench = app.add_subcommand("bench", "time one crossing, solve only");
  bench->add_option("experiment", file, "experiment file (or an overlay file naming one)")->required();
  bench->add_option("--run", only_runs, "run name")->required()->expected(1)->check(cli::NonEmpty("--run N_30mph_coupled"));
  bench->add_option("--bridge-form", bridge_form, "override the bridge form")->check(CLI::IsMember({"fe", "modal"}));
  bench->add_option("--dt", dt_text, "override the time step, with unit")->check(cli::QuantityOf(dim::kTime, true, "0.5 ms"));
  bench->add_option("--repeat", repeat, "repetitions")->check(cli::Integer(1, 1000000, "repetitions"));

  std::vector<std::string> measured, candidates_only, channels;
  CLI::App* diagnose = app.add_subcommand("diagnose", "find where simulation and measurement disagree and name the missing effect");
  diagnose->add_option("experiment", file, "experiment file, or an overlay file naming one")->required()->check(cli::ExistingFile());
  diagnose->add_option("--run", only_runs, "the measured run(s), paired in order with --measured FILE")
      ->check(cli::NonEmpty("--run N_30mph"));
  diagnose->add_option("--measured", measured, "measured CSV (FILE, or RUN=FILE); repeatable")->allow_extra_args(false)
      ->check(cli::NonEmpty("--measured data/N_30mph.csv"));
  diagnose->add_option("--overlay", overlay_files, "apply an overlay file first")->allow_extra_args(false)->check(cli::ExistingFile());
  diagnose->add_option("--set", sets, "set a model value first, KEY=VALUE")->allow_extra_args(false);
  diagnose->add_option("--unset", unsets, "remove a model key if present, KEY (repeatable; before --set)")->allow_extra_args(false);
  diagnose->add_option("--candidates", candidates_only, "try only these candidates (default: all)")
      ->check(cli::NonEmpty("--candidates suspension_friction"));
  diagnose->add_option("--out", out_dir, "output folder (default out/diagnose_<experiment>)")->check(kOutFolder);
  diagnose->add_flag("--force", force, "overwrite an existing output folder");
  diagnose->add_option("--integrator", integrator, "override the integrator")->check(CLI::IsMember({"newmark", "cvode"}));
  diagnose->add_option("--dt", dt_text, "override the time step, with unit")->check(cli::QuantityOf(dim::kTime, true, "0.5 ms"));
  // The studies' subcommands and diagnose options (studies/study_commands.hpp).
  std::vector<std::unique_ptr<StudyCommands>> study_commands = MakeStudyCommands();
  for (auto& c : study_commands) c->Add(app, *diagnose);

  SyntheticOptions so;
  std::string out_file, channel_text = "G1,G2,G3,S1,S2";
  CLI::App* synth = app.add_subcommand("synthesize", "write a SYNTHETIC measured record of one run (tests, demonstrations)");
  synth->add_option("experiment", file, "experiment file")->required()->check(cli::ExistingFile());
  synth->add_option("--run", only_runs, "run name")->required()->expected(1)->check(cli::NonEmpty("--run N_30mph"));
  synth->add_option("--set", sets, "hidden effect: set a model value, KEY=VALUE")->allow_extra_args(false);
  synth->add_option("--unset", unsets, "remove a model key if present, KEY (repeatable; before --set)")->allow_extra_args(false);
  synth->add_option("--integrator", integrator, "override the integrator")->check(CLI::IsMember({"newmark", "cvode"}));
  synth->add_option("--dt", dt_text, "override the time step, with unit")->check(cli::QuantityOf(dim::kTime, true, "0.5 ms"));
  synth->add_option("--bridge-form", bridge_form, "override the bridge form")->check(CLI::IsMember({"fe", "modal"}));
  synth->add_option("--channels", channel_text, "channel ids, comma separated")
      ->check(cli::List(cli::AnyText(), "G1,G2,S1"));
  synth->add_option("--noise", so.noise, "noise / channel RMS")
      ->check(cli::Number(0, kMaxSyntheticNoise, false, "noise / channel RMS"));
  synth->add_option("--rate", so.rate, "sample rate [Hz]")
      ->check(cli::Number(0, kMaxSyntheticRate, true, "sample rate [Hz]; at most 1e6: times are written to 1 us"));
  synth->add_option("--offset", so.clock_offset, "clock offset added to the time [s]")
      ->check(cli::Number(-kMaxSyntheticClock, kMaxSyntheticClock, false, "clock offset [s]; the times keep 1 us"));
  synth->add_option("--t-begin", so.t_begin, "first sample on the simulation's clock [s]")
      ->check(cli::Number(-kMaxSyntheticClock, kMaxSyntheticClock, false, "time [s] on the simulation's clock"));
  synth->add_option("--seed", so.seed, "noise seed")->check(cli::Unsigned64("noise seed"));
  synth->add_option("--out", out_file, "output CSV")->required()->check(cli::NonEmpty("--out out/N_30mph.csv"));
  synth->add_flag("--force", force, "overwrite the file");

  std::string profile_name;
  CLI::App* influence = AddInfluenceCommand(app);  // its options: influence_command.cpp
  CLI::App* profile = app.add_subcommand("profile", "write and plot a road profile, its PSD against the ISO 8608 classes and its IRI");
  profile->add_option("file", file, "experiment file, or a measured-profile CSV")->required()->check(cli::ExistingFile());
  profile->add_option("--profile", profile_name, "profile name (the experiment's [[profile]] name)")
      ->check(cli::NonEmpty("--profile R1"));
  bool profile_force = false;
  profile->add_option("--out", out_dir, "output folder (default out/profile_<experiment>_<profile>, replaced "
                                        "every time; an --out folder only with --force)")->check(kOutFolder);
  profile->add_flag("--force", profile_force, "overwrite an existing --out folder");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // The project's style and exit code for a bad command line, as for a bad file.
    // (CLI11's own messages quote a value whole: a huge one is cut)
    fmt::print(std::cerr, "error: {}\n(vbi --help, or vbi COMMAND --help, lists the options)\n",
               Printed(e.what()));
    return 2;
  }
  try {
    StudyOverrides o;
    if (!bridge_form.empty()) o.bridge_form = bridge_form;
    if (!integrator.empty()) o.integrator = integrator;
    if (!dt_text.empty()) o.time_step = ParseTimeOption(dt_text);
    if (run->parsed() || modes->parsed() || bench->parsed()) RequireFile(file);
    for (const auto& f : overlay_files) RequireFile(f);
    if (run->parsed()) RequireNonEmptyOut(run_out, out_dir);
    if (modes->parsed()) RequireNonEmptyOut(modes_out, out_dir);
    if (run->parsed()) {
      o.only_runs = only_runs;
      // Report options are experiment keys, set like any other (recorded in model/overlay.toml).
      if (!plots_mode.empty()) sets.push_back("experiment.report.plots=" + plots_mode);
      if (png) sets.push_back("experiment.report.png=true");
      if (!units.empty()) sets.push_back("experiment.output.units=" + units);
      const auto [experiment, overlay] = ExperimentAndOverlay(file, CommandLineOverlay(overlay_files, sets, unsets), overlay_files);
      return CmdRun(experiment, overlay, out_dir, force, o, threads, quiet);
    }
    if (modes->parsed()) return CmdModes(file, out_dir, force, n_modes, units);
    if (vehicle->parsed()) return CmdVehicle(file, units);
    if (keys->parsed()) {
      fmt::print("{}", keys_markdown ? KeyReferenceMarkdown() : KeyReferenceText(keys_kind));
      return 0;
    }
    if (check->parsed()) return CmdCheck(files, CommandLineOverlay(overlay_files, sets, unsets), overlay_files);
    if (bench->parsed()) {
      o.only_runs = only_runs;
      // (an overlay file times the experiment it names with it applied, as vbi run does)
      const auto [experiment, overlay] = ExperimentAndOverlay(file, ModelOverlay{}, {});
      return CmdBench(experiment, overlay, o, only_runs.front(), repeat);
    }
    if (diagnose->parsed()) {
      const auto [experiment, overlay] = ExperimentAndOverlay(file, CommandLineOverlay(overlay_files, sets, unsets), overlay_files);
      const DiagnoseCommand args{experiment, overlay, out_dir, force, o, candidates_only};
      for (auto& c : study_commands)  // a study's own diagnosis (its options given)
        if (const auto rc = c->Diagnose(args)) return *rc;
      return CmdDiagnose(experiment, overlay, only_runs, measured, out_dir, force, o, candidates_only);
    }
    if (profile->parsed()) return CmdProfile(file, profile_name, out_dir, profile_force);
    if (influence->parsed()) return CmdInfluence();
    for (auto& c : study_commands)  // a study's own subcommand
      if (const auto rc = c->Run()) return *rc;
    if (synth->parsed()) {
      std::string cmd = "vbi";
      for (int i = 1; i < argc; ++i) cmd += std::string(" ") + (std::string(argv[i]).find(' ') != std::string::npos ? "\"" + std::string(argv[i]) + "\"" : argv[i]);
      so.channels = cli::SplitList(channel_text);
      return CmdSynthesize(file, CommandLineOverlay({}, sets, unsets), only_runs.front(), o, so, out_file, force, cmd);
    }
  } catch (const InputError& e) {
    fmt::print(std::cerr, "error: {}\n", Printed(e.what()));
    return 2;
  } catch (const SolverError& e) {
    fmt::print(std::cerr, "solver error: {}\n", Printed(e.what()));
    return 3;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "internal error: {}\n", Printed(e.what()));
    return 4;
  }
  return 0;
}

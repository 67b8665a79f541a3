#include "vbi/study/experiment_keys.hpp"

namespace vbi {
namespace {
constexpr KeyDoc kExperiment[] = {
    {"schema", "integer", "1", "file format version; only 1"},
    {"kind", "string", "required", "`\"experiment\"`"},
    {"name", "string", "required", "experiment name (the default output folder `out/<name>`; letters, digits, `_ - . +`)"},
    {"description", "string", "\"\"", "free text, printed at the top of the report"},
    {"bridge", "file", "— (no bridge)", "the bridge file, relative to this file; without it the vehicle runs on the road (`route.length`)"},
    {"vehicle", "file", "required", "the default vehicle file of the runs"},
    {"route", "table", "required", "the route"},
    {"route.approach_length", "length", "required with a bridge", "route station of the deck start: the road the vehicle runs before the first support"},
    {"route.length", "length", "required without a bridge", "route length the last axle runs past"},
    {"tyre_envelope", "length", "0", "tyre contact length over which the profile is averaged (enveloping)"},
    {"solver", "table", "defaults", "how to integrate"},
    {"solver.integrator", "choice", "`\"newmark\"`", "`\"newmark\"` (direct contact solve) or `\"cvode\"` (SUNDIALS BDF)"},
    {"solver.newmark", "choice", "`\"average\"`", "`\"average\"` (β = 1/4) or `\"linear\"` (β = 1/6) acceleration"},
    {"solver.time_step", "time", "0.5 ms", "Newmark step; CVODE: output interval (checked against the periods, `docs/architecture.md`)"},
    {"solver.free_vibration", "time", "1 s", "simulated time after the last axle leaves the deck (or route)"},
    {"solver.bridge_form", "choice", "the bridge file's", "override the bridge form: `\"fe\"` or `\"modal\"`"},
    {"solver.cvode_rtol", "number", "1e-7", "CVODE relative tolerance, in (0, 1e-2)"},
    {"solver.cvode_atol", "length", "1e-9 m", "CVODE absolute tolerance"},
    {"solver.output_every", "integer", "1", "record every n-th step"},
    {"solver.steps_per_period", "integer", "10", "resolution rule: steps per shortest period / feature crossing (fewer warns, fewer than half is refused; 0: no check)"},
    {"solver.max_steps", "integer", "50000000", "refuse a run of more steps"},
    {"solver.max_history_mb", "integer", "2048", "refuse when the recorded histories of all runs exceed this [MiB]"},
    {"output", "table", "—", "what to write"},
    {"output.time_series", "bool", "true", "write `runs/<run>.csv` (per-run plots need it)"},
    {"output.plots", "bool", "true", "draw plots"},
    {"output.units", "choice", "the file's system", "unit system of every output (CSV columns, report, plots): `\"si\"` (m, mm, kN, kN·m, km/h, m/s²) or `\"us\"` (ft, in, lbf, kip, kip·ft, mph, g); `--units` wins. Default: the system most of this file's speeds are typed in (`\"60 km/h\"`, `\"16.7 m/s\"` are SI, `\"30 mph\"` US); on a tie, most of its lengths; then SI (`docs/units.md`)"},
    {"report", "table", "—", "what the report shows"},
    {"report.runs", "array of strings", "the findings' runs; none: every run (at most 12)", "runs (names or globs, `\"N_*\"`) that get per-run plots in the report"},
    {"report.plots", "choice", "`\"report\"`", "`\"report\"`: plots of the runs the report shows; `\"all\"`: every run; `\"none\"` (`--plots`)"},
    {"report.png", "bool", "false", "a PNG beside every SVG (`--png`)"},
    {"run", "tables", "— (or a sweep)", "one crossing each"},
    {"run[].profile", "string", "required", "the `[[profile]]` name"},
    {"run[].speed", "speed", "required", "vehicle speed, e.g. `\"30 mph\"`, `\"60 km/h\"`"},
    {"run[].coupling", "choice", "`\"coupled\"`", "`\"coupled\"` (two-way), `\"one-way\"` (tyres ride the deflected deck, forces from the rigid road) or `\"forces-only\"`"},
    {"run[].name", "string", "`<profile>_<speed>_<coupling>`", "run name (letters, digits, `_ - . +`); the default keeps the speed as typed: `\"60 km/h\"` → `60kmh`, `\"16.7 m/s\"` → `16.7mps`, `\"30 mph\"` → `30mph`; two runs of one name are an error naming both"},
    {"run[].integrator", "choice", "the solver's", "`\"newmark\"` or `\"cvode\"` for this run"},
    {"run[].vehicle", "file", "the experiment's", "this run's vehicle file"},
    {"run[].tyre_stiffness_factor", "number", "1", "scales every tyre stiffness (ch. 9: 4500/4000 at 60 mph)"},
    {"sweep", "tables", "— (or runs)", "runs as the product profiles × speeds × couplings (× vehicles)"},
    {"sweep[].profiles", "array of strings", "required", "profile names"},
    {"sweep[].speeds", "array of speed", "required", "speeds"},
    {"sweep[].couplings", "array of strings", "`[\"coupled\"]`", "couplings (as `run[].coupling`)"},
    {"sweep[].vehicles", "array of files", "the experiment's", "vehicle files; run names get the file stem in front"},
    {"sweep[].tyre_stiffness_speeds", "array of speed", "—", "speeds of the tyre stiffness factors (linear between, constant outside)"},
    {"sweep[].tyre_stiffness_factors", "array of dimensionless value", "—", "one factor per `tyre_stiffness_speeds` entry"},
    {"finding", "tables", "—", "findings of the source report, printed beside the model's value"},
    {"finding[].text", "string", "required", "the report's words"},
    {"finding[].source", "string", "\"\"", "where in the report"},
    {"finding[].metric", "choice", "required", "`peak_wheel_force_ratio`, `peak_deck_force_ratio`, `peak_deflection_in`, `peak_axle_frame_in`, `first_frequency_hz`, `peak_force_change_pct` (run vs versus)"},
    {"finding[].run", "string", "required (not for first_frequency_hz)", "the run"},
    {"finding[].versus", "string", "\"\"", "peak_force_change_pct: the run compared with"},
    {"finding[].min", "number", "required", "accepted range, in the metric's unit"},
    {"finding[].max", "number", "required", "accepted range, in the metric's unit"},
    {"estimate", "tables", "—", "values of this file that are estimates (listed in the report)"},
    {"estimate[].key", "string", "required", "key path of the estimated value, e.g. `\"route.approach_length\"`"},
    {"estimate[].note", "string", "required", "what was estimated and from what"},
};
}  // namespace

std::vector<KeyTable> ExperimentKeyTables() {
  return {{"experiment", "Experiment files (`experiments/*.toml`, kind = \"experiment\")",
           "Which bridge and vehicle, the route, the solver, the runs and the findings. "
           "`[[profile]]` keys: the next section.",
           kExperiment}};
}

}  // namespace vbi

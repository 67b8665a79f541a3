// experiment.hpp — an experiment file (experiments/*.toml): which bridge and vehicle, the
// route, the profiles, the solver, the runs (listed or as sweeps) and the findings of the
// source report to print beside the model's numbers. Read into a plain struct, validated
// as a whole; the files it names are loaded by the runner.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vbi/core/config.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/study/study_plugin.hpp"

namespace vbi {

/// How to integrate.
struct SolverSpec {
  std::string integrator = "newmark";  ///< "newmark" or "cvode"
  double beta = 0.25, gamma = 0.5;     ///< Newmark parameters (average acceleration)
  double time_step = 5e-4;             ///< [s]
  double free_vibration = 1.0;         ///< simulated time after the last axle leaves the deck [s]
  std::string bridge_form;             ///< "" = as the bridge file says; "fe" or "modal"
  double rtol = 1e-7, atol = 1e-9;     ///< CVODE tolerances (atol in SI: m, rad)
  int output_every = 1;                ///< record every n-th step
  bool write_time_series = true;       ///< runs/<run>.csv ([output] time_series)
  bool write_plots = true;             ///< per-run plots ([output] plots)
  /// Resolution rule (checked by LoadStudy before running, docs/architecture.md "Checks
  /// before a run"): steps per shortest period / per tyre crossing of the shortest profile
  /// feature; fewer warns, fewer than half of it is refused; 0 = no check.
  int steps_per_period = 10;
  long long max_steps = 50'000'000;  ///< per run: Newmark steps or CVODE output points [-]
  long long max_history_mb = 2048;   ///< recorded histories of all runs together [MiB]
};

/// One crossing to simulate.
struct RunSpec {
  std::string name;
  std::string profile;
  double speed = 0;  ///< [m/s]
  std::string speed_text;  ///< the speed as typed ("60 km/h"); it names the run
  Coupling coupling = Coupling::kCoupled;
  std::optional<std::string> integrator;  ///< overrides the solver's
  std::filesystem::path vehicle;          ///< this run's vehicle file (default: the experiment's)
  double tyre_stiffness_factor = 1.0;     ///< scales every tyre stiffness (ch. 9: 4500/4000 at 60 mph)
  std::string label;                      ///< free text carried to outputs (e.g. "class I, R-2")
};

/// A finding of the source report, checked against a metric of the model.
struct FindingSpec {
  std::string text;      ///< the report's words
  std::string source;    ///< where in the report
  std::string metric;    ///< peak_wheel_force_ratio | peak_deflection_in | first_frequency_hz |
                         ///< peak_force_change_pct (run vs versus) | peak_axle_frame_in
  std::string run;       ///< run name (not for first_frequency_hz)
  std::string versus;    ///< second run, for peak_force_change_pct
  double min = 0, max = 0;  ///< accepted range of the model value (in the metric's unit)
};

/// What the report shows ([report]).
struct ReportSpec {
  /// Runs that get per-run plots (names or globs, `*` and `?`); empty: the runs the findings
  /// name, or every run when there are no findings.
  std::vector<std::string> runs;
  std::string plots = "report";  ///< "report" (the runs above), "all" (every run), "none"
  bool png = false;              ///< PNG beside every SVG
};

/// What a [[sweep]] says beyond its runs (which are in ExperimentSpec::runs): the tyre
/// stiffness law over speed, for tools that refit it (a study's diagnosis).
struct SweepSpec {
  std::vector<double> tyre_stiffness_speeds;   ///< [m/s]; empty: factor 1 at every speed
  std::vector<double> tyre_stiffness_factors;  ///< [-], one per speed
};

/// One vehicle of the traffic every run carries (`[[traffic]]`: vehicles in lanes and convoys,
/// crossing together at the run's speed; vehicle/vehicle_group.hpp).
struct TrafficSpec {
  std::string name;               ///< prefix of its tyre and body names ("T2" → tyre T2_1R)
  std::filesystem::path vehicle;  ///< its vehicle file
  double lane_offset = 0;         ///< lateral offset of its centreline from the girder's line [m, + left]
  /// The girder's share of its wheel forces [-] (a lane's on a line girder); NaN: the bridge
  /// file's girder_load_fraction.
  double load_fraction = NAN;
  /// Its first axle's distance behind the first entry's first axle at the start [m]; NaN when
  /// `gap` gives it.
  double position = NAN;
  /// Clear distance from the previous entry's last axle to its first axle [m]; NaN: not given.
  double gap = NAN;
};

struct ExperimentSpec {
  std::filesystem::path file;
  std::string name, description;
  std::filesystem::path bridge_file;  ///< empty: no bridge (a pavement experiment)
  std::filesystem::path vehicle_file;  ///< the default vehicle of the runs
  /// `[[traffic]]`: when given, every run carries these vehicles together (vehicle_file is the
  /// first one's unless `vehicle` is given too).
  std::vector<TrafficSpec> traffic;
  double approach_length = 0;  ///< station of the deck start [m]; the first axle starts at 0
  double route_length = 0;     ///< no bridge: the last axle runs past this station [m]
  double tyre_envelope = 0;    ///< tyre contact length for profile averaging [m]
  SolverSpec solver;
  std::vector<ProfileSpec> profiles;
  std::vector<RunSpec> runs;
  std::vector<SweepSpec> sweeps;  ///< one per [[sweep]], in file order
  std::vector<FindingSpec> findings;
  /// The studies this experiment uses (study_plugin.hpp), each with its settings: every
  /// registered study whose Read found its keys, in registration order.
  std::vector<StudyUse> studies;
  ReportSpec report;
  /// Unit system of the outputs: `[output] units`, else the file's (DetectUnitSystem).
  UnitSystem output_units = UnitSystem::kUS;
  bool has_bridge() const { return !bridge_file.empty(); }

  const ProfileSpec& Profile(const std::string& name) const;
  const RunSpec* Run(const std::string& name) const;
};

/// Reads and validates an experiment file; throws InputError listing every problem.
ExperimentSpec LoadExperimentFile(const std::filesystem::path& path);
/// Reads, validates and finishes a parsed experiment document (an overlay already applied).
ExperimentSpec ReadExperiment(const ConfigDocument& doc);
/// Same from TOML text (tests); `name` is used in messages and to resolve relative paths.
ExperimentSpec ParseExperiment(std::string_view text, const std::filesystem::path& name);

/// A speed as typed, as a name part: the terms without spaces, units with '/' and '*' written
/// out ("60 km/h" → "60kmh", "16.7 m/s" → "16.7mps", "30 mph" → "30mph", "20 ft/s" → "20fps").
std::string SpeedNamePart(std::string_view speed_text);
/// The canonical run name: "<profile>_<speed as typed>_<coupling>" (e.g. "N_30mph_coupled",
/// "smooth_60kmh_coupled").
std::string RunName(const std::string& profile, std::string_view speed_text, Coupling c);

}  // namespace vbi

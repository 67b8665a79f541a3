// study.hpp — loading an experiment with its bridge, vehicle and profiles, and running its
// crossings. A run is a pure function of (model, run spec): runs share the loaded model
// read-only and execute side by side on all cores.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/structure.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/observe/responses.hpp"
#include "vbi/observe/run_metrics.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/study/experiment.hpp"
#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

/// Command-line overrides of the experiment's solver settings.
struct StudyOverrides {
  std::optional<std::string> bridge_form;  ///< "fe" | "modal"
  std::optional<std::string> integrator;   ///< "newmark" | "cvode"
  std::optional<double> time_step;         ///< [s]
  std::vector<std::string> only_runs;      ///< run names to keep (empty = all)
};

/// A model file as loaded, with the overlay applied (kept for the record of a run, OUT/model/).
struct ModelDocument {
  std::string kind;            ///< "experiment", "bridge" or "vehicle"
  ConfigDocument doc;          ///< doc.path(): the file as the experiment names it
};

/// The loaded, immutable model of an experiment.
struct StudyModel {
  ExperimentSpec experiment;
  BridgeSpec bridge_spec;
  std::unique_ptr<Structure> bridge;
  std::unique_ptr<VehicleModel> vehicle;  ///< the experiment's default vehicle
  /// Every vehicle a run names, by file path (the default one included), per tyre-stiffness factor.
  std::map<std::pair<std::string, double>, std::unique_ptr<VehicleModel>> vehicles;
  /// The vehicle of a run.
  const VehicleModel& VehicleOf(const RunSpec& r) const;
  /// True when every run uses the default vehicle unchanged.
  bool single_vehicle() const;
  /// `[[traffic]]`: per tyre of the group every run carries, the girder's share of its force
  /// (each entry's load_fraction, else the bridge's); empty without traffic.
  std::vector<double> tyre_load_fraction;
  /// Per profile name: left and right wheel paths (enveloped).
  std::map<std::string, std::pair<RoadProfile, RoadProfile>> paths;
  std::vector<double> bridge_frequencies_hz;  ///< lowest natural frequencies of the girder
  /// Section-force recovery at the bridge file's sections (default: supports and midspans);
  /// null without a girder.
  std::unique_ptr<GirderResponses> responses;
  /// Static influence of the girder at the bridge file's gauges (the static crawl of every
  /// run's metrics and plots); null without a bridge.
  std::unique_ptr<GaugeInfluence> gauge_influence;
  /// The overlay applied to the files, the solver overrides (--dt, --integrator,
  /// --bridge-form) included as entries.
  ModelOverlay overlay;
  /// Every file read: the experiment first, then the bridge (if any), then each vehicle file.
  std::vector<ModelDocument> documents;
};

struct RunOutcome {
  RunSpec spec;
  TimeHistory history;
  RunMetrics metrics;
  ResponseMetrics responses;  ///< per response and location: peaks, static crawl, DAF
  RunSummary summary;
  /// What each study of the experiment observed in this run (Study::ObserveRun), by study name.
  std::map<std::string, std::shared_ptr<const StudyRunResult>, std::less<>> study_results;
  double wall_seconds = 0;
  double history_end = 0;        ///< time of the history's last row [s] (kept if it is dropped)
  bool history_written = false;  ///< RunStudy's `finish` wrote the history out (and may have dropped it)
};

/// Loads an experiment and every file it names. `overlay` is applied to the parsed documents
/// before they are read (experiment., bridge., vehicle. and vehicle:<stem>. entries; see
/// core/overlay.hpp), so its values get the files' validation; the solver overrides `o` are
/// applied as overlay entries after it. Throws InputError listing the problems of the first
/// file that has any, values set by the overlay named by their origin.
StudyModel LoadStudy(const std::filesystem::path& experiment_file, const StudyOverrides& o = {},
                     const ModelOverlay& overlay = {});
/// The crossing of one run (pointers into the model; the model must outlive it).
Crossing MakeCrossing(const StudyModel& m, const RunSpec& r);
/// Simulates one run with the experiment's solver settings.
RunOutcome RunOne(const StudyModel& m, const RunSpec& r, bool record = true);
/// Simulates one run and keeps only its time history: no run metrics, girder responses or
/// scale readings (what the evaluations of a fit need; they are most of a short run's cost).
RunOutcome RunHistory(const StudyModel& m, const RunSpec& r);
/// Simulates all runs on `threads` workers (0 = all cores); `progress(done, total, outcome)`
/// is called after each run (serialized). `finish(outcome)`, when given, is called on the
/// worker as each run ends, before `progress` and concurrently with other runs: it may write
/// the run's outputs and drop its history, so that a long sweep does not hold every history
/// to the end (report/study_output.hpp, RunFinisher).
std::vector<RunOutcome> RunStudy(
    const StudyModel& m, int threads,
    const std::function<void(int, int, const RunOutcome&)>& progress = {},
    const std::function<void(RunOutcome&)>& finish = {});

/// Lowest `n` natural frequencies of a structure [Hz] (bridge/structure.hpp's
/// LowestFrequenciesHz: dense for small models, sparse for large ones).
std::vector<double> StructureFrequenciesHz(const Structure& s, int n);

}  // namespace vbi

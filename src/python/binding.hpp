// binding.hpp — the objects the Python module `vbi` exposes (docs/python.md), over the seams of
// the library: an experiment with its overlay (study/study.hpp, core/overlay.hpp), the SI time
// history of a crossing (coupling/time_history.hpp), its metrics (observe/run_metrics.hpp),
// the modes of a bridge (observe/modes_output.hpp) and the diagnosis (diagnose/diagnose.hpp,
// bound alone in diagnose_binding.cpp).
//
// Threads: a loaded model is immutable and shared (std::shared_ptr<const StudyModel>); a
// crossing runs with the GIL released on the model it was started with, so Python threads run
// crossings side by side. Changing an experiment (set/unset) loads a new model; crossings
// already running keep theirs.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "vbi/core/overlay.hpp"
#include "vbi/study/study.hpp"

namespace vbi::python {

namespace py = pybind11;

/// An experiment file (or an overlay file naming one) with the overlay a program set on it.
class Experiment {
 public:
  /// Loads `file` (errors as `vbi check`'s); `overlay` is applied after an overlay file's own.
  Experiment(const std::filesystem::path& file, const ModelOverlay& overlay);
  /// The same experiment and overlay, sharing the loaded model until one of them changes.
  Experiment(const Experiment& other);

  /// Sets key = value (the keys and value texts of `vbi run --set`) and reloads the model; on
  /// an error nothing changes and the error is raised.
  void Set(const std::vector<std::pair<std::string, std::string>>& assignments);
  /// Removes keys (as `--unset`) and reloads.
  void Unset(const std::vector<std::string>& keys);

  /// The model as now set (never null).
  std::shared_ptr<const StudyModel> model() const;
  const std::filesystem::path& file() const { return file_; }
  /// The overlay a program set (an overlay file's entries first).
  ModelOverlay overlay() const;
  /// The run of this name; InputError listing the runs otherwise.
  static const RunSpec& FindRun(const StudyModel& m, const std::string& name);

 private:
  void Reload(ModelOverlay next);

  std::filesystem::path file_;  ///< the experiment file, as given (messages name it so)
  mutable std::mutex mu_;
  ModelOverlay overlay_;
  std::shared_ptr<const StudyModel> model_;
};

/// One crossing's outcome and the model it ran on (names of tyres and gauges, the unit system).
struct Run {
  std::shared_ptr<const StudyModel> model;
  RunOutcome outcome;
  bool recorded = true;
};

void BindExperiment(py::module_& m);
void BindRun(py::module_& m);
void BindDiagnose(py::module_& m);

}  // namespace vbi::python

// study_plugin.hpp — a study as a plug-in. A study (a comparison with field measurements, an
// answer read off a family of runs, ...) is what an experiment asks of vbi beyond the generic crossing
// outputs: keys of its own in the experiment, data it checks before running, something it
// observes in every run, files and a report section it writes. The generic layers (study/,
// report/, the CLI) call studies only through this interface and never name one; the studies
// live in src/vbi/studies/<name>/ and are registered in src/vbi/studies/registry.cpp
// (docs/architecture.md, "Adding a study").
//
// Life of a study in `vbi run`:
//   ReadExperiment  Read(root, e)            its keys; null when the experiment does not use it
//   LoadStudy       (the model is built)
//   vbi run/check   Check(m, settings)       its data files, before any crossing
//   each run        ObserveRun(...)          on the run's worker, the history in memory
//   WriteStudy      Write(m, settings, ...)  its files and report section (not committed)
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vbi/core/key_reference.hpp"

namespace vbi {

class ConfigTable;
class OutputDir;
struct Crossing;
struct ExperimentSpec;
struct RunOutcome;
struct StudyModel;
struct TimeHistory;

/// A study's settings as read from one experiment (each study derives its own).
struct StudySettings {
  virtual ~StudySettings() = default;
};

/// What a study keeps of one run (each study derives its own), e.g. an instrument's readings.
struct StudyRunResult {
  virtual ~StudyRunResult() = default;
};

/// What a study adds to the report.
struct StudyReport {
  std::string model_line;  ///< a bullet for "The model" (what the study adds to it), "" = none
  std::string section;     ///< Markdown after the girder responses, "" = none
};

class Study {
 public:
  virtual ~Study() = default;
  /// The study's name (its folder's): the key of its results in RunOutcome::study_results.
  virtual std::string_view name() const = 0;
  /// Its experiment keys (docs/reference.md, `vbi keys experiment`; kind "experiment").
  virtual std::vector<KeyTable> KeyTables() const { return {}; }
  /// Reads its keys from the experiment's root table (`e`: the generic part, already read);
  /// errors go to the table (ConfigTable::Error). Null: the experiment does not use the study.
  virtual std::shared_ptr<const StudySettings> Read(const ConfigTable& root, const ExperimentSpec& e) const = 0;
  /// Checks the data the study compares with, before any crossing (vbi run, vbi check).
  virtual void Check(const StudyModel&, const StudySettings&) const {}
  /// Observes one run as it ends, on its worker (concurrently with other runs): null = nothing.
  virtual std::shared_ptr<const StudyRunResult> ObserveRun(const StudyModel&, const StudySettings&,
                                                           const Crossing&, const TimeHistory&) const {
    return nullptr;
  }
  /// Route stations [m] the per-run plots mark (the study's instruments).
  virtual std::vector<double> RouteMarks(const StudySettings&) const { return {}; }
  /// Writes the study's files into `out` (not committed) after all runs.
  virtual StudyReport Write(const StudyModel&, const StudySettings&, const std::vector<RunOutcome>&,
                            OutputDir&) const {
    return {};
  }
};

/// One study in use by an experiment: the study and its settings.
struct StudyUse {
  const Study* study = nullptr;
  std::shared_ptr<const StudySettings> settings;
};

/// Adds a study to the registry (src/vbi/studies/registry.cpp does, before main).
void RegisterStudy(std::unique_ptr<Study> s);
/// Every registered study, in registration order.
const std::vector<std::unique_ptr<Study>>& Studies();

/// The settings of study `name` in use by `uses`, as type T; null when not in use.
template <class T>
const T* FindStudySettings(const std::vector<StudyUse>& uses, std::string_view name) {
  for (const StudyUse& u : uses)
    if (u.study->name() == name) return dynamic_cast<const T*>(u.settings.get());
  return nullptr;
}

}  // namespace vbi

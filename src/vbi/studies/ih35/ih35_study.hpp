// ih35_study.hpp — the IH-35 pavement study of report 108-1F as a plug-in (study/study_plugin.hpp):
// wheel-load scales (transducers) in the road (`[[scale]]`), their readings in every run
// (scale_readings.hpp), and the comparison with the measured wheel loads of Appendix C
// (`[comparison] kind = "ih35"`, ih35_comparison.hpp). `vbi run` writes scales.csv and, with a
// comparison, the comparison's tables, plots and report section (docs/ih35.md).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vbi/study/study.hpp"
#include "vbi/study/study_plugin.hpp"
#include "vbi/studies/ih35/ih35_comparison.hpp"
#include "vbi/studies/ih35/scale_readings.hpp"

namespace vbi {

/// The study's name (its results in RunOutcome::study_results).
inline constexpr std::string_view kIh35Study = "ih35";

/// Comparison of the scale readings with the measured wheel loads of report 108-1F
/// (Appendix C; `[comparison] kind = "ih35"`).
struct ComparisonSpec {
  std::string kind;                ///< "ih35"; empty = none
  std::filesystem::path data_dir;  ///< observations.csv etc.
  /// First axle number of each vehicle class in the report's C tables (axles 1–17).
  std::map<std::string, int> axle_offsets;
  /// Length of a transducer's top along travel, centred on its platform [m] (0: the platform
  /// length); the transducer_proud candidate raises it.
  double transducer_top = 0;
};

/// What an experiment says of the study.
struct Ih35Settings : StudySettings {
  std::vector<ScaleSpec> scales;
  ComparisonSpec comparison;
};

/// What the study keeps of one run: every tyre's reading on every scale of its path.
struct ScaleReadings : StudyRunResult {
  std::vector<ScaleReading> readings;
};

std::unique_ptr<Study> MakeIh35Study();

/// The study's settings in an experiment; null when the experiment has no scales.
const Ih35Settings* Ih35SettingsOf(const ExperimentSpec& e);
/// The scale readings of a run (empty when the run has none).
const std::vector<ScaleReading>& ScaleReadingsOf(const RunOutcome& r);

/// The scale readings of the runs as predictions of report 108-1F's Appendix C cells: runs
/// name their roughness by profile ("R1".."R4"), tyres are "<axle><side>"; the class's first
/// axle comes from [comparison] axle_offsets.
std::vector<WheelLoadPrediction> Ih35Predictions(const StudyModel& m, const std::vector<RunOutcome>& runs);

}  // namespace vbi

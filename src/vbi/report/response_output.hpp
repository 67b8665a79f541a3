// response_output.hpp — the girder responses of a study in its outputs:
//   summary.csv (appended columns)  per response (deflection, moment, shear, reaction) the
//       governing location (largest peak of the run), its peak, static peak and DAF
//       (`<r>_location`, `<r>_peak_<unit>`, `<r>_static_<unit>`, `<r>_daf`); the peak deck
//       acceleration and where (`acceleration_location`, `acceleration_peak_g`);
//   responses.csv   every run × response × location: peak_dynamic, peak_static, DAF,
//       impact factor (DAF − 1), units in the column names' unit column;
//   plots/daf_vs_speed.svg  governing DAF vs speed, one panel per response, one line per
//       vehicle / profile / coupling.
#pragma once

#include <string>
#include <vector>

#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

/// Appends the response columns (stem and quantity) to a summary header (nothing for a model
/// without a girder).
void AppendResponseHeader(const StudyModel& m, std::vector<Channel>& header);
/// Appends one run's response figures (same order as AppendResponseHeader), each SI value in
/// the output unit of its column in `header` (the whole row's).
void AppendResponseRow(const StudyModel& m, const RunOutcome& r, const std::vector<Channel>& header,
                       std::vector<std::string>& row);
/// Writes responses.csv and plots/daf_vs_speed.{gp,svg}; returns the report's Markdown
/// paragraph about them ("" without a girder).
std::string WriteResponseOutputs(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                 OutputDir& out, bool plots);

}  // namespace vbi

// approach_bump.hpp — the approach-bump study (a plug-in, study/study_plugin.hpp): the answer of an experiment whose profiles are bumps at
// the abutment: every profile the runs use is level (no feature: height 0) or ONE step or
// ramp feature on both paths (a settled approach: the deck stands h above the road; a
// settled approach slab: a ramp of height h over the slab length L, slope change h/L = 1/N).
// For such an experiment (at least three heights) `vbi run` also writes:
//   bump.csv              per run: vehicle, bump family, height, slope 1/N, speed, deck impact
//                         factor (peak tyre force on the deck / static − 1) and the girder DAFs
//                         per response at the governing sections;
//   max_bump_height.csv   vehicle, speed_mph, limit, max_height_in, bump, slope_1_in_N, note:
//                         the largest height whose deck impact factor stays at or under the
//                         limit (linear between the tested heights), for the limits 0.15, 0.33
//                         and 0.75 (the AASHTO LRFD dynamic load allowances for fatigue, all
//                         other limit states and deck joints, AASHTO LRFD Table 3.6.2.1-1), or
//                         those of `[approach_bump] limits`, on the deck impact factor or on a
//                         girder DAF − 1 (`[approach_bump] criterion`);
//   plots/bump_<vehicle>_<family>.svg   contours over (height, speed) of the deck impact
//                         factor and the moment, shear and deflection DAF.
#pragma once

#include <string>
#include <vector>

#include "vbi/core/output.hpp"
#include "vbi/study/study.hpp"
#include "vbi/study/study_plugin.hpp"

namespace vbi {

/// What the largest bump height is found for (`[approach_bump]`): the limits and what they bound.
struct BumpLimits {
  /// Impact-factor limits [-], ascending; default AASHTO LRFD Table 3.6.2.1-1 (15 %, 33 %, 75 %).
  std::vector<double> limits = {0.15, 0.33, 0.75};
  /// "deck_impact" (peak tyre force on the deck / static − 1) or a girder response whose DAF − 1
  /// at its governing section is bounded: "deflection", "moment", "shear", "reaction".
  std::string criterion = "deck_impact";
};

/// Whether the experiment's runs form an approach-bump study (see above).
bool IsApproachBumpStudy(const StudyModel& m);
/// Writes the files above when IsApproachBumpStudy; returns the report's Markdown. When the
/// runs' profiles hold a step or ramp among other features (a settled approach on an iso8608
/// road), the Markdown says why no bump tables are written; otherwise "".
std::string WriteApproachBumpOutputs(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                     OutputDir& out, bool plots, const BumpLimits& limits = {});

/// The study (study/study_plugin.hpp): in every experiment, writing when IsApproachBumpStudy.
std::unique_ptr<Study> MakeApproachBumpStudy();

}  // namespace vbi

// envelope_output.hpp — the envelopes of the girder responses of a study (`vbi run`):
//   envelopes.csv   every run × response (deflection, moment, shear, reaction) × location
//       (gauges, the bridge's sections — `[sections] every` makes them dense — and the
//       supports): its deck station, the largest and smallest value of the run
//       (dynamic_max, dynamic_min) and of its static crawl (static_max, static_min), and the
//       DAF at that location (peak / static peak in the governing sense, observe/responses.hpp);
//       the unit of the values in the `unit` column.
//   plots/envelopes.svg  the envelope over all runs of the study along the deck: one panel per
//       response, dynamic max/min over the static max/min (the reactions as points).
#pragma once

#include <string>
#include <vector>

#include "vbi/core/output.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

/// Writes envelopes.csv (and, with `plots`, plots/envelopes.{gp,svg}); returns the report's
/// Markdown paragraph about them ("" without a girder).
std::string WriteEnvelopes(const StudyModel& m, const std::vector<RunOutcome>& runs, OutputDir& out, bool plots);

}  // namespace vbi

// study_plots.hpp — the plots of a study (`plots/` of `vbi run`), written as ONE gnuplot
// script over decimated data and rendered by ONE gnuplot process:
//   plots/data/<run>.csv        the run's history decimated to about kPlotPoints rows (the
//                               minimum and the maximum of every column per bucket of rows,
//                               in their order, so no peak is lost), plus the static-crawl
//                               deflection at each gauge (<gauge>_static_<unit>);
//                               the full histories stay in runs/<run>.csv
//   plots/peak_force_vs_speed.dat
//   plots/plots.gp              the script (`cd plots && gnuplot plots.gp` redraws them all)
//   plots/<run>_forces.svg, _gauges.svg, _axle_frame.svg, _suspension_loops.svg,
//   plots/peak_force_vs_speed.svg, and the same as .png when asked ([report] png = true)
// Text is not enhanced (an underscore is an underscore: "S1_04L").
#pragma once

#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "vbi/study/study.hpp"

namespace vbi {

/// Rows per decimated curve (a plot of ~1000 px width needs no more).
inline constexpr int kPlotPoints = 2000;

/// Writes the per-run plot data of `plotted` (run names), the speed plot's data and the
/// script into `dir`, then runs gnuplot once. Returns "" on success, else the reason the
/// plots were not drawn (the script and data are written in any case).
std::string WriteStudyPlots(const StudyModel& m, const std::vector<RunOutcome>& runs,
                            const std::vector<std::string>& plotted, bool png,
                            const std::filesystem::path& dir);

/// The same, gnuplot running in the background: the files are written when it returns, the
/// future gives the reason the plots were not drawn ("" when they were).
std::future<std::string> StartStudyPlots(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                         const std::vector<std::string>& plotted, bool png,
                                         const std::filesystem::path& dir);

/// `h` decimated to about `points` rows: per bucket of rows two rows, the first at the
/// bucket's first time/station (the channels of time and station), the second at its last;
/// every other channel gets its bucket minimum and maximum, in the order they occur. Every
/// channel's global extremes survive exactly. Fewer rows than `points`: `h` as it is.
TimeHistory DecimateHistory(const TimeHistory& h, int points);
/// DecimateHistory written as CSV in the output units `u`.
void WriteDecimatedHistory(const TimeHistory& h, int points, const OutputUnits& u, std::ostream& os);

}  // namespace vbi

// study_output.hpp — everything `vbi run` writes for an experiment, in the experiment's output
// units (core/output_units.hpp: US as below, or SI: _m, _mm, _kN, _kNm, _kmh, _m_s2):
//   runs/<run>.csv      time series: t_s, front_station_ft, W<tyre>_force_lbf, <gauge>_defl_in,
//                       S<link>_suspension_in (axle–frame relative displacement, + = extension)
//   summary.csv         one row per run (peaks, per-gauge amplification, per-wheel impact factor)
//   findings.csv        each finding of the source report beside the model's value
//   plots/*.svg         tyre force vs station over the profile, gauge deflections and
//                       axle–frame displacements vs time, peak force vs speed (gnuplot)
//   report.md           the report tying them together
//   model/              the input files as written, the overlay applied and the effective
//                       model (model_record.hpp): `vbi run model/effective/<experiment>.toml`
//                       reproduces the result
#pragma once

#include <mutex>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "vbi/core/output.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

/// Value of a finding's metric for the model and runs (NaN when not computable).
double FindingValue(const StudyModel& m, const std::vector<RunOutcome>& runs, const FindingSpec& f);

/// Writes the files above into `out` (not committed); progress and notes go to `console`.
void WriteStudy(const StudyModel& m, const std::vector<RunOutcome>& runs, OutputDir& out,
                std::ostream& console);

/// What a run leaves behind as it ends (RunStudy's `finish`): its time series
/// (runs/<name>.csv, when the experiment writes them) is written at once, and its history is
/// dropped unless the report reads it after all runs (the runs it shows, for the decay table
/// and the plots; every run with `[report] plots = "all"`). A sweep then holds the histories
/// of the runs in progress and the shown ones, not of every run. Safe to call from several
/// worker threads at once (one run each); WriteStudy then writes the rest.
class RunFinisher {
 public:
  RunFinisher(const StudyModel& m, OutputDir& out);
  void operator()(RunOutcome& r) const;

 private:
  const StudyModel& m_;
  OutputDir& out_;
  std::set<std::string> keep_;  // runs whose history the report reads at the end
  mutable std::mutex mu_;       // around creating files in the output folder
};

/// The summary.csv header and one row in the experiment's output units (shared with tests and
/// the regression answer file).
std::vector<std::string> SummaryHeader(const StudyModel& m);
std::vector<std::string> SummaryRow(const StudyModel& m, const RunOutcome& r);
}  // namespace vbi

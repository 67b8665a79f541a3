// run_metrics.hpp — the numbers a bridge engineer reads off one crossing: peak tyre force
// over static (overall and while on the deck), per-wheel impact factor, peak girder
// deflection per gauge and its dynamic amplification over the static crawl (the same
// static axle loads moved slowly over the girder), and peak axle–frame displacement.
#pragma once

#include <string>
#include <vector>

#include "vbi/coupling/crossing.hpp"

namespace vbi {

/// SI throughout; writers convert (summary.csv: report/study_output.cpp).
struct RunMetrics {
  double peak_wheel_force_ratio = 0;  ///< max over tyres and time of P/P_s [-]
  double peak_wheel_force = 0;        ///< the force at that peak [N]
  std::string peak_wheel;             ///< tyre of the peak
  double peak_wheel_station = 0;      ///< its station at the peak [m]
  double peak_deck_force_ratio = 0;   ///< max P/P_s while the tyre is on the deck [-]
  double peak_deflection = 0;         ///< max downward deflection over gauges [m]
  std::string peak_gauge;
  double peak_axle_frame = 0;         ///< max |axle–frame relative displacement| [m]
  std::vector<double> wheel_impact;   ///< per tyre: max(P/P_s) − 1 [-]
  std::vector<double> wheel_deck_impact;  ///< per tyre: max(P/P_s) − 1 while on the deck [-]
  std::vector<double> gauge_peak;     ///< per gauge: max downward deflection [m]
  std::vector<double> gauge_static;   ///< per gauge: max static-crawl deflection [m]
  std::vector<double> gauge_daf;      ///< per gauge: dynamic amplification peak/static [-]
};

/// Computes the metrics of a time history recorded by CrossingRecorder for crossing `c`.
RunMetrics ComputeRunMetrics(const Crossing& c, const TimeHistory& h);

/// Static-crawl deflection at each gauge [m] for the first axle at station `front` (the static
/// tyre loads, times the girder load fraction, on the deck).
class StaticCrawl {
 public:
  explicit StaticCrawl(const Crossing& c);
  std::vector<double> Deflections(double front) const;

 private:
  const Crossing& c_;
  std::vector<Eigen::VectorXd> gauge_influence_;  // K⁻¹ N_gᵀ (Maxwell: deflection at g per load)
  Eigen::VectorXd Ps_;
};

}  // namespace vbi

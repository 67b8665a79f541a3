// run_metrics.hpp — the numbers a bridge engineer reads off one crossing: peak tyre force
// over static (overall and while on the deck), per-wheel impact factor, peak girder
// deflection per gauge and its dynamic amplification over the static crawl (the same
// static axle loads moved slowly over the girder), and peak axle–frame displacement.
#pragma once

#include <memory>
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

/// Static influence of the girder at its gauges: per gauge K⁻¹ N_gᵀ (Maxwell: the deflection
/// at the gauge per unit load at any coordinate). One factorisation of K, computed once per
/// model (StudyModel::gauge_influence) and shared by every run's metrics and plots.
class GaugeInfluence {
 public:
  GaugeInfluence(const Structure& bridge, const std::vector<double>& gauge_stations);
  const std::vector<double>& stations() const { return stations_; }
  /// Deflection at gauge g [m] per newton at the girder point whose shape row is `r`.
  double At(std::size_t g, const ShapeRow& r) const;
  std::size_t size() const { return influence_.size(); }

 private:
  std::vector<double> stations_;
  std::vector<Eigen::VectorXd> influence_;
};

/// Computes the metrics of a time history recorded by CrossingRecorder for crossing `c`;
/// `influence` (of c's bridge at c's gauges) is computed here when not given.
RunMetrics ComputeRunMetrics(const Crossing& c, const TimeHistory& h,
                             const GaugeInfluence* influence = nullptr);

/// Static-crawl deflection at each gauge [m] for the first axle at station `front` (the static
/// tyre loads, times the girder load fraction, on the deck).
class StaticCrawl {
 public:
  /// `influence` must be of c's bridge at c's gauge stations (it is computed when null) and
  /// outlive the crawl.
  explicit StaticCrawl(const Crossing& c, const GaugeInfluence* influence = nullptr);
  std::vector<double> Deflections(double front) const;

 private:
  const Crossing& c_;
  std::unique_ptr<GaugeInfluence> own_;
  const GaugeInfluence* influence_ = nullptr;
  Eigen::VectorXd Ps_;
};

}  // namespace vbi

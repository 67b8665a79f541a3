// responses.hpp — per response and location, the peak of a run, the peak of its static crawl
// and the dynamic amplification DAF = peak dynamic / peak static (impact factor = DAF − 1).
//
// Responses: deflection [m, down], bending moment [N·m, sagging +], shear [N], support
// reaction [N, up] and deck acceleration [m/s²] at the gauges, the bridge's sections and the
// supports (the run's response columns, CrossingRecorder). The static crawl is the same
// vehicle's static tyre loads (× girder load fraction) at each recorded position of the run,
// solved statically on the FULL FE girder (K u = f: exact statics also for the modal form).
// Sign: the governing sign of a response at a location is that of the larger |extreme| of its
// static crawl (hogging over a pier, sagging at midspan); both peaks are taken in that sense,
// so DAF > 0. Acceleration has no static value: its DAF is NaN and its peak is max |a|.
#pragma once

#include <string>
#include <vector>

#include "vbi/coupling/crossing.hpp"

namespace vbi {

struct ResponsePeak {
  std::string response;       ///< deflection | moment | shear | reaction | acceleration
  std::string location;       ///< gauge, section ("P1 left" for a side of a pier) or support
  OutQty quantity = OutQty::kDisplacement;  ///< of the peaks (SI): displacement, moment, large force, acceleration
  double peak_dynamic = 0;    ///< signed peak of the run, in the governing sense
  double peak_static = 0;     ///< signed peak of the static crawl (0 for acceleration)
  double daf = 0;             ///< |peak_dynamic| / |peak_static| in the governing sense (NaN if no static)
  /// The envelope: largest and smallest value of the run and of its static crawl (signed;
  /// NaN for a run without rows; the static ones 0 for acceleration).
  double dynamic_max = 0, dynamic_min = 0, static_max = 0, static_min = 0;
  double station = 0;         ///< deck station of the location [m]
};

struct ResponseMetrics {
  std::vector<ResponsePeak> peaks;
  /// The governing location of a response: where the run's |peak| is largest (the design
  /// value; its DAF is that location's); nullptr if the run has none.
  const ResponsePeak* Governing(const std::string& response) const;
  /// The location of the largest |static-crawl peak| (acceleration: the largest |peak|): a
  /// choice that does not depend on the dynamics (a Monte Carlo study compares its samples there).
  const ResponsePeak* GoverningStatic(const std::string& response) const;
  /// A response at a location; nullptr if absent.
  const ResponsePeak* Find(const std::string& response, const std::string& location) const;
};

/// deflection, moment, shear, reaction, acceleration (in that order).
const std::vector<std::string>& ResponseNames();
/// The output quantity of a response's values: displacement, moment, large force (shear,
/// reaction), acceleration.
OutQty ResponseQuantity(const std::string& response);

/// Metrics of a history recorded with Crossing::responses set (throws SolverError if the
/// response columns are missing).
ResponseMetrics ComputeResponseMetrics(const Crossing& c, const TimeHistory& h);

}  // namespace vbi

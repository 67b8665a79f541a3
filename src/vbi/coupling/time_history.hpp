// time_history.hpp — the time history of one crossing: typed channels with SI values.
//
// Each channel has a name stem and the kind of quantity it holds; the values are SI (s, m, N,
// N·m, m/s², and plain numbers for states). Only writers choose a unit system: the column of a
// channel is `OutputUnits::Column(stem, quantity)` (`G1_defl_in` | `G1_defl_mm`, `t_s`,
// `S1R_slip`) and its values `OutputUnits::FromSi(quantity, v)`.
//
// Stems as the recorder (crossing.hpp) makes them:
//   t, front_station                                time [s], station of the first axle [m]
//   W<tyre>_force, W<tyre>_nonuniformity            tyre force, wheel non-uniformity force [N]
//   <gauge>_defl, <gauge>_reading                   girder deflection, instrument reading [m, down]
//   S<link>_<kind>                                  link extension (axle–frame) [m, + = rebound]
//   S<link>_friction, S<link>_slip, S<link>_bumpstop  link-law force [N] and state [-]
//   <loc>_moment, _shear(_left|_right), _accel, <support>_reaction   girder responses
// Consumers find the recorder's channels through HistoryLayout (per tyre, gauge, link, law),
// never by position or by a column name with a unit in it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vbi/core/output_units.hpp"

namespace vbi {

/// One recorded channel.
struct Channel {
  std::string stem;                 ///< the output column without its unit ("W1R_force")
  OutQty quantity = OutQty::kNone;  ///< fixes the SI unit of the values and the output column
  bool operator==(const Channel&) const = default;
};

/// Where the recorder put each channel of a crossing: indices into TimeHistory::channels, one
/// per tyre, gauge, link or link law of the crossing; −1 where that one has no such channel.
struct HistoryLayout {
  int time = -1, front_station = -1;
  std::vector<int> tyre_force;           ///< per tyre
  std::vector<int> gauge_deflection;     ///< per gauge
  std::vector<int> link_extension;       ///< per link
  std::vector<int> law_force;            ///< per link law (VehicleModel::link_laws() order)
  std::vector<int> law_state;            ///< per link law (−1: a bump stop has no state column)
  std::vector<int> wheel_nonuniformity;  ///< per tyre (−1: a uniform wheel)
  std::vector<int> gauge_reading;        ///< per gauge (−1: an ideal gauge)
  int first_response = -1;               ///< first girder-response channel (−1: none)
};

/// Time history: one row per output time, one value per channel, SI.
struct TimeHistory {
  std::vector<Channel> channels;
  std::vector<double> data;  ///< row-major, SI
  HistoryLayout layout;      ///< filled by the recorder

  int ncols() const { return static_cast<int>(channels.size()); }
  int nrows() const { return channels.empty() ? 0 : static_cast<int>(data.size() / channels.size()); }
  double at(int row, int col) const { return data[static_cast<std::size_t>(row) * channels.size() + static_cast<std::size_t>(col)]; }
  double& at(int row, int col) { return data[static_cast<std::size_t>(row) * channels.size() + static_cast<std::size_t>(col)]; }
  /// Appends a channel (before any row is recorded); returns its index.
  int Add(std::string stem, OutQty q);
  /// Index of the channel with this stem; −1 if absent.
  int Find(std::string_view stem) const;
  /// Column names in the unit system `u`.
  std::vector<std::string> ColumnNames(const OutputUnits& u) const;
  /// Time of the last row [s] (0 without rows).
  double end_time() const;
};

}  // namespace vbi

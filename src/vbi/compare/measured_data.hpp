// measured_data.hpp — measured time histories (gauge, tyre-force, axle–frame records) read
// from CSV and converted to SI, ready to be compared with a simulation.
//
// Format (docs/diagnose.md, issue 6): CSV with one header row; `#` lines before it are
// free-form metadata (kept). The first column is the time: `t` or `time` (seconds), `t_<unit>`
// (`t_s`, `t_ms`) or `t[<unit>]` (`t[ms]`). Every other column is one channel of the model
// (channels.hpp), written in one of three forms:
//   <id>_<quantity>_<unit>   as `vbi run` writes it: G1_defl_in, W1R_force_lbf,
//                            S1R_suspension_in, front_station_ft, W1_force_kN
//   <id>[<unit>]             G1[mm], W1R[kN], S1[cm], front_station[m]
//   <id>                     bare id in SI: G1 [m], W1R [N], S1 [m]
// Units are any of the project's unit expressions (units.hpp) of the channel's dimension
// (force for W…, length for the rest). Times must strictly increase; every value must be a
// finite number. A file written by `vbi run` (runs/<run>.csv) is valid input: its columns of
// model-internal quantities (link friction forces and slip states, bump-stop forces, wheel
// non-uniformity forces: <id>_friction_lbf, <id>_slip, <id>_bumpstop_lbf,
// <id>_nonuniformity_lbf) and its girder-response columns (<id>_moment_kipft, _shear_kip,
// _accel_g, _reaction_kip, <section>_defl_in; in SI _kNm, _kN, _m_s2, _mm) are skipped and
// listed in `skipped`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vbi/compare/channels.hpp"

namespace vbi {

/// One measured channel in SI.
struct MeasuredChannel {
  std::string id;      ///< canonical channel id ("G1", "W1R", "W1", "S1")
  std::string header;  ///< the column name as written
  ChannelKind kind = ChannelKind::kGauge;
  double unit_to_si = 1;       ///< SI value of one unit of the file's column
  std::vector<double> values;  ///< SI (N or m), one per row
};

/// A measured record: time, optional position, channels; all SI.
struct MeasuredData {
  std::string file;
  std::vector<std::string> metadata;  ///< `#` lines before the header, without the `#`
  std::vector<int> lines;             ///< source line of each row
  std::vector<double> t;              ///< [s], strictly increasing
  std::optional<std::vector<double>> front_station;  ///< [m], when the file has a position column
  std::vector<MeasuredChannel> channels;             ///< in file order, position excluded
  std::vector<std::string> skipped;  ///< model-internal recorder columns left out (S1R_friction_lbf, S1R_slip, ...)
  std::vector<std::string> ids() const;
  const MeasuredChannel* Find(std::string_view id) const;
};

/// Parses measured CSV text for a model; `name` is used in messages. Throws InputError listing
/// every problem with file, line and column (missing values, NaN/inf, unsorted or repeated
/// times, unknown channels with the model's valid ones, unknown or wrong-dimension units,
/// no time column, ragged rows).
MeasuredData ParseMeasuredData(std::string_view text, const std::string& name,
                               const ModelChannels& model);

/// Reads a measured CSV file (see ParseMeasuredData).
/// Checks that a record can be compared with a simulation (vbi diagnose): at least
/// kMinComparedSamples rows, no constant channel (an all-zero or stuck channel has nothing to
/// compare and made its NRMSE NaN), and every value within what the channel can physically be
/// (|deflection, axle–frame| ≤ 10 m, |force| ≤ 1e7 N: a 1e308 value once gave NRMSE 0 → 0).
/// Throws InputError naming file, line and column of every problem.
inline constexpr int kMinComparedSamples = 16;
void CheckComparable(const MeasuredData& d);

MeasuredData ReadMeasuredData(const std::filesystem::path& path, const ModelChannels& model);

}  // namespace vbi

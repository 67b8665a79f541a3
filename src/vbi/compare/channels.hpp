// channels.hpp — the channels a model can be compared on, and the simulated SI signal of each.
//
// Channel ids are those of the `vbi run` time-history columns without their quantity and
// unit (coupling/time_history.hpp, CrossingRecorder):
//   W<tyre>         tyre force [N]                       channel W<tyre>_force      (W1R)
//   W<axle>         sum of the axle's tyre forces [N]    W1 = W1R + W1L
//   <gauge>         girder deflection at a gauge [m]     channel <gauge>_defl       (G1)
//   S<link>         link extension [m], + = extension    channel S<link>_<kind>     (S1R, S23L)
//   S<axle>         mean of the axle's suspension links  S1 = (S1R + S1L)/2; a tandem's walking
//                   beam corners are named after the tandem (S23R, S23L → S23)
//   front_station   station of the first axle [m]        channel front_station
// The axle of a tyre or suspension link is its name without the side letter R or L ("1R" → "1").
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"

namespace vbi {

class VehicleModel;

enum class ChannelKind { kTyreForce, kAxleForce, kGauge, kLink, kAxleLink, kPosition };

/// One channel the model offers.
struct ChannelDef {
  std::string id;        ///< "W1R", "W1", "G1", "S1R", "S1", "Sfifth_wheel", "front_station"
  ChannelKind kind = ChannelKind::kGauge;
  Dim dim;               ///< force or length
  std::string quantity;  ///< the word of its recorder column: force, defl, suspension, hitch ("" for front_station)
  std::vector<std::string> sources;  ///< stems of the recorder channels it is made of (SI)
  bool mean = false;     ///< combine the sources by their mean (S<axle>), else by their sum
  /// Expected unit, for messages: "a force (N, kN, lbf)" / "a length (m, mm, in)".
  std::string ExpectedUnit() const;
};

/// The channels of one model (vehicle tyres and links, bridge gauges).
class ModelChannels {
 public:
  /// tyres: tyre names ("1R"); links: (name, kind) ("1R", "suspension"); gauges: gauge names.
  ModelChannels(const std::vector<std::string>& tyres,
                const std::vector<std::pair<std::string, std::string>>& links,
                const std::vector<std::string>& gauges);
  /// From an assembled vehicle and the crossing's gauge names.
  static ModelChannels Of(const VehicleModel& v, const std::vector<std::string>& gauges);
  static ModelChannels Of(const Crossing& c) { return Of(*c.vehicle, c.gauge_names); }

  const std::vector<ChannelDef>& all() const { return defs_; }
  const ChannelDef* Find(std::string_view id) const;  ///< nullptr if the model has no such channel
  /// Every id, space separated, for error messages.
  std::string ListIds() const;

 private:
  std::vector<ChannelDef> defs_;
};

/// Axle of a tyre or a suspension link: the name without a trailing side letter R or L
/// ("1R" → "1", "23L" → "23"); "" when the name has no side letter.
std::string AxleOf(std::string_view name);

/// Simulated channels in SI on the simulation's own times.
struct SimulatedSeries {
  std::vector<double> t;              ///< [s]
  std::vector<double> front_station;  ///< station of the first axle [m]
  std::vector<std::string> ids;
  std::vector<ChannelKind> kinds;
  std::vector<std::vector<double>> values;  ///< per id, SI (N or m)
  int Index(std::string_view id) const;     ///< -1 if absent
};

/// Extracts the channels `ids` (each one of `m`) from a recorded (SI) time history and forms
/// the axle sums and means.
/// Throws InputError if an id is unknown or its columns are not in the history.
SimulatedSeries SimulatedChannels(const TimeHistory& h, const ModelChannels& m,
                                  const std::vector<std::string>& ids);

}  // namespace vbi

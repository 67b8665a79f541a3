// crossing.hpp — one vehicle crossing one bridge: the moving deflected profile.
//
// Stations s [m] run along the route; the bridge deck spans s_b ≤ s ≤ s_b + L. The
// vehicle's reference (first axle, x = 0) is at s_front(t) = s_0 + V t; a tyre at vehicle
// station x_i is at s_i = s_front − x_i. Each tyre rides on
//     r_i = z(s_i) − w(s_i − s_b, t)         (road profile up, girder deflection down)
// and its compressive force P_i = max(0, P_s,i + k_t (r_i − y_i) + c_t (ṙ_i − ẏ_i)),
// ṙ_i = V z'(s_i) − [N ẇ + V N' w] at the contact (the convective term V·w' included).
// The girder carries α·P_i at each tyre on the deck (α = girder load fraction) as a moving
// point load with consistent nodal loads Nᵀ α P_i.
//
// Coupling modes, so that the roughness and interaction effects are numbers:
//   coupled      tyres ride on the deflected deck, their forces load the girder (two-way);
//   forces-only  tyres ride on the undeflected profile, their dynamic forces load the girder;
//   one-way      tyres ride on the undeflected profile, the girder carries the static loads.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/girder_responses.hpp"
#include "vbi/bridge/structure.hpp"
#include "vbi/coupling/gauge_instrument.hpp"
#include "vbi/coupling/time_history.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

enum class Coupling { kCoupled, kOneWay, kForcesOnly };
Coupling ParseCoupling(const std::string& s);  ///< "coupled" | "one-way" | "forces-only"
std::string ToString(Coupling c);

/// Everything that defines one crossing (a pure function of these inputs).
struct Crossing {
  const VehicleModel* vehicle = nullptr;
  const Structure* bridge = nullptr;
  const RoadProfile* left = nullptr;   ///< profile of the left wheel path (enveloped)
  const RoadProfile* right = nullptr;  ///< profile of the right wheel path (enveloped)
  double speed = 0;           ///< V [m/s]
  double front_start = 0;     ///< s_0: station of the first axle at t = 0 [m]
  double bridge_start = 0;    ///< s_b: station of the deck's start [m]
  double duration = 0;        ///< simulated time [s]
  double load_fraction = 1;   ///< α: share of each tyre force carried by the girder [-]
  /// Per tyre, its own α (vehicles in lanes on a line girder: each lane's share); empty = every
  /// tyre `load_fraction`. Read through LoadFraction(i).
  std::vector<double> tyre_load_fraction;
  Coupling coupling = Coupling::kCoupled;
  std::vector<std::string> gauge_names;
  std::vector<double> gauge_stations;  ///< deck stations of the gauges [m from deck start]
  /// Per gauge, its instrument dynamics (GaugeSpec::instrument); empty, or one per gauge with
  /// std::nullopt for an ideal gauge. Only the recorder uses it (the `_reading_in` columns).
  std::vector<std::optional<GaugeInstrumentSpec>> gauge_instruments;
  /// Section-force recovery (bridge/girder_responses.hpp): when set, the recorder adds the
  /// response columns (moment, shear, reactions, deck acceleration; docs/bridge_responses.md).
  const GirderResponses* responses = nullptr;

  /// Lateral offset of the vehicle's centreline from the structure's reference line [m, + to
  /// the left of the direction of travel]; a tyre is at lateral_offset + its vehicle y.
  double lateral_offset = 0;

  /// α of tyre i [-]: tyre_load_fraction[i] when given, else load_fraction.
  double LoadFraction(int i) const {
    return tyre_load_fraction.empty() ? load_fraction : tyre_load_fraction[static_cast<std::size_t>(i)];
  }
  /// Station of tyre i at time t [m].
  double TyreStation(int i, double t) const;
  /// Lateral offset of tyre i on the deck [m] (the Structure's y).
  double TyreOffset(int i) const;
  /// Profile of tyre i's wheel path.
  const RoadProfile& PathOf(int i) const;
  /// Checks the set-up (speed > 0, vehicle starts off the deck, ...); throws InputError.
  void Validate() const;
  /// What the tyres roll over [m]: from the last tyre's station at t = 0 to the first tyre's
  /// at t = duration.
  std::pair<double, double> RolledStations() const;
};

/// The vehicle's state at t = 0, the one start of every integrator: at rest in static
/// equilibrium on the profile under its tyres. The vehicle starts off the deck, so its tyres
/// stand on the road heights z0_i = z(s_i(0)) alone, and with the link laws at rest
/// (friction and bump stops carry nothing at the start)
///     (K + Bᵀ K_t B) u0 = Bᵀ K_t z0,     P0 = P_s + K_t (z0 − B u0),
/// K_t = diag(k_t). A road level at 0 under every tyre (the Brushy Creek profiles) gives u0 = 0
/// and P0 = P_s exactly; a constant offset h gives the rigid lift by h and P0 = P_s, so a profile
/// shifted up or down by a constant changes no force (a measured profile need not start at 0).
struct InitialVehicleState {
  Eigen::VectorXd u;  ///< displacements from the static position on a level road [SI]
  Eigen::VectorXd P;  ///< tyre forces [N]
};
InitialVehicleState InitialState(const Crossing& c);

/// Records a crossing into a TimeHistory (coupling/time_history.hpp): channel layout and the
/// conversion of a state to one row, shared by all integrators. Values are SI.
/// Gauges with an instrument (Crossing::gauge_instruments) also get a `<gauge>_reading`
/// channel, the deflection filtered by the instrument (GaugeInstrument: exact for a deflection
/// linear between rows, from rest at the first row's static reading); these channels come
/// after every other vehicle and gauge channel, so no other channel moves.
/// With Crossing::responses set, the response channels follow (after the readings): per gauge
/// `<g>_moment`, `<g>_shear`, `<g>_accel`; per section `<s>_defl`, `<s>_moment`, `<s>_shear`
/// (at an interior support `<s>_shear_left` and `<s>_shear_right`), `<s>_accel`; per support
/// `<support>_reaction`. Sagging moment positive, V = dM/dx, deflection and acceleration down,
/// reactions up. The layout of the history (HistoryLayout) says where each channel is.
class CrossingRecorder {
 public:
  explicit CrossingRecorder(const Crossing& c);
  /// Appends one row: tyre forces P [N], vehicle coordinates u [SI], girder coordinates w,
  /// and, for vehicles that have them, the link-law forces [N] and states (VehicleModel::
  /// link_laws() order) and the wheels' non-uniformity forces [N] (one per tyre).
  void Record(double t, const Eigen::VectorXd& P, const Eigen::VectorXd& u,
              const Eigen::VectorXd& w, const Eigen::VectorXd& law_forces = {},
              const Eigen::VectorXd& law_states = {}, const Eigen::VectorXd& wheel_forces = {},
              const Eigen::VectorXd& wdot = {}, const Eigen::VectorXd& wddot = {});
  /// Girder velocity and acceleration are needed (and must be passed to Record) only when the
  /// crossing has responses.
  bool needs_girder_rates() const { return resp_ != nullptr; }
  TimeHistory Take() { return std::move(h_); }
  /// Where each channel is (also in the history it makes).
  const HistoryLayout& layout() const { return h_.layout; }

 private:
  const Crossing& c_;
  TimeHistory h_;
  std::vector<ShapeRow> gauge_rows_;
  // Instrumented gauges: the gauge's index and its filter state.
  std::vector<std::size_t> instrument_gauge_;
  std::vector<GaugeInstrument> instruments_;
  std::vector<double> defl_;  // this row's gauge deflections [m]
  double t_prev_ = 0.0;       // time of the previous row [s]
  long long rows_ = 0;        // rows recorded
  // Responses: recovery over gauges + sections (gauges first), per-row scratch.
  const GirderResponses* resp_ = nullptr;
  std::unique_ptr<GirderResponses> gauge_resp_;  // gauges then the model's sections
  std::vector<PointForce> loads_;
  GirderResponseValues svals_;
  Eigen::VectorXd Ps_;
};

}  // namespace vbi

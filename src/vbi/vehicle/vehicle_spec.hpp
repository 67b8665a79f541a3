// vehicle_spec.hpp — a vehicle as its data file describes it (plain values, SI), and the
// builder that turns it into a VehicleModel. Elements:
//   body    a rigid sprung body (bounce, and optionally roll and pitch)
//   axle    a single axle under a body: two independent wheels (the report's models), or a
//           solid axle (bounce + roll); a suspension spring–dashpot and a tyre per side
//   tandem  two axles on walking beams, one beam per side, pivoting under the body (report
//           eqs 4.41–4.44; ch. 9: the beam carries the mass of the connecting member)
//   hitch   a fifth wheel: a stiff spring between a point of the front body and the same point
//           of the rear body (eqs 4.18–4.19), carrying the kingpin load statically
// Masses and centres of gravity of the sprung bodies follow from the static loads: a body's
// weight is what its supports carry (axle loads less unsprung weight, plus or minus hitch
// loads), its c.g. the centroid of those support forces. The model keeps the file's wheel
// loads as its static tyre loads (VehicleModel: the part of them that springs alone would
// split otherwise — four corners of a body in roll, left and right tandem beams pivoting at
// different stations — is carried by spring preloads, which motion about equilibrium never
// sees).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

/// A damping value: a coefficient [N·s/m] or a ratio of critical [-].
struct DampingValue {
  bool is_ratio = true;
  double value = 0;
  /// Coefficient for stiffness k [N/m] and mass m [kg]: ratio·2√(k m), or the coefficient.
  double Coefficient(double k, double m) const;
};

struct BodySpec {
  std::string name;
  std::vector<BodyDof> dofs;
  double roll_radius_of_gyration = 0;   ///< [m]; needed for the roll dof
  double pitch_radius_of_gyration = 0;  ///< [m]; needed for the pitch dof
};

/// Suspension and tyre data shared by axles and tandems (per side).
struct CornerSpec {
  double suspension_stiffness = 0;  ///< k_s per side [N/m]
  DampingValue suspension_damping;  ///< per side
  double tyre_stiffness = 0;        ///< k_t per tyre [N/m]
  DampingValue tyre_damping;
  int tyres_per_side = 1;           ///< tyres of one wheel position (dual = 2): the side's K_t = k_t × this
  /// Nonlinear laws of each suspension spring (side): [axle.friction], [axle.bump_stop]
  std::vector<std::shared_ptr<const LinkLaw>> laws;
  WheelNonuniformity nonuniformity; ///< every wheel of the element: [axle.nonuniformity]
  double nonuniformity_phase_left = 0;  ///< φ of the left wheels [rad] (nonuniformity.phase: right)
};

struct AxleSpec {
  std::string name, body;
  double position = 0;       ///< x in vehicle axes [m], positive rearward
  double track = 0;          ///< [m]
  double static_right = 0;   ///< static wheel load, right side [N]
  double static_left = 0;    ///< static wheel load, left side [N]
  double unsprung_mass = 0;  ///< whole axle [kg]
  bool solid = false;        ///< solid axle (bounce + roll) instead of independent wheels
  double axle_roll_radius_of_gyration = 0;  ///< solid axle [m]; default track/2
  CornerSpec corner;
};

struct TandemSpec {
  std::string name, body;
  std::array<std::string, 2> axle_names;
  std::array<double, 2> positions{};        ///< x of the two axles [m]
  double track = 0;
  std::array<double, 2> static_right{}, static_left{};  ///< wheel loads [N]
  std::array<double, 2> unsprung_masses{};  ///< whole axles [kg]
  double member_mass = 0;  ///< connecting member (walking beam) per side [kg]
  CornerSpec corner;
};

struct HitchSpec {
  std::string name, front_body, rear_body;
  double position = 0;     ///< x of the kingpin [m]
  double stiffness = 0;    ///< K_s [N/m]
  double damping = 0;      ///< [N·s/m]
  double static_load = 0;  ///< kingpin load: rear body weight carried by the front body [N]
};

struct VehicleSpec {
  std::string name, vehicle_class, description;
  std::vector<BodySpec> bodies;
  std::vector<AxleSpec> axles;
  std::vector<TandemSpec> tandems;
  std::vector<HitchSpec> hitches;
};

/// Builds the model. Throws InputError naming the vehicle and element for physics problems
/// (a body nothing supports, a tandem whose pivot falls outside its axles, ...).
VehicleModel BuildVehicle(const VehicleSpec& spec);

}  // namespace vbi

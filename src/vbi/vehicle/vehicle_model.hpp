// vehicle_model.hpp — the generic vehicle engine. A vehicle is a set of rigid bodies
// (each with any of bounce, roll, pitch), spring–dashpot links between points of bodies
// (suspensions; later hitches and walking beams), and tyres linking a body point to the
// road. No class-specific equations: every truck is a data file (vehicles/*.toml).
//
// Axes and signs (report 108-1F, Fig 9): x longitudinal, positive REARWARD from the
// vehicle's reference point (its first axle); y lateral, positive to the LEFT; vertical
// displacement positive UPWARD. A body point at (x, y) moves by
//     D = Y + y·φx + (x − x_cg)·φz        (bounce Y, roll φx, pitch φz, small angles)
// which is eqs 4.1–4.4 (front corner X1 ahead of the c.g.: D1R = Y0 − (W1/2)φx − X1 φz).
// Generalized coordinates u are measured from static equilibrium on a flat road, so the
// equations are M ü + C u̇ + K u = Σ_i b_i (P_i − P_static,i), with P_i the tyre's
// compressive force (no tension) and b_i the row mapping u to the tyre point's motion.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "vbi/vehicle/link_law.hpp"
#include "vbi/vehicle/link_laws.hpp"

namespace vbi {

/// Degrees of freedom a body may have.
enum class BodyDof { kBounce, kRoll, kPitch };

/// A rigid body: mass, inertias and c.g. position, with its chosen degrees of freedom.
struct RigidBody {
  std::string name;
  double mass = 0;          ///< [kg]
  double roll_inertia = 0;  ///< I_x about the longitudinal axis through the c.g. [kg·m²]
  double pitch_inertia = 0; ///< I_z (report notation) about the lateral axis [kg·m²]
  double x_cg = 0;          ///< c.g. station in vehicle axes [m]
  double y_cg = 0;          ///< c.g. lateral position [m]
  std::vector<BodyDof> dofs;
  /// Index of each dof in the vehicle's coordinate vector (-1 if absent): bounce, roll, pitch.
  int index[3] = {-1, -1, -1};
};

/// A point of a body (vehicle axes).
struct BodyPoint {
  int body = -1;
  double x = 0, y = 0;  ///< [m]
};

/// A spring–dashpot pair between two body points (a suspension, a hitch spring), with
/// optional nonlinear laws in parallel (link_law.hpp). Its extension is D(a) − D(b) (from
/// static equilibrium); force = k·ext + c·ext_dot (+ its laws' forces), pulling the points
/// together.
struct Link {
  std::string name;
  std::string kind;     ///< "suspension", "hitch", ...
  BodyPoint a, b;       ///< a is the upper (frame) point, b the lower (axle) point
  double stiffness = 0; ///< [N/m]
  double damping = 0;   ///< [N·s/m]
  /// Nonlinear laws in parallel (friction before bump stops), shared by copies of the model.
  std::vector<std::shared_ptr<const LinkLaw>> laws;
  bool linear() const { return laws.empty(); }
};

/// One nonlinear law acting on one link: the unknown forces of a step besides the tyres'.
struct LinkLawInstance {
  const LinkLaw* law = nullptr;  ///< owned by the link
  int link = -1;                 ///< index into VehicleModel::links()
};

/// A tyre: spring–dashpot between a body point and the road, compression only.
struct Tyre {
  std::string name;      ///< e.g. "1R"
  std::string path;      ///< wheel path: "left" or "right"
  BodyPoint point;
  double stiffness = 0;  ///< [N/m] (all tyres of the wheel position together)
  double damping = 0;    ///< [N·s/m]
  /// Static compressive force on a flat road [N]: given (> 0, e.g. a measured wheel load) or
  /// 0 to have the model compute it from static equilibrium.
  double static_load = 0;
  WheelNonuniformity nonuniformity;  ///< once-per-revolution radial force (none by default)
};

/// An assembled vehicle: data (bodies, links, tyres) and its matrices.
class VehicleModel {
 public:
  VehicleModel(std::string name, std::vector<RigidBody> bodies, std::vector<Link> links,
               std::vector<Tyre> tyres);

  const std::string& name() const { return name_; }
  /// The report's vehicle class ("I".."V") as the file says, or empty.
  const std::string& vehicle_class() const { return class_; }
  void set_vehicle_class(std::string c) { class_ = std::move(c); }
  int ndof() const { return ndof_; }
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Tyre>& tyres() const { return tyres_; }
  int ntyres() const { return static_cast<int>(tyres_.size()); }

  /// Mass, damping, stiffness of the links only (tyres are external forces) [SI].
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::MatrixXd& K() const { return K_; }
  /// Row i: tyre i's point motion = B.row(i)·u. Tyre force enters as Bᵀ (P − P_static).
  const Eigen::MatrixXd& B() const { return B_; }
  /// Row l: link l's extension = L.row(l)·u (axle–frame relative displacement).
  const Eigen::MatrixXd& LinkRows() const { return Lrows_; }
  /// The nonlinear laws of the links, in link order (friction before bump stop of a link).
  /// Empty for a linear vehicle.
  const std::vector<LinkLawInstance>& link_laws() const { return laws_; }
  /// True when some tyre has a non-uniform wheel.
  bool has_nonuniformity() const;
  /// Static compressive tyre forces on a flat road [N].
  Eigen::VectorXd StaticTyreLoads() const;
  /// Static equilibrium coordinates under gravity measured from the unloaded springs [m, rad].
  const Eigen::VectorXd& static_sag() const { return sag_; }
  /// Name of each coordinate ("body.bounce", "1R.bounce").
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  /// Row vector mapping u to the vertical motion of a body point.
  Eigen::RowVectorXd PointRow(const BodyPoint& p) const;
  /// The same vehicle with every tyre stiffness times `factor` and its damping times √factor
  /// (the same ratio of critical). Report 108-1F ch. 9: 4000 lbf/in at ≤ 30 mph, 4500 at 60 mph.
  VehicleModel WithTyreStiffnessFactor(double factor) const;
  /// Undamped natural frequencies of the vehicle on rigid ground (tyres as springs) [Hz].
  Eigen::VectorXd NaturalFrequenciesHz() const;

 private:
  std::string name_, class_;
  std::vector<RigidBody> bodies_;
  std::vector<Link> links_;
  std::vector<Tyre> tyres_;
  std::vector<LinkLawInstance> laws_;
  int ndof_ = 0;
  std::vector<std::string> dof_names_;
  Eigen::MatrixXd M_, C_, K_, B_, Lrows_;
  Eigen::VectorXd sag_;
};

}  // namespace vbi

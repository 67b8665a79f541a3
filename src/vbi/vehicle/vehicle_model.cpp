#include "vbi/vehicle/vehicle_model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {

VehicleModel::VehicleModel(std::string name, std::vector<RigidBody> bodies, std::vector<Link> links,
                           std::vector<Tyre> tyres)
    : name_(std::move(name)), bodies_(std::move(bodies)), links_(std::move(links)),
      tyres_(std::move(tyres)) {
  // Number the coordinates body by body.
  static const char* kDofName[3] = {"bounce", "roll", "pitch"};
  for (auto& b : bodies_) {
    b.index[0] = b.index[1] = b.index[2] = -1;
    for (BodyDof d : b.dofs) {
      int k = static_cast<int>(d);
      VBI_CHECK(b.index[k] < 0, "duplicate dof in body " + b.name);
      b.index[k] = ndof_++;
      dof_names_.push_back(b.name + "." + kDofName[k]);
    }
  }
  M_ = Eigen::MatrixXd::Zero(ndof_, ndof_);
  for (const auto& b : bodies_) {
    if (b.index[0] >= 0) M_(b.index[0], b.index[0]) = b.mass;
    if (b.index[1] >= 0) M_(b.index[1], b.index[1]) = b.roll_inertia;
    if (b.index[2] >= 0) M_(b.index[2], b.index[2]) = b.pitch_inertia;
  }
  // Links: K += k aᵀa, C += c aᵀa with a the extension row.
  K_ = Eigen::MatrixXd::Zero(ndof_, ndof_);
  C_ = Eigen::MatrixXd::Zero(ndof_, ndof_);
  Lrows_.resize(static_cast<Eigen::Index>(links_.size()), ndof_);
  for (std::size_t l = 0; l < links_.size(); ++l) {
    Eigen::RowVectorXd a = PointRow(links_[l].a) - PointRow(links_[l].b);
    Lrows_.row(static_cast<Eigen::Index>(l)) = a;
    K_ += links_[l].stiffness * a.transpose() * a;
    C_ += links_[l].damping * a.transpose() * a;
    const Link& ln = links_[l];
    for (const auto& law : ln.laws) laws_.push_back({law.get(), static_cast<int>(l)});
  }
  B_.resize(static_cast<Eigen::Index>(tyres_.size()), ndof_);
  for (std::size_t i = 0; i < tyres_.size(); ++i)
    B_.row(static_cast<Eigen::Index>(i)) = PointRow(tyres_[i].point);

  // Static equilibrium on a flat road: (K + Bᵀ Kt B) q = −g·(weights on bounce dofs)
  // [plus the moments of weights whose c.g. is off the reference point: none, the
  // reference is the c.g.]. Tyre static load = −kt·(B q) (compression positive).
  Eigen::MatrixXd Kg = K_;
  for (std::size_t i = 0; i < tyres_.size(); ++i)
    Kg += tyres_[i].stiffness * B_.row(static_cast<Eigen::Index>(i)).transpose() *
          B_.row(static_cast<Eigen::Index>(i));
  Eigen::VectorXd fg = Eigen::VectorXd::Zero(ndof_);
  for (const auto& b : bodies_) {
    VBI_CHECK(b.index[0] >= 0 || b.mass == 0, "body without bounce carries weight: " + b.name);
    if (b.index[0] >= 0) fg(b.index[0]) = -b.mass * unit::kGravity;
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt(Kg);
  sag_ = ldlt.solve(fg);
  if (ldlt.info() != Eigen::Success || !sag_.allFinite())
    throw InputError(fmt::format("vehicle {}: no static equilibrium (a body is not supported by "
                                 "springs and tyres in every degree of freedom)", name_));
  // Static tyre loads: given ones (the measured wheel loads) are kept — the part of them a
  // statically indeterminate layout (four corners of one body in roll) cannot tell from the
  // stiffnesses is carried by spring preloads, which the motion about equilibrium never sees —
  // provided they carry the same total weight; the others come from the static solve.
  double given = 0, solved = 0;
  bool any_given = false;
  for (std::size_t i = 0; i < tyres_.size(); ++i) {
    const double p = -tyres_[i].stiffness * B_.row(static_cast<Eigen::Index>(i)).dot(sag_);
    solved += p;
    if (tyres_[i].static_load > 0) {
      any_given = true;
      given += tyres_[i].static_load;
    } else {
      given += p;
      tyres_[i].static_load = p;
    }
    if (!(tyres_[i].static_load > 0))
      throw InputError(fmt::format("vehicle {}: tyre {} carries no static load ({:.1f} N): check "
                                   "masses and geometry", name_, tyres_[i].name,
                                   tyres_[i].static_load));
  }
  if (any_given && std::abs(given - solved) > 1e-9 * std::abs(solved))
    throw InputError(fmt::format("vehicle {}: the static tyre loads ({:.1f} lbf) do not carry the "
                                 "weight of the bodies ({:.1f} lbf)", name_,
                                 given / unit::kPoundForce, solved / unit::kPoundForce));
}

Eigen::RowVectorXd VehicleModel::PointRow(const BodyPoint& p) const {
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(ndof_);
  const RigidBody& b = bodies_.at(static_cast<std::size_t>(p.body));
  if (b.index[0] >= 0) r(b.index[0]) = 1.0;
  if (b.index[1] >= 0) r(b.index[1]) = p.y - b.y_cg;
  if (b.index[2] >= 0) r(b.index[2]) = p.x - b.x_cg;
  return r;
}

Eigen::VectorXd VehicleModel::StaticTyreLoads() const {
  Eigen::VectorXd p(ntyres());
  for (int i = 0; i < ntyres(); ++i) p(i) = tyres_[static_cast<std::size_t>(i)].static_load;
  return p;
}

bool VehicleModel::has_nonuniformity() const {
  for (const auto& t : tyres_)
    if (t.nonuniformity.amplitude != 0) return true;
  return false;
}

VehicleModel VehicleModel::WithTyreStiffnessFactor(double factor) const {
  VBI_CHECK(factor > 0, "tyre stiffness factor must be > 0");
  std::vector<Tyre> t = tyres_;
  for (auto& ty : t) {
    ty.stiffness *= factor;
    ty.damping *= std::sqrt(factor);
  }
  VehicleModel v(name_, bodies_, links_, std::move(t));
  v.set_vehicle_class(class_);
  return v;
}

Eigen::VectorXd VehicleModel::NaturalFrequenciesHz() const {
  Eigen::MatrixXd Kg = K_;
  for (int i = 0; i < ntyres(); ++i)
    Kg += tyres_[static_cast<std::size_t>(i)].stiffness * B_.row(i).transpose() * B_.row(i);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kg, M_);
  Eigen::VectorXd f = es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2 * 3.141592653589793);
  return f;
}

}  // namespace vbi

// girder_responses.cpp — section forces from element end forces and free bodies (see the header).
#include "vbi/bridge/girder_responses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Hermite shape functions on an element of length h at local ξ ∈ [0, 1] (as FeGirder).
void Hermite(double xi, double h, double N[4]) {
  const double xi2 = xi * xi, xi3 = xi2 * xi;
  N[0] = 1.0 - 3.0 * xi2 + 2.0 * xi3;
  N[1] = h * (xi - 2.0 * xi2 + xi3);
  N[2] = 3.0 * xi2 - 2.0 * xi3;
  N[3] = h * (xi3 - xi2);
}

Eigen::Vector4d Gather(const Eigen::VectorXd& v, const std::array<int, 4>& dof) {
  Eigen::Vector4d out;
  for (int k = 0; k < 4; ++k) out(k) = dof[static_cast<std::size_t>(k)] >= 0 ? v(dof[static_cast<std::size_t>(k)]) : 0.0;
  return out;
}
}  // namespace

std::vector<std::string> SupportNames(int supports) {
  std::vector<std::string> n;
  for (int k = 0; k < supports; ++k)
    n.push_back(k == 0 ? "A1" : k == supports - 1 ? "A2" : fmt::format("P{}", k));
  return n;
}

std::vector<ResponseSection> DefaultSections(const std::vector<double>& s) {
  std::vector<ResponseSection> out;
  const std::vector<std::string> names = SupportNames(static_cast<int>(s.size()));
  for (std::size_t k = 0; k < s.size(); ++k) {
    out.push_back({names[k], s[k]});
    if (k + 1 < s.size()) out.push_back({fmt::format("M{}", k + 1), 0.5 * (s[k] + s[k + 1])});
  }
  return out;
}

std::vector<ResponseSection> ResponseSectionsOf(const BridgeSpec& spec) {
  std::vector<ResponseSection> out;
  const std::vector<double> supports = spec.support_stations();
  if (spec.default_sections) out = DefaultSections(supports);
  const double L = spec.length();
  if (spec.section_every > 0) {
    const double tol = 1e-9 * L;  // a generated station on a default one is that one
    for (int k = 1; k * spec.section_every < L - tol; ++k) {
      const double x = k * spec.section_every;
      const bool taken = std::any_of(out.begin(), out.end(), [&](const ResponseSection& s) {
        return std::abs(s.station - x) <= tol;
      });
      if (!taken) out.push_back({fmt::format("S{}", k), x});
    }
  }
  for (const auto& [name, x] : spec.sections) out.push_back({name, x});
  std::stable_sort(out.begin(), out.end(),
                   [](const ResponseSection& a, const ResponseSection& b) { return a.station < b.station; });
  return out;
}

std::unique_ptr<GirderResponses> Structure::Responses(std::vector<ResponseSection>) const {
  return nullptr;  // a structure recovers no section forces unless it says it can
}

std::unique_ptr<GirderResponses> FeGirder::Responses(std::vector<ResponseSection> sections) const {
  return std::make_unique<GirderResponses>(*this, nullptr, std::move(sections));
}

std::unique_ptr<GirderResponses> ModalBridge::Responses(std::vector<ResponseSection> sections) const {
  return std::make_unique<GirderResponses>(fe(), this, std::move(sections));
}

GirderResponses::GirderResponses(const FeGirder& fe, const ModalBridge* modal,
                                 std::vector<ResponseSection> sections)
    : s_(modal ? static_cast<const Structure&>(*modal) : fe), sections_(std::move(sections)) {
  fe_ = &fe;
  modal_ = modal;
  VBI_CHECK(!modal || &modal->fe() == &fe, "GirderResponses: the modes are of another girder");
  const double L = fe_->length();
  const std::vector<double>& sup = fe_->support_stations();
  support_names_ = SupportNames(static_cast<int>(sup.size()));
  std::set<std::string> names;
  for (const auto& sec : sections_) {
    if (!names.insert(sec.name).second)
      throw InputError(fmt::format("section \"{}\": another section has this name", sec.name));
    if (!(sec.station >= 0 && sec.station <= L))
      throw InputError(fmt::format("section \"{}\" at {:.4g} m is off the deck (0 to {:.4g} m)",
                                   sec.name, sec.station, L));
  }
  // Element matrices (as FeGirder::Assemble).
  for (int e = 0; e < fe_->elements(); ++e) {
    const FeGirder::Element& el = fe_->element(e);
    const double h = el.h, h2 = h * h;
    Eigen::Matrix4d ke, me;
    ke << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h2, -6 * h, 2 * h2, -12, -6 * h, 12, -6 * h, 6 * h,
        2 * h2, -6 * h, 4 * h2;
    me << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h2, 13 * h, -3 * h2, 54, 13 * h, 156, -22 * h,
        -13 * h, -3 * h2, -22 * h, 4 * h2;
    ke_.push_back(ke * (el.EI / (h2 * h)));
    me_.push_back(me * (el.m * h / 420.0));
  }
  // Where each section sits: the element on each side (a node is a boundary between two).
  const std::vector<double>& xn = fe_->node_stations();
  const double tol = 1e-9 * L;
  for (const auto& sec : sections_) {
    const double x = sec.station;
    int kind = 0;
    for (std::size_t k = 0; k < sup.size(); ++k)
      if (std::abs(x - sup[k]) <= tol) kind = k == 0 ? 2 : k + 1 == sup.size() ? 3 : 1;
    const int e = fe_->ElementAt(x);
    const FeGirder::Element& el = fe_->element(e);
    int left = e, right = e;
    if (std::abs(x - el.x0) <= tol) left = e - 1;                // at the element's left node
    if (std::abs(x - (el.x0 + el.h)) <= tol) right = e + 1;      // at its right node (deck end)
    if (right >= fe_->elements()) right = -1;
    if (left < 0) left = -1;
    kind_.push_back(kind);
    elem_left_.push_back(left);
    elem_right_.push_back(right);
    rows_.emplace_back();
    s_.Shape(x, 0.0, rows_.back());
  }
  for (double xs : sup) {
    int node = 0;
    for (std::size_t i = 0; i < xn.size(); ++i)
      if (std::abs(xn[i] - xs) < std::abs(xn[static_cast<std::size_t>(node)] - xs)) node = static_cast<int>(i);
    support_node_.push_back(node);
  }
  ldlt_.compute(fe_->K());
  if (ldlt_.info() != Eigen::Success) throw SolverError("girder responses: K is singular");
  if (modal_) {
    MPhi_ = fe_->M() * modal_->modes();
    two_zeta_omega_ = 2.0 * modal_->damping_ratios().cwiseProduct(modal_->omega());
  } else if (fe_->spec().damping_kind == "modal" && fe_->spec().damping_ratio > 0) {
    const FeGirder::Modes md = fe_->DenseModes();
    const Eigen::VectorXd d = 2.0 * fe_->spec().damping_ratio * md.omega;
    G_ = md.phi * d.asDiagonal() * (md.phi.transpose() * fe_->M());
  }
}

Eigen::VectorXd GirderResponses::Loads(const std::vector<PointForce>& loads) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(fe_->ndof());
  ShapeRow r;
  for (const PointForce& p : loads) {
    fe_->Shape(p.x, 0.0, r);
    for (int k = 0; k < r.size(); ++k) f(r.idx(k)) += r.N(k) * p.P;
  }
  return f;
}

Eigen::Vector4d GirderResponses::EndForces(int e, const Eigen::VectorXd& u, const Eigen::VectorXd& a,
                                           const Eigen::VectorXd* ud1,
                                           const std::vector<PointForce>& loads) const {
  const FeGirder::Element& el = fe_->element(e);
  const auto eu = static_cast<std::size_t>(e);
  Eigen::Vector4d ue = Gather(u, el.dof);
  if (ud1) ue += Gather(*ud1, el.dof);
  Eigen::Vector4d q = ke_[eu] * ue + me_[eu] * Gather(a, el.dof);
  double N[4];
  for (const PointForce& p : loads) {
    if (fe_->ElementAt(p.x) != e) continue;
    Hermite(std::clamp((p.x - el.x0) / el.h, 0.0, 1.0), el.h, N);
    for (int k = 0; k < 4; ++k) q(k) -= N[k] * p.P;
  }
  return q;
}

void GirderResponses::Cut(int e, double x, const Eigen::Vector4d& q, const Eigen::VectorXd& a,
                          const std::vector<PointForce>& loads, double& M, double& V) const {
  const FeGirder::Element& el = fe_->element(e);
  const double d = std::clamp(x - el.x0, 0.0, el.h);
  M = q(1) - q(0) * d;
  V = -q(0);
  // Distributed d'Alembert load p(s) = −m a(s) over [x0, x0 + d]: 3-point Gauss-Legendre.
  if (d > 0) {
    const Eigen::Vector4d ae = Gather(a, el.dof);
    static const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double N[4];
    for (int g = 0; g < 3; ++g) {
      const double s = 0.5 * d * (1.0 + gx[g]);
      Hermite(s / el.h, el.h, N);
      double as = 0;
      for (int k = 0; k < 4; ++k) as += N[k] * ae(k);
      const double p = -el.m * as, w = 0.5 * d * gw[g];
      M -= w * p * (d - s);
      V -= w * p;
    }
  }
  for (const PointForce& p : loads) {
    if (fe_->ElementAt(p.x) != e || p.x > x) continue;
    M -= p.P * (x - p.x);
    V -= p.P;
  }
}

void GirderResponses::Recover(const Eigen::VectorXd& u, const Eigen::VectorXd& a,
                              const Eigen::VectorXd* ud1, const std::vector<PointForce>& loads,
                              GirderResponseValues& out) const {
  const std::size_t ns = sections_.size();
  out.moment.assign(ns, kNaN);
  out.shear_left.assign(ns, kNaN);
  out.shear_right.assign(ns, kNaN);
  for (std::size_t i = 0; i < ns; ++i) {
    const double x = sections_[i].station;
    double M = kNaN, V = kNaN;
    if (elem_right_[i] >= 0) {
      const int e = elem_right_[i];
      Cut(e, x, EndForces(e, u, a, ud1, loads), a, loads, M, V);
      out.moment[i] = M;
      out.shear_right[i] = V;
      if (elem_left_[i] == e) out.shear_left[i] = V;
    }
    if (elem_left_[i] >= 0 && elem_left_[i] != elem_right_[i]) {
      const int e = elem_left_[i];
      const FeGirder::Element& el = fe_->element(e);
      Cut(e, el.x0 + el.h, EndForces(e, u, a, ud1, loads), a, loads, M, V);
      out.shear_left[i] = V;
      if (elem_right_[i] < 0) out.moment[i] = M;
    }
  }
  // Reactions: R = −Σ q_w of the elements meeting at the support node.
  out.reaction.assign(support_node_.size(), 0.0);
  for (std::size_t k = 0; k < support_node_.size(); ++k) {
    const int n = support_node_[k];
    double R = 0;
    if (n < fe_->elements()) R -= EndForces(n, u, a, ud1, loads)(0);
    if (n > 0) R -= EndForces(n - 1, u, a, ud1, loads)(2);
    out.reaction[k] = R;
  }
}

void GirderResponses::Dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd, const std::vector<PointForce>& loads,
                              GirderResponseValues& out) const {
  VBI_CHECK(q.size() == s_.ndof() && qd.size() == q.size() && qdd.size() == q.size(),
            "girder responses: state size");
  const std::size_t ns = sections_.size();
  out.deflection.assign(ns, 0.0);
  out.acceleration.assign(ns, 0.0);
  for (std::size_t i = 0; i < ns; ++i) {
    const ShapeRow& r = rows_[i];
    for (int k = 0; k < r.size(); ++k) {
      out.deflection[i] += r.N(k) * q(r.idx(k));
      out.acceleration[i] += r.N(k) * qdd(r.idx(k));
    }
  }
  if (modal_) {
    const Eigen::VectorXd qe = qdd + two_zeta_omega_.cwiseProduct(qd);
    const Eigen::VectorXd u = ldlt_.solve(Loads(loads) - MPhi_ * qe);
    const Eigen::VectorXd a = modal_->modes() * qe;
    Recover(u, a, nullptr, loads, out);
    return;
  }
  Eigen::VectorXd a = qdd;
  if (G_.size() > 0) {
    a += G_ * qd;
    Recover(q, a, nullptr, loads, out);
  } else {
    a += fe_->rayleigh_a0() * qd;
    const Eigen::VectorXd ud1 = fe_->rayleigh_a1() * qd;
    Recover(q, a, &ud1, loads, out);
  }
}

void GirderResponses::Static(const std::vector<PointForce>& loads, GirderResponseValues& out) const {
  const Eigen::VectorXd u = ldlt_.solve(Loads(loads));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(fe_->ndof());
  const std::size_t ns = sections_.size();
  out.deflection.assign(ns, 0.0);
  out.acceleration.assign(ns, 0.0);
  for (std::size_t i = 0; i < ns; ++i) out.deflection[i] = fe_->Deflection(u, sections_[i].station);
  Recover(u, zero, nullptr, loads, out);
}

}  // namespace vbi

#include "vbi/integrate/link_law_step.hpp"

#include <cmath>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/coupling/tyre_contact.hpp"
#include "vbi/integrate/small_solve.hpp"

namespace vbi {
LinkLawStep::LinkLawStep(const VehicleModel& v, const Eigen::MatrixXd& Kinv_v,
                         const Eigen::MatrixXd& Gv, const Eigen::VectorXd& Ps, double a1)
    : v_(v), nf_(static_cast<int>(v.link_laws().size())), nt_(v.ntyres()), a1_(a1) {
  F_ = state_ = e_ = Eigen::VectorXd::Zero(nf_);
  mem_.assign(static_cast<std::size_t>(nf_), LawMemory{});
  if (nf_ == 0) return;
  Ls_.resize(nf_, v.ndof());
  for (int j = 0; j < nf_; ++j) Ls_.row(j) = v.LinkRows().row(v.link_laws()[static_cast<std::size_t>(j)].link);
  Gl_ = Kinv_v * Ls_.transpose();
  BGl_ = v.B() * Gl_;
  LsGv_ = Ls_ * Gv;
  LsGl_ = Ls_ * Gl_;
  LsGvPs_ = LsGv_ * Ps;
  Mx_.resize(nt_ + nf_, nt_ + nf_);
  rhs_.resize(nt_ + nf_);
  x_.resize(nt_ + nf_);
  estar_.resize(nf_);
}

namespace {
bool SolveReduced(Eigen::MatrixXd& M, Eigen::VectorXd& rhs, const std::vector<char>& known,
                  Eigen::MatrixXd& Mr, Eigen::VectorXd& xr, std::vector<int>& idx,
                  Eigen::VectorXd& x) {
  // Rows marked known are x_k = rhs_k: move their columns to the right-hand side and solve
  // the others (a slipping friction link, a free stop or a lifted tyre costs nothing).
  const int n = static_cast<int>(M.rows());
  idx.clear();
  int nknown_nonzero = 0;
  for (int k = 0; k < n; ++k) {
    if (!known[static_cast<std::size_t>(k)]) idx.push_back(k);
    else if (rhs(k) != 0.0) ++nknown_nonzero;
  }
  const int m = static_cast<int>(idx.size());
  x = rhs;
  if (m == 0) return true;
  Mr.resize(m, m);  // no reallocation while the size is unchanged
  xr.resize(m);
  for (int a = 0; a < m; ++a) {
    const int r = idx[static_cast<std::size_t>(a)];
    double b = rhs(r);
    if (nknown_nonzero > 0)
      for (int k = 0; k < n; ++k)
        if (known[static_cast<std::size_t>(k)]) b -= M(r, k) * rhs(k);
    xr(a) = b;
    for (int c = 0; c < m; ++c) Mr(a, c) = M(r, idx[static_cast<std::size_t>(c)]);
  }
  if (!SolveSmall(Mr, xr)) return false;
  for (int a = 0; a < m; ++a) x(idx[static_cast<std::size_t>(a)]) = xr(a);
  return true;
}

}  // namespace

void LinkLawStep::SetOffDeckOperator(const Eigen::MatrixXd& A_off_inv, const Eigen::VectorXd& e_t) {
  if (nf_ == 0) return;
  // Every tyre down, girder not in contact: P = A_off⁻¹ (Q − A_PF F) = P0 − S F with
  // A_PF = −diag(e_t) B G_l, so e = e0 + LsGv P0 − W F, W = LsGl + LsGv S.
  Eigen::MatrixXd APF = -(e_t.asDiagonal() * BGl_);
  S_ = A_off_inv * APF;
  W_ = LsGl_ + LsGv_ * S_;
  Moff_.resize(nf_, nf_);
  rhs_off_.resize(nf_);
  off_deck_ready_ = true;
}

void LinkLawStep::LawRows(Eigen::MatrixXd& M, Eigen::VectorXd& rhs, std::vector<char>& known,
                          int r0, int c0, const Eigen::VectorXd& ebase, const Eigen::MatrixXd* Ep,
                          const Eigen::MatrixXd& EF, const Eigen::VectorXd& estar) const {
  // Rows r0 + j of M for e = ebase + Ep·P − EF·F (P in columns 0.., F in columns c0..).
  for (int j = 0; j < nf_; ++j) {
    const int r = r0 + j;
    known[static_cast<std::size_t>(r)] = 0;
    const LinkLaw& law = *v_.link_laws()[static_cast<std::size_t>(j)].law;
    const LawStepRow row = law.StepRow(mem_[static_cast<std::size_t>(j)], estar(j));
    switch (row.type) {
      case LawStepRow::Type::kStick:  // ė = a1 e − ce = 0, i.e. e = ce/a1
        if (Ep) M.block(r, 0, 1, nt_) = Ep->row(j);
        M.block(r, c0, 1, nf_) = -EF.row(j);
        rhs(r) = ce_(j) / a1_ - ebase(j);
        break;
      case LawStepRow::Type::kFixed:  // a force the state decides: a known unknown
        M(r, c0 + j) = 1.0;
        rhs(r) = row.value;
        known[static_cast<std::size_t>(r)] = 1;
        break;
      case LawStepRow::Type::kLinear:  // F − slope·e = value
        if (Ep) M.block(r, 0, 1, nt_) = -row.slope * Ep->row(j);
        M.block(r, c0, 1, nf_) = row.slope * EF.row(j);
        M(r, c0 + j) += 1.0;
        rhs(r) = row.value + row.slope * ebase(j);
        break;
    }
  }
}

bool LinkLawStep::UpdateLawStates(Eigen::VectorXd& estar) {
  bool changed = false;
  for (int j = 0; j < nf_; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    const double edot = a1_ * e_(j) - ce_(j);
    changed |= v_.link_laws()[ju].law->UpdateStep(mem_[ju], F_(j), e_(j), edot, estar(j));
    state_(j) = mem_[ju].state;
  }
  return changed;
}

bool LinkLawStep::SolveOffDeck(double t, const Eigen::VectorXd& P0, const Eigen::VectorXd& sp0,
                               const Eigen::MatrixXd& Ks, const Eigen::VectorXd& uhat,
                               const Eigen::VectorXd& hv2, Eigen::VectorXd& P, long& iterations) {
  VBI_CHECK(off_deck_ready_, "link laws: SetOffDeckOperator not called");
  e0_.noalias() = Ls_.lazyProduct(uhat) - LsGvPs_;
  e0_.noalias() += LsGv_.lazyProduct(P0);  // extension at F = 0 with the tyres' response to it
  ce_.noalias() = Ls_.lazyProduct(hv2);
  // Leaf linearisation points: the extension the step would reach with the previous step's
  // forces (Newton then usually needs one solve, not two).
  estar_.noalias() = e0_ - W_.lazyProduct(F_);
  known_off_.assign(static_cast<std::size_t>(nf_), 0);
  const int max_iter = 10 * nf_ + 20;
  bool ok = true;
  for (int iter = 0;; ++iter) {
    Moff_.setZero();
    LawRows(Moff_, rhs_off_, known_off_, 0, 0, e0_, nullptr, W_, estar_);
    if (!SolveReduced(Moff_, rhs_off_, known_off_, Mr_, xr_, idx_, F_))
      throw SolverError(fmt::format("t = {:.4f} s: singular suspension law system", t));
    e_.noalias() = e0_ - W_.lazyProduct(F_);
    P.noalias() = P0 - S_.lazyProduct(F_);
    ktBGlF_.noalias() = BGl_.lazyProduct(F_);
    bool lifts = false;
    for (int i = 0; i < nt_ && !lifts; ++i)
      lifts = !contact::KeepsContact(P(i), sp0(i) - Ks.row(i).dot(P) +
                                               v_.tyres()[static_cast<std::size_t>(i)].stiffness * ktBGlF_(i));
    if (lifts) {  // a tyre would lift or leave the road: the general solve decides
      ok = false;
      break;
    }
    if (!UpdateLawStates(estar_)) break;
    ++iterations;
    if (iter > max_iter)
      throw SolverError(fmt::format(
          "t = {:.4f} s: the suspension friction/bump-stop states do not settle within {} "
          "iterations; try a smaller time step", t, max_iter));
  }
  return ok;
}

void LinkLawStep::Solve(double t, const Eigen::MatrixXd& A, const Eigen::VectorXd& Q,
                        const Eigen::VectorXd& e_t, const Eigen::VectorXd& sp0,
                        const Eigen::MatrixXd& Ks, const Eigen::VectorXd& uhat,
                        const Eigen::VectorXd& hv2, std::vector<char>& active, Eigen::VectorXd& P,
                        long& iterations) {
  const int n = nt_ + nf_;
  // Extension at F = 0, P = P_s, and the velocity history of each law's link.
  e0_.noalias() = Ls_.lazyProduct(uhat) - LsGvPs_;
  ce_.noalias() = Ls_.lazyProduct(hv2);
  // Leaf linearisation points: the extension with the previous step's forces (P holds them).
  estar_.noalias() = e0_ + LsGv_.lazyProduct(P) - LsGl_.lazyProduct(F_);
  known_.assign(static_cast<std::size_t>(n), 0);
  left_by_gap_.assign(static_cast<std::size_t>(nt_), 0);
  const int max_iter = 10 * n + 20;
  for (int iter = 0;; ++iter) {
    Mx_.setZero();
    // Tyre rows.
    for (int i = 0; i < nt_; ++i) {
      if (!active[static_cast<std::size_t>(i)]) {
        Mx_(i, i) = 1.0;
        rhs_(i) = 0.0;
        known_[static_cast<std::size_t>(i)] = 1;
        continue;
      }
      known_[static_cast<std::size_t>(i)] = 0;
      Mx_.block(i, 0, 1, nt_) = A.row(i);
      Mx_.block(i, nt_, 1, nf_) = -e_t(i) * BGl_.row(i);
      rhs_(i) = Q(i);
    }
    // Law rows: e(P, F) = e0 + LsGv P − LsGl F.
    LawRows(Mx_, rhs_, known_, nt_, nt_, e0_, &LsGv_, LsGl_, estar_);
    if (!SolveReduced(Mx_, rhs_, known_, Mr_, xr_, idx_, x_))
      throw SolverError(fmt::format("t = {:.4f} s: singular tyre/suspension contact system", t));
    P = x_.head(nt_);
    F_ = x_.tail(nf_);
    e_.noalias() = e0_ + LsGv_.lazyProduct(P) - LsGl_.lazyProduct(F_);

    // Consistency of every state. A tyre in contact needs P ≥ 0 and δ ≥ 0 (k_t·δ =
    // sp0 − Ks P + k_t B G_l F); one that left the road stays off for the rest of the step.
    bool changed = false;
    ktBGlF_.noalias() = BGl_.lazyProduct(F_);
    for (int i = 0; i < nt_; ++i) {
      const double spring =
          sp0(i) - Ks.row(i).dot(P) + v_.tyres()[static_cast<std::size_t>(i)].stiffness * ktBGlF_(i);
      changed |= contact::UpdateContactState(
          active[static_cast<std::size_t>(i)], left_by_gap_[static_cast<std::size_t>(i)], P(i), spring,
          [&] { return Q(i) - A.row(i).dot(P) + e_t(i) * BGl_.row(i).dot(F_); });
    }
    changed |= UpdateLawStates(estar_);
    if (!changed) break;
    ++iterations;
    if (iter > max_iter)
      throw SolverError(fmt::format(
          "t = {:.4f} s: the tyre contact and suspension friction/bump-stop states do not settle "
          "within {} iterations; try a smaller time step", t, max_iter));
  }
}

void LinkLawStep::AddToMotion(Eigen::VectorXd& u) const {
  if (nf_ > 0) u.noalias() -= Gl_.lazyProduct(F_);
}

void LinkLawStep::Accept() {
  for (int j = 0; j < nf_; ++j) {
    mem_[static_cast<std::size_t>(j)].h_prev = F_(j);
    mem_[static_cast<std::size_t>(j)].e_prev = e_(j);
  }
}

}  // namespace vbi

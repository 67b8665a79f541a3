#include "vbi/integrate/newmark_crossing.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>
#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/coupling/tyre_contact.hpp"
#include "vbi/integrate/link_law_step.hpp"
#include "vbi/integrate/small_solve.hpp"

namespace vbi {
namespace {

struct NewmarkCoefficients {
  double a0, a1, a2, a3, a4, a5, dt, gamma;
  NewmarkCoefficients(double dt_, double beta, double gamma_) : dt(dt_), gamma(gamma_) {
    a0 = 1.0 / (beta * dt * dt);
    a1 = gamma / (beta * dt);
    a2 = 1.0 / (beta * dt);
    a3 = 1.0 / (2.0 * beta) - 1.0;
    a4 = gamma / beta - 1.0;
    a5 = dt / 2.0 * (gamma / beta - 2.0);
  }
};

/// Newmark state and effective operators of the girder (diagonal or sparse).
class StructureStepper {
 public:
  StructureStepper(const Structure& s, const NewmarkCoefficients& k) : s_(s), k_(k) {
    const int n = s.ndof();
    w_ = v_ = a_ = what_ = Eigen::VectorXd::Zero(n);
    tmp1_ = tmp2_ = Eigen::VectorXd::Zero(n);
    if (s.diagonal()) {
      m_ = s.M().diagonal();
      c_ = s.C().diagonal();
      kinv_diag_ = (s.K().diagonal() + k.a0 * m_ + k.a1 * c_).cwiseInverse();
    } else {
      CheckDenseSize(n, "Newmark with the FE girder: the step's dense inverse",
                     "use the modal form (form = \"modal\" in the bridge file, or --bridge-form modal)");
      Eigen::SparseMatrix<double> keff = s.K() + k.a0 * s.M() + k.a1 * s.C();
      ldlt_.compute(keff);
      if (ldlt_.info() != Eigen::Success)
        throw SolverError("girder: effective stiffness is not positive definite");
      kinv_ = ldlt_.solve(Eigen::MatrixXd::Identity(n, n));
    }
  }

  /// Free (force-free) predictor ŵ and the history terms of the velocity update.
  void Predict() {
    tmp1_ = k_.a0 * w_ + k_.a2 * v_ + k_.a3 * a_;
    tmp2_ = k_.a1 * w_ + k_.a4 * v_ + k_.a5 * a_;
    if (s_.diagonal()) {
      what_ = kinv_diag_.cwiseProduct(m_.cwiseProduct(tmp1_) + c_.cwiseProduct(tmp2_));
    } else {
      rhs_ = s_.M() * tmp1_ + s_.C() * tmp2_;
      what_ = ldlt_.solve(rhs_);
    }
  }
  /// Σ_k vals[k]·x[idx[k]] for a shape row (modal rows span all coordinates in order).
  inline double Dot(const ShapeRow& r, const Eigen::VectorXd& x, const Eigen::VectorXd& vals) const {
    const double* v = vals.data();
    const double* xp = x.data();
    const int n = r.size();
    double s = 0;
    if (s_.diagonal()) {
      for (int k = 0; k < n; ++k) s += v[k] * xp[k];
      return s;
    }
    const int* idx = r.idx.data();
    for (int k = 0; k < n; ++k) s += v[k] * xp[idx[k]];
    return s;
  }
  /// g = K̂⁻¹ Nᵀ: the step's displacement response to a unit point force at the row.
  void Response(const ShapeRow& r, Eigen::VectorXd& g) const {
    if (s_.diagonal()) {
      VBI_ASSERT(r.size() == s_.ndof());
      g = kinv_diag_.cwiseProduct(r.N);
      return;
    }
    g.setZero();
    for (int k = 0; k < r.size(); ++k) g.noalias() += kinv_.col(r.idx(k)) * r.N(k);
  }
  /// Adds g·F to ŵ (g from Response).
  void AddForce(const Eigen::VectorXd& g, double F) {
    if (F != 0) what_.noalias() += g * F;
  }
  /// Accepts ŵ (with forces added) as w_{n+1}.
  void Finish() {
    Eigen::VectorXd& anew = tmp1_;
    anew = k_.a0 * (what_ - w_) - k_.a2 * v_ - k_.a3 * a_;
    v_ += k_.dt * ((1.0 - k_.gamma) * a_ + k_.gamma * anew);
    a_ = anew;
    w_ = what_;
  }

  const Eigen::VectorXd& w() const { return w_; }
  const Eigen::VectorXd& wdot() const { return v_; }
  const Eigen::VectorXd& wddot() const { return a_; }
  const Eigen::VectorXd& what() const { return what_; }
  /// History term of the velocity update: ẇ_{n+1} = a1 w_{n+1} − hist (hist = tmp2 before Finish).
  const Eigen::VectorXd& history() const { return tmp2_; }

 private:
  const Structure& s_;
  const NewmarkCoefficients& k_;
  Eigen::VectorXd w_, v_, a_, what_, tmp1_, tmp2_, rhs_, m_, c_, kinv_diag_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt_;
  Eigen::MatrixXd kinv_;
};

// Load points: the distinct deck points of the tyres (vehicle station, lateral offset). Tyres
// share a point's shape row only where the structure's response is the same for them: at one
// point, or at one station of a structure that does not vary across the deck (a line girder,
// where a left/right pair is one point).
struct LoadPoints {
  std::vector<double> x, y;  // per point: vehicle station, deck offset (0 when it does not matter)
  std::vector<double> alpha; // per point: the girder's share of its tyres' forces
  std::vector<int> of;       // per tyre: its point
  explicit LoadPoints(const Crossing& c) {
    const bool across = c.bridge->varies_across();
    for (int i = 0; i < c.vehicle->ntyres(); ++i) {
      const double xi = c.vehicle->tyres()[static_cast<std::size_t>(i)].point.x;
      const double yi = across ? c.TyreOffset(i) : 0.0;
      const double ai = c.LoadFraction(i);
      std::size_t p = 0;
      while (p < x.size() && !(x[p] == xi && y[p] == yi && alpha[p] == ai)) ++p;
      of.push_back(static_cast<int>(p));
      if (p == x.size()) {
        x.push_back(xi);
        y.push_back(yi);
        alpha.push_back(ai);
      }
    }
  }
};

}  // namespace

double MaxCircularFrequency(const Structure& s) {
  CheckDenseSize(s.ndof(), "the Newmark stability check (highest frequency)",
                 "use beta = 1/4 (unconditionally stable) or the modal form");
  Eigen::MatrixXd K(s.K()), M(s.M());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

TimeHistory RunNewmark(const Crossing& c, const NewmarkOptions& opt, RunSummary* summary) {
  c.Validate();
  if (!(opt.dt > 0)) throw InputError("time step: must be > 0");
  if (!(opt.beta > 0) || opt.gamma < 0.5)
    throw InputError(fmt::format("Newmark beta = {}, gamma = {}: need beta > 0, gamma >= 1/2",
                                 opt.beta, opt.gamma));
  const VehicleModel& veh = *c.vehicle;
  const Structure& br = *c.bridge;
  // Stability of conditionally stable members of the family: Δt·ω_max ≤ Ω_crit.
  if (opt.beta < 0.25 * (opt.gamma + 0.5) * (opt.gamma + 0.5)) {
    const double omega_crit = 1.0 / std::sqrt(0.5 * opt.gamma - opt.beta);
    Eigen::MatrixXd Kt = veh.K();
    for (int i = 0; i < veh.ntyres(); ++i)
      Kt += veh.tyres()[static_cast<std::size_t>(i)].stiffness * veh.B().row(i).transpose() *
            veh.B().row(i);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> evt(Kt, veh.M(), Eigen::EigenvaluesOnly);
    const double wv = std::sqrt(evt.eigenvalues().maxCoeff());
    const double wb = MaxCircularFrequency(br);
    const double wmax = std::max(wv, wb);
    if (opt.dt * wmax > omega_crit)
      throw InputError(fmt::format(
          "time step {:.3g} ms is unstable for Newmark beta = {:.4f}: the highest natural "
          "frequency is {:.1f} Hz ({}), so the step must be <= {:.3g} ms; use a smaller step, "
          "the modal bridge form, or beta = 1/4", opt.dt * 1e3, opt.beta, wmax / (2 * M_PI),
          wb > wv ? "bridge" : "vehicle", omega_crit / wmax * 1e3));
  }

  NewmarkCoefficients k(opt.dt, opt.beta, opt.gamma);
  StructureStepper bridge(br, k);

  // Vehicle: dense effective stiffness, its inverse, and the tyre compliance Hv = B K̂⁻¹ Bᵀ.
  const int nv = veh.ndof(), nt = veh.ntyres();
  const Eigen::MatrixXd& Mv = veh.M();
  const Eigen::MatrixXd& Cv = veh.C();
  Eigen::MatrixXd keff_v = veh.K() + k.a0 * Mv + k.a1 * Cv;
  Eigen::LLT<Eigen::MatrixXd> llt(keff_v);
  if (llt.info() != Eigen::Success)
    throw SolverError("vehicle: effective stiffness is not positive definite");
  const Eigen::MatrixXd Kinv_v = llt.solve(Eigen::MatrixXd::Identity(nv, nv));
  const Eigen::MatrixXd& B = veh.B();
  const Eigen::MatrixXd Gv = Kinv_v * B.transpose();  // nv × nt
  const Eigen::MatrixXd Hv = B * Gv;                  // nt × nt
  const Eigen::MatrixXd MK = Kinv_v * Mv, CK = Kinv_v * Cv;
  const Eigen::VectorXd Ps = veh.StaticTyreLoads();
  Eigen::VectorXd ct(nt), kt(nt);  // tyre damping (its V·w′ term sees slopes) and stiffness
  for (int i = 0; i < nt; ++i) {
    ct(i) = veh.tyres()[static_cast<std::size_t>(i)].damping;
    kt(i) = veh.tyres()[static_cast<std::size_t>(i)].stiffness;
  }
  const Eigen::VectorXd HvPs = Hv * Ps;
  Eigen::VectorXd et(nt);  // each tyre's step stiffness k_t + c_t a1
  for (int i = 0; i < nt; ++i) et(i) = contact::TyreStepStiffness(veh.tyres()[static_cast<std::size_t>(i)], k.a1);

  // At rest in static equilibrium on the profile under the tyres (coupling/crossing.hpp).
  const InitialVehicleState start = InitialState(c);
  Eigen::VectorXd u = start.u, v = Eigen::VectorXd::Zero(nv), a = v, uhat(nv), hv1(nv), hv2(nv);
  Eigen::VectorXd P = start.P, Q(nt), yhat(nt), cv(nt), dhat(nt), thhat(nt), cb(nt);
  Eigen::VectorXd z(nt), zs(nt);
  Eigen::MatrixXd A(nt, nt);
  std::vector<char> active(static_cast<std::size_t>(nt), 1);
  const LoadPoints points(c);
  const std::vector<double>& point_x = points.x;
  const std::vector<double>& point_y = points.y;
  const std::vector<int>& point_of = points.of;
  const int np = static_cast<int>(point_x.size());
  std::vector<ShapeRow> rows(static_cast<std::size_t>(np));
  std::vector<Eigen::VectorXd> resp(static_cast<std::size_t>(np), Eigen::VectorXd::Zero(br.ndof()));
  std::vector<char> pon(static_cast<std::size_t>(np), 0);
  Eigen::VectorXd pd(np), pth(np), pcb(np), pF(np);
  Eigen::MatrixXd PH = Eigen::MatrixXd::Zero(np, np), PHs = PH;
  const bool feedback = contact::RidesOnDeflection(c.coupling);
  bool girder_moving = false;  // false while the girder is at rest and nothing is on it
  // Off the deck with every tyre down, the contact matrix is the constant I + diag(e) Hv:
  // its inverse is formed once.
  Eigen::MatrixXd A_off(nt, nt);
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nt; ++j)
      A_off(i, j) = (i == j ? 1.0 : 0.0) + et(i) * Hv(i, j);
  const Eigen::MatrixXd A_off_inv = A_off.partialPivLu().inverse();
  const double V = c.speed;
  const std::vector<double>& alpha = points.alpha;  // the girder's share at each point
  const double L = br.length();

  // Nonlinear link laws (friction, leaf hysteresis, bump stops) and non-uniform wheels.
  LinkLawStep laws(veh, Kinv_v, Gv, Ps, k.a1);

  const int nf = laws.size();
  laws.SetOffDeckOperator(A_off_inv, et);
  const bool nonuniform = veh.has_nonuniformity();
  Eigen::VectorXd Fnu = Eigen::VectorXd::Zero(nt), P0(nt), sp0(nt);
  Eigen::MatrixXd Ks(nt, nt);  // spring parts' step compliance, with the girder's on the deck
  const Eigen::MatrixXd Ks_off = kt.asDiagonal() * Hv;  // ... off the deck
  std::vector<char> left_by_gap(static_cast<std::size_t>(nt), 0);

  CrossingRecorder rec(c);
  const long nsteps = static_cast<long>(std::ceil(c.duration / opt.dt - 1e-9));
  RunSummary sum;
  sum.integrator = fmt::format("newmark(beta={:.4g}, gamma={:.4g}, dt={:.3g} ms)", opt.beta,
                               opt.gamma, opt.dt * 1e3);
  if (opt.record) rec.Record(0.0, P, u, bridge.w(), laws.forces(), laws.states(), Fnu, bridge.wdot(), bridge.wddot());
  if (opt.on_step) opt.on_step(0.0, u, v, bridge.w(), bridge.wdot(), P);
  Eigen::VectorXd sol(nt), qa(nt), unew(nv), anew(nv), dP(nt);
  Eigen::MatrixXd Aa(nt, nt);
  std::vector<const RoadProfile*> path(static_cast<std::size_t>(nt));
  std::vector<double> tyre_x(static_cast<std::size_t>(nt));
  for (int i = 0; i < nt; ++i) {
    path[static_cast<std::size_t>(i)] = &c.PathOf(i);
    tyre_x[static_cast<std::size_t>(i)] = veh.tyres()[static_cast<std::size_t>(i)].point.x;
  }

  for (long n = 1; n <= nsteps; ++n) {
    const double t = n * opt.dt;
    // Vehicle predictor and velocity history: u = û + Gv (P − Ps), u̇ = a1 u − hv2.
    hv1 = k.a0 * u + k.a2 * v + k.a3 * a;
    hv2 = k.a1 * u + k.a4 * v + k.a5 * a;
    // (lazyProduct: coefficient-wise products beat the GEMV kernel at these tiny sizes)
    uhat.noalias() = MK.lazyProduct(hv1) + CK.lazyProduct(hv2);
    yhat.noalias() = B.lazyProduct(uhat);
    cv.noalias() = B.lazyProduct(hv2);
    // The girder is at rest and unloaded until the first axle reaches the deck: skip it.
    bool any_on = false;
    for (int p = 0; p < np; ++p) {
      const double x = c.front_start + V * t - point_x[static_cast<std::size_t>(p)] - c.bridge_start;
      any_on |= contact::OnDeck(x, L);
    }
    girder_moving |= any_on;
    if (girder_moving) bridge.Predict();
    const Eigen::VectorXd& hist_b = bridge.history();

    // Profile under every tyre at t_{n+1}.
    for (int i = 0; i < nt; ++i) {
      const double st = c.front_start + V * t - tyre_x[static_cast<std::size_t>(i)];
      path[static_cast<std::size_t>(i)]->Evaluate(st, z(i), zs(i));
    }
    // The structure under every load point.
    for (int p = 0; p < np; ++p) {
      const auto pu = static_cast<std::size_t>(p);
      const double x = c.front_start + V * t - point_x[pu] - c.bridge_start;
      pon[pu] = contact::OnDeck(x, L);
      if (!pon[pu] || !girder_moving) {
        pd(p) = pth(p) = pcb(p) = 0;
        continue;
      }
      ShapeRow& r = rows[pu];
      br.Shape(x, point_y[pu], r);
      pd(p) = bridge.Dot(r, bridge.what(), r.N);
      pth(p) = bridge.Dot(r, bridge.what(), r.dN);
      pcb(p) = bridge.Dot(r, hist_b, r.N);
      bridge.Response(r, resp[pu]);
    }
    if (feedback) {
      for (int p = 0; p < np; ++p)
        for (int q = 0; q < np; ++q) {
          const auto pu = static_cast<std::size_t>(p), qu = static_cast<std::size_t>(q);
          const bool both = pon[pu] && pon[qu];
          PH(p, q) = both ? alpha[qu] * bridge.Dot(rows[pu], resp[qu], rows[pu].N) : 0.0;
          PHs(p, q) = both ? alpha[qu] * bridge.Dot(rows[pu], resp[qu], rows[pu].dN) : 0.0;
        }
    }
    bool all_down = true, deck = false;
    for (int i = 0; i < nt; ++i) all_down &= active[static_cast<std::size_t>(i)] != 0;
    for (int p = 0; p < np; ++p) deck |= pon[static_cast<std::size_t>(p)] != 0;
    const bool girder_in_contact = deck && feedback;
    // The tyre law (coupling/tyre_contact.hpp) is affine in the step's forces: its value at the
    // predicted motion (forces at static, girder unloaded) is Q_i, and every force moves the
    // tyre point and the deck under it by the step compliances, P = Q − A P − ... (below).
    for (int i = 0; i < nt; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      const int p = point_of[iu];
      dhat(i) = pd(p);
      thhat(i) = pth(p);
      cb(i) = pcb(p);
      contact::TyreRoad road{z(i), zs(i), 0.0, 0.0};
      if (feedback) {
        road.d = dhat(i);
        road.d_rate = k.a1 * dhat(i) - cb(i) + V * thhat(i);
      }
      const double y0 = yhat(i) - HvPs(i);
      Fnu(i) = nonuniform ? contact::WheelForce(c, i, t) : 0.0;
      Q(i) = contact::TyreForceUnclipped(veh.tyres()[iu], Ps(i), V, road, y0, k.a1 * y0 - cv(i), Fnu(i));
      sp0(i) = contact::TyreSpringForce(veh.tyres()[iu], Ps(i), road, y0);
    }
    // Off the deck with every tyre down (most steps): the constant inverse, if it keeps all down.
    bool solved = false;
    if (all_down && !girder_in_contact) {
      if (nf == 0) {
        P.noalias() = A_off_inv.lazyProduct(Q);
        // Every tyre pressing and touching (its spring part k_t·δ = sp0 − K_s P ≥ 0).
        solved = P.minCoeff() >= 0 && (sp0 - Ks_off.lazyProduct(P)).minCoeff() >= 0;
      } else {  // the tyres eliminated with the same inverse; the laws solved alone
        P0.noalias() = A_off_inv.lazyProduct(Q);
        solved = laws.SolveOffDeck(t, P0, sp0, Ks_off, uhat, hv2, P, sum.active_set_iterations);
      }
    }
    if (!solved) {
      // The full contact matrix: A = I + diag(e)(Hv + H) + diag(c_t V) H'.
      for (int i = 0; i < nt; ++i) {
        const int p = point_of[static_cast<std::size_t>(i)];
        const double e = et(i);
        for (int j = 0; j < nt; ++j) {
          const int q = point_of[static_cast<std::size_t>(j)];
          const double h = girder_in_contact ? PH(p, q) : 0.0;
          const double hs = girder_in_contact ? PHs(p, q) : 0.0;
          A(i, j) = (i == j ? 1.0 : 0.0) + e * (Hv(i, j) + h) + ct(i) * V * hs;
          Ks(i, j) = kt(i) * (Hv(i, j) + h);  // spring part's compliance: k_t·δ = sp0 − K_s P
        }
      }
    }
    if (nf > 0 && !solved) {
      laws.Solve(t, A, Q, et, sp0, Ks, uhat, hv2, active, P, sum.active_set_iterations);
      solved = true;
    }
    // Active set: solve for tyres in contact, P = 0 for the others; repeat until consistent.
    // A tyre in contact needs P ≥ 0 and δ ≥ 0; one that left because δ < 0 stays off for the
    // rest of the step (its touch-down is then at the step's end: no cycling at the boundary).
    if (!solved) std::fill(left_by_gap.begin(), left_by_gap.end(), 0);
    for (int iter = 0; !solved; ++iter) {
      int na = 0;
      for (int i = 0; i < nt; ++i) na += active[static_cast<std::size_t>(i)];
      Aa.resize(na, na);  // no reallocation while the contact set is unchanged in size
      qa.resize(na);
      for (int i = 0, ia = 0; i < nt; ++i) {
        if (!active[static_cast<std::size_t>(i)]) continue;
        qa(ia) = Q(i);
        for (int j = 0, ja = 0; j < nt; ++j)
          if (active[static_cast<std::size_t>(j)]) Aa(ia, ja++) = A(i, j);
        ++ia;
      }
      P.setZero();
      if (na > 0) {
        sol = qa;
        if (!SolveSmall(Aa, sol))
          throw SolverError(fmt::format("t = {:.4f} s: singular tyre contact system", t));
        for (int i = 0, ia = 0; i < nt; ++i)
          if (active[static_cast<std::size_t>(i)]) P(i) = sol(ia++);
      }
      bool changed = false;
      for (int i = 0; i < nt; ++i) {
        const double spring = sp0(i) - Ks.row(i).dot(P);  // k_t·δ at this iterate
        // Force the tyre would carry if it touched: Q_i − Σ_j A_ij P_j (with P_i = 0).
        changed |= contact::UpdateContactState(active[static_cast<std::size_t>(i)],
                                               left_by_gap[static_cast<std::size_t>(i)], P(i),
                                               spring, [&] { return Q(i) - A.row(i).dot(P); });
      }
      if (!changed) break;
      ++sum.active_set_iterations;
      if (iter > 4 * nt + 4)
        throw SolverError(fmt::format("t = {:.4f} s: tyre contact set does not settle", t));
    }
    bool lifted = false;
    for (int i = 0; i < nt; ++i) lifted |= !active[static_cast<std::size_t>(i)];
    sum.liftoff_steps += lifted;

    // Vehicle update.
    dP = P - Ps;
    unew = uhat;
    unew.noalias() += Gv.lazyProduct(dP);
    if (nf > 0) laws.AddToMotion(unew);
    anew = k.a0 * (unew - u) - k.a2 * v - k.a3 * a;
    v += opt.dt * ((1.0 - k.gamma) * a + k.gamma * anew);
    a = anew;
    u = unew;
    // Girder update with the forces this coupling mode puts on it.
    pF.setZero();
    for (int i = 0; i < nt; ++i)
      pF(point_of[static_cast<std::size_t>(i)]) += contact::GirderForce(c.coupling, P(i), Ps(i));
    for (int p = 0; p < np; ++p)
      if (pon[static_cast<std::size_t>(p)]) bridge.AddForce(resp[static_cast<std::size_t>(p)], alpha[static_cast<std::size_t>(p)] * pF(p));
    if (girder_moving) bridge.Finish();
    for (int i = 0; i < nt; ++i) sum.peak_force_ratio = std::max(sum.peak_force_ratio, P(i) / Ps(i));
    if ((n % 64 == 0 || n == nsteps) && (!u.allFinite() || !bridge.w().allFinite()))
      throw SolverError(fmt::format("t = {:.4f} s: the state is not finite (diverged)", t));
    if (nf > 0) laws.Accept();
    if (opt.record && n % opt.output_every == 0) rec.Record(t, P, u, bridge.w(), laws.forces(), laws.states(), Fnu, bridge.wdot(), bridge.wddot());
    if (opt.on_step) opt.on_step(t, u, v, bridge.w(), bridge.wdot(), P);
  }
  sum.steps = nsteps;
  sum.message = fmt::format("{} steps, {} contact re-solves, {} steps with a tyre off the ground",
                            nsteps, sum.active_set_iterations, sum.liftoff_steps);
  if (summary) *summary = sum;
  return rec.Take();
}

}  // namespace vbi

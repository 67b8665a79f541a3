#include "vbi/integrate/cvode_crossing.hpp"

#include <cmath>

#include <Eigen/SparseCholesky>
#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/coupling/tyre_contact.hpp"
#include "vbi/integrate/cvode_integrator.hpp"

namespace vbi {
namespace {

class CrossingOde : public OdeSystem {
 public:
  CrossingOde(const Crossing& c, double friction_velocity)
      : c_(c), veh_(*c.vehicle), br_(*c.bridge), nv_(veh_.ndof()), nb_(br_.ndof()),
        nt_(veh_.ntyres()), nf_(static_cast<int>(veh_.link_laws().size())),
        Ps_(veh_.StaticTyreLoads()), P_(Ps_), v_eps_(friction_velocity),
        rows_(static_cast<std::size_t>(nt_)) {
    Mv_llt_.compute(veh_.M());
    if (!br_.diagonal()) {
      Mb_ldlt_.compute(br_.M());
      if (Mb_ldlt_.info() != Eigen::Success) throw SolverError("girder mass matrix is singular");
    }
    fv_.resize(nv_);
    fb_.resize(nb_);
    F_ = state_ = Eigen::VectorXd::Zero(nf_);
    Fnu_ = Eigen::VectorXd::Zero(nt_);
    for (const auto& law : veh_.link_laws()) {
      law_state0_.push_back(nlaw_states_);  // the law's states in x, after [u, w, u̇, ẇ]
      nlaw_states_ += law.law->ode_states();
    }
  }
  /// x = [u, w, u̇, ẇ, h]: h the laws' own states (the leaf laws' hysteretic forces).
  int size() const override { return 2 * (nv_ + nb_) + nlaw_states_; }

  void Rhs(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    const auto u = x.segment(0, nv_);
    const auto w = x.segment(nv_, nb_);
    const auto v = x.segment(nv_ + nb_, nv_);
    const auto wd = x.segment(2 * nv_ + nb_, nb_);
    TyreForces(t, x, P_);
    LawForces(x, F_, &xdot);
    fv_.noalias() = veh_.B().transpose() * (P_ - Ps_);
    for (int j = 0; j < nf_; ++j)
      fv_.noalias() -= veh_.LinkRows().row(veh_.link_laws()[static_cast<std::size_t>(j)].link).transpose() * F_(j);
    fv_.noalias() -= veh_.C() * v;
    fv_.noalias() -= veh_.K() * u;
    fb_.setZero();
    const double L = br_.length();
    for (int i = 0; i < nt_; ++i) {
      if (!contact::OnDeck(c_.TyreStation(i, t) - c_.bridge_start, L)) continue;
      const ShapeRow& r = rows_[static_cast<std::size_t>(i)];  // filled by TyreForces at t
      const double F = c_.LoadFraction(i) * contact::GirderForce(c_.coupling, P_(i), Ps_(i));
      for (int k = 0; k < r.size(); ++k) fb_(r.idx(k)) += r.N(k) * F;
    }
    fb_ -= br_.C() * wd;
    fb_ -= br_.K() * w;
    xdot.segment(0, nv_) = v;
    xdot.segment(nv_, nb_) = wd;
    xdot.segment(nv_ + nb_, nv_) = Mv_llt_.solve(fv_);
    if (br_.diagonal())
      xdot.segment(2 * nv_ + nb_, nb_) = fb_.cwiseQuotient(br_.M().diagonal());
    else
      xdot.segment(2 * nv_ + nb_, nb_) = Mb_ldlt_.solve(fb_);
  }

  /// Compressive tyre forces at state x (no tension), by the shared tyre law.
  void TyreForces(double t, const Eigen::VectorXd& x, Eigen::VectorXd& P) {
    const auto u = x.segment(0, nv_);
    const auto w = x.segment(nv_, nb_);
    const auto v = x.segment(nv_ + nb_, nv_);
    const auto wd = x.segment(2 * nv_ + nb_, nb_);
    const double L = br_.length(), V = c_.speed;
    const bool feedback = contact::RidesOnDeflection(c_.coupling);
    for (int i = 0; i < nt_; ++i) {
      const auto& ty = veh_.tyres()[static_cast<std::size_t>(i)];
      const double s = c_.TyreStation(i, t);
      contact::TyreRoad road;
      c_.PathOf(i).Evaluate(s, road.z, road.z_slope);
      const double xb = s - c_.bridge_start;
      const bool on_deck = contact::OnDeck(xb, L);
      if (on_deck) br_.Shape(xb, c_.TyreOffset(i), rows_[static_cast<std::size_t>(i)]);  // Rhs loads the girder with it
      if (feedback && on_deck) {
        const ShapeRow& r = rows_[static_cast<std::size_t>(i)];
        double slope = 0, vel = 0;
        for (int k = 0; k < r.size(); ++k) {
          road.d += r.N(k) * w(r.idx(k));
          slope += r.dN(k) * w(r.idx(k));
          vel += r.N(k) * wd(r.idx(k));
        }
        road.d_rate = vel + V * slope;
      }
      const double y = veh_.B().row(i).dot(u), yd = veh_.B().row(i).dot(v);
      Fnu_(i) = contact::WheelForce(c_, i, t);
      P(i) = contact::TyreForce(ty, Ps_(i), V, road, y, yd, Fnu_(i));
    }
  }

  /// Link-law forces at state x (and, when xdot is given, the rates of the laws' states).
  /// Set-valued laws are regularised here (Coulomb: F_c·tanh(ė/v_ε); LinkLaw::OdeForce).
  void LawForces(const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::VectorXd* xdot) {
    const auto u = x.segment(0, nv_);
    const auto v = x.segment(nv_ + nb_, nv_);
    const int h0 = 2 * (nv_ + nb_);
    for (int j = 0; j < nf_; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const LinkLawInstance& law = veh_.link_laws()[ju];
      const double e = veh_.LinkRows().row(law.link).dot(u);
      const double edot = veh_.LinkRows().row(law.link).dot(v);
      const int k = h0 + law_state0_[ju];
      double state = 0;
      F(j) = law.law->OdeForce(e, edot, x.data() + k, xdot ? xdot->data() + k : nullptr, v_eps_, &state);
      state_(j) = state;
    }
  }
  const Eigen::VectorXd& Ps() const { return Ps_; }
  const Eigen::VectorXd& wheel_forces() const { return Fnu_; }
  const Eigen::VectorXd& law_states() const { return state_; }
  int nv() const { return nv_; }
  int nb() const { return nb_; }
  int nf() const { return nf_; }

 private:
  const Crossing& c_;
  const VehicleModel& veh_;
  const Structure& br_;
  int nv_, nb_, nt_, nf_, nlaw_states_ = 0;
  std::vector<int> law_state0_;  // per law: its first state after [u, w, u̇, ẇ]
  Eigen::VectorXd Ps_, P_, fv_, fb_, F_, state_, Fnu_;
  double v_eps_;
  std::vector<ShapeRow> rows_;
  Eigen::LLT<Eigen::MatrixXd> Mv_llt_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Mb_ldlt_;
};

}  // namespace

TimeHistory RunCvode(const Crossing& c, const CvodeCrossingOptions& opt, RunSummary* summary) {
  c.Validate();
  if (!(opt.output_dt > 0)) throw InputError("output interval: must be > 0");
  if (!(opt.friction_velocity > 0)) throw InputError("friction velocity: must be > 0");
  CrossingOde ode(c, opt.friction_velocity);
  const int n = ode.size();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  // At rest in static equilibrium on the profile under the tyres (coupling/crossing.hpp).
  x0.segment(0, ode.nv()) = InitialState(c).u;
  std::vector<double> t_out;
  const long nout = static_cast<long>(std::ceil(c.duration / opt.output_dt - 1e-9));
  for (long k = 1; k <= nout; ++k) t_out.push_back(k * opt.output_dt);

  CvodeOptions co;
  co.method = "bdf";
  co.rtol = opt.rtol;
  co.atol_vector = Eigen::VectorXd::Constant(n, opt.atol);
  co.atol_vector.segment(ode.nv() + ode.nb(), ode.nv() + ode.nb()).setConstant(opt.atol * 100.0);
  // Leaf hysteresis forces [N]: atol in proportion to a force of a tyre's stiffness × atol.
  const int nh = n - 2 * (ode.nv() + ode.nb());
  if (nh > 0) co.atol_vector.tail(nh).setConstant(opt.atol * 1e6);
  // Never step over an output interval: from rest on a flat approach the error-controlled
  // step grows to seconds and would jump over the deck and the road features, which are short
  // events in time that CVODE only sees where it evaluates the right-hand side.
  co.max_step = opt.max_step == 0 ? opt.output_dt : opt.max_step;
  CrossingRecorder rec(c);
  Eigen::VectorXd P(c.vehicle->ntyres()), F(ode.nf());
  double peak = 0;
  Eigen::VectorXd xdot(n);
  auto on_output = [&](double t, const Eigen::VectorXd& x) {
    // Girder accelerations for the response columns (the right-hand side is a function of
    // (t, x) only: evaluating it here changes no state of the integration).
    if (rec.needs_girder_rates()) ode.Rhs(t, x, xdot);
    ode.TyreForces(t, x, P);
    ode.LawForces(x, F, nullptr);
    for (int i = 0; i < P.size(); ++i) peak = std::max(peak, P(i) / ode.Ps()(i));
    if (rec.needs_girder_rates())
      rec.Record(t, P, x.segment(0, ode.nv()), x.segment(ode.nv(), ode.nb()), F, ode.law_states(),
                 ode.wheel_forces(), x.segment(2 * ode.nv() + ode.nb(), ode.nb()),
                 xdot.segment(2 * ode.nv() + ode.nb(), ode.nb()));
    else
      rec.Record(t, P, x.segment(0, ode.nv()), x.segment(ode.nv(), ode.nb()), F, ode.law_states(),
                 ode.wheel_forces());
    if (opt.on_step)
      opt.on_step(t, x.segment(0, ode.nv()), x.segment(ode.nv() + ode.nb(), ode.nv()),
                  x.segment(ode.nv(), ode.nb()), x.segment(2 * ode.nv() + ode.nb(), ode.nb()), P);
  };
  on_output(0.0, x0);
  CvodeSummary cs = IntegrateCvode(ode, 0.0, x0, t_out, on_output, co);
  if (summary) {
    summary->steps = cs.steps;
    summary->peak_force_ratio = peak;
    summary->integrator = fmt::format("cvode(bdf, rtol={:.1e}, atol={:.1e} m)", opt.rtol, opt.atol);
    summary->message = fmt::format("{} steps, {} rhs evaluations, {} error-test failures: {}",
                                   cs.steps, cs.rhs_evals, cs.error_test_fails, cs.message);
  }
  return rec.Take();
}

}  // namespace vbi

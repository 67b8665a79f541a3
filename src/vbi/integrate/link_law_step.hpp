// link_law_step.hpp — the nonlinear link laws (Coulomb friction, leaf hysteresis, bump stops;
// vehicle/link_law.hpp: each law gives its row and state update, LinkLaw::StepRow/UpdateStep)
// inside Newmark's direct contact solve.
//
// Within a step the vehicle is linear apart from these laws and the tyres, so its motion is
// affine in the unknown forces: with F the law forces (F > 0 pulls a link together),
//     u_{n+1} = û + G_v (P − P_s) − G_l F,    G_l = K̂_v⁻¹ L_sᵀ,
//     e = L_s u_{n+1},   ė = a1·e − L_s h      (h: the velocity history of the step).
// Every law gives one equation per unknown, linear in (P, F) once its state is chosen:
//     tyre        in contact: the tyre law row of A;  lifted: P = 0
//     coulomb     stick: ė = 0 (velocity level, Moreau);  slip in direction s: F = s·F_c
//     leaf        F = g(e*) + g′(e*)(e − e*), g the exact branch of the Fancher law from the
//                 previous step's (h, e) — Newton on a monotone scalar law
//     bump stop   free: F = 0;  touching: F = k_b (e ∓ clearance)
// The state of every law is an active set, iterated until consistent (stick needs |F| ≤ F_c,
// slip needs s·ė ≥ 0, a lifted tyre must not press, a free stop must be inside its
// clearances, the leaf force must be on its branch). This is exact complementarity within
// the step for the set-valued laws; no regularisation is used.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "vbi/vehicle/vehicle_model.hpp"

namespace vbi {

class LinkLawStep {
 public:
  /// Kinv_v = K̂_v⁻¹, Gv = K̂_v⁻¹ Bᵀ, a1 = γ/(βΔt), Ps the static tyre loads.
  LinkLawStep(const VehicleModel& v, const Eigen::MatrixXd& Kinv_v, const Eigen::MatrixXd& Gv,
              const Eigen::VectorXd& Ps, double a1);
  int size() const { return nf_; }

  /// Solves the tyre forces P and the law forces together for the step ending at t.
  /// A: the tyre contact matrix (all tyres), Q: the tyre law at the predicted motion,
  /// e_t: each tyre's step stiffness (k_t + c_t a1), uhat, hv2: the vehicle predictor and
  /// velocity history. `active` is the tyre contact set (in: guess, out: solution).
  /// Throws SolverError if the state does not settle.
  /// sp0, Ks: each tyre's spring part k_t·δ = sp0 − Ks P (at F = 0): a tyre touches only
  /// while δ ≥ 0.
  void Solve(double t, const Eigen::MatrixXd& A, const Eigen::VectorXd& Q,
             const Eigen::VectorXd& e_t, const Eigen::VectorXd& sp0, const Eigen::MatrixXd& Ks,
             const Eigen::VectorXd& uhat, const Eigen::VectorXd& hv2, std::vector<char>& active,
             Eigen::VectorXd& P, long& iterations);
  /// Off the deck with every tyre down the tyre block is constant: A_off⁻¹ (the Newmark
  /// crossing's) lets the step eliminate the tyres and solve the laws alone (SolveOffDeck).
  void SetOffDeckOperator(const Eigen::MatrixXd& A_off_inv, const Eigen::VectorXd& e_t);
  /// The step off the deck with every tyre down: P0 = A_off⁻¹ Q are the tyre forces with the
  /// laws' forces zero. Returns false (nothing decided) if a tyre would lift: then Solve.
  bool SolveOffDeck(double t, const Eigen::VectorXd& P0, const Eigen::VectorXd& sp0,
                    const Eigen::MatrixXd& Ks, const Eigen::VectorXd& uhat,
                    const Eigen::VectorXd& hv2, Eigen::VectorXd& P, long& iterations);
  /// u −= G_l F: the laws' share of the step's motion.
  void AddToMotion(Eigen::VectorXd& u) const;
  /// Accepts the step (the leaf laws remember their force and extension).
  void Accept();

  /// Law forces [N] (F > 0 pulls the link together), in VehicleModel::link_laws() order.
  const Eigen::VectorXd& forces() const { return F_; }
  /// Law states: coulomb 0 stick, ±1 slip direction; leaf ±1 branch direction; bump stop
  /// +1 rebound stop, −1 jounce stop, 0 free.
  const Eigen::VectorXd& states() const { return state_; }

 private:
  const VehicleModel& v_;
  int nf_ = 0, nt_ = 0;
  double a1_ = 0;
  Eigen::MatrixXd Ls_, Gl_, BGl_, LsGv_, LsGl_;
  Eigen::VectorXd LsGvPs_, F_, state_, e_;
  std::vector<LawMemory> mem_;  // each law's mode, branch and previous step
  Eigen::MatrixXd Mx_, Mr_, S_, W_, Moff_;
  Eigen::VectorXd rhs_, e0_, ce_, x_, estar_, xr_, rhs_off_;
  std::vector<char> known_, known_off_, left_by_gap_;
  Eigen::VectorXd ktBGlF_;  // k_t ∘ (B G_l F): the laws' share of the tyres' spring parts
  std::vector<int> idx_;
  bool off_deck_ready_ = false;
  void LawRows(Eigen::MatrixXd& M, Eigen::VectorXd& rhs, std::vector<char>& known, int r0,
               int c0, const Eigen::VectorXd& ebase, const Eigen::MatrixXd* Ep,
               const Eigen::MatrixXd& EF, const Eigen::VectorXd& estar) const;
  bool UpdateLawStates(Eigen::VectorXd& estar);
};

}  // namespace vbi

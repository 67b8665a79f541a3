// modal_bridge.hpp — the modal reduction of an FE girder.
//
// u_FE ≈ Φ q with the lowest n mass-normalized modes of K φ = ω² M φ (Φᵀ M Φ = I), so
//     q̈ + diag(2 ζ_i ω_i) q̇ + diag(ω_i²) q = Φᵀ f,
// with ζ_i the modal ratio (damping kind "modal") or the Rayleigh ratio a0/(2ω_i) + a1 ω_i/2
// of the FE model (kind "rayleigh"). The mode shape φ_i(x) is the Hermite interpolation of
// the FE eigenvector, so w(x) = Σ φ_i(x) q_i is positive DOWNWARD like the FE model.
// Sign of each mode: its largest |w| is positive.
//
// The modes come from Spectra's shift-invert Lanczos (SymGEigsShiftSolver); Spectra is
// included only in modal_bridge.cpp.
#pragma once

#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/structure.hpp"

namespace vbi {

/// Modal reduction of an FeGirder (Clough & Penzien 2003, ch. 12): M = I, K = diag(ω²),
/// C = diag(2 ζ ω), diagonal() = true.
class ModalBridge : public Structure {
 public:
  /// The lowest `n_modes` modes of `fe`, or, when cutoff_hz > 0, all modes below
  /// cutoff_hz [Hz] (n_modes is then ignored). Throws InputError if more modes are asked
  /// than the FE model has or none lies below the cutoff, SolverError if the eigen solver
  /// fails.
  ModalBridge(FeGirder fe, int n_modes, double cutoff_hz = 0.0);
  /// From a spec: its n_modes, or all below its cutoff_hz when given.
  explicit ModalBridge(const BridgeSpec& spec);

  // --- Structure
  int ndof() const override { return n_; }
  const Eigen::SparseMatrix<double>& M() const override { return M_; }
  const Eigen::SparseMatrix<double>& C() const override { return C_; }
  const Eigen::SparseMatrix<double>& K() const override { return K_; }
  bool diagonal() const override { return true; }
  double length() const override { return fe_.length(); }
  /// idx = 0..n−1, N[k] = φ_k(x), dN[k] = φ_k'(x). O(n + log spans), no allocation once
  /// the row has n entries. Off the deck (x < 0 or x > length()) all weights are zero.
  void Shape(double x, double y, ShapeRow& row) const override;
  /// Mode-acceleration recovery on the FE girder the modes were taken from.
  std::unique_ptr<GirderResponses> Responses(std::vector<ResponseSection> sections) const override;
  /// "modal, 10 modes (5.55–48.7 Hz) of FE, 30 elements, 58 dof, Rayleigh 2 % at ...".
  std::string Describe() const override;

  // --- Modes
  /// The FE model the modes were taken from.
  const FeGirder& fe() const { return fe_; }
  /// Natural frequencies [Hz], ascending.
  const Eigen::VectorXd& frequencies_hz() const { return f_hz_; }
  /// Circular natural frequencies ω [rad/s], ascending.
  const Eigen::VectorXd& omega() const { return omega_; }
  /// Modal damping ratios ζ_i [-].
  const Eigen::VectorXd& damping_ratios() const { return zeta_; }
  /// FE eigenvectors (fe().ndof() × n), mass-normalized: Φᵀ M Φ = I.
  const Eigen::MatrixXd& modes() const { return phi_; }
  /// Effective modal mass of each mode for uniform vertical motion, as a fraction of the
  /// girder's total mass Σ m L [-]: (φᵢᵀ M r)² / Σ m L, r = 1 on every w coordinate.
  const Eigen::VectorXd& effective_mass_fraction() const { return meff_; }
  /// Deflection of mode k at station x [m per unit modal coordinate, kg^−1/2].
  double ModeShape(int k, double x) const;
  /// Slope of mode k at station x [1/m per unit modal coordinate].
  double ModeSlope(int k, double x) const;

  /// Eigen solver used: "Spectra shift-invert Lanczos" or "dense" (all FE modes asked).
  const std::string& solver() const { return solver_; }

 private:
  void Solve(int n_modes, double cutoff_hz);
  void Finish();

  FeGirder fe_;
  int n_ = 0;
  Eigen::VectorXd omega_, f_hz_, zeta_, meff_;
  Eigen::MatrixXd phi_;
  // Per element e, columns 4e..4e+3: coefficients c0..c3 (n each) of the cubic
  // φ_k(ξ) = c0 + c1 ξ + c2 ξ² + c3 ξ³, ξ = (x − x0)/h in [0, 1].
  Eigen::MatrixXd coef_;
  Eigen::SparseMatrix<double> M_, C_, K_;
  std::string solver_;
};

}  // namespace vbi

// fe_girder.hpp — the full finite-element model of a continuous girder.
//
// Euler–Bernoulli beam, 2-node Hermite elements with the nodal coordinates (w, θ):
// w is the deflection [m], positive DOWNWARD, θ = dw/dx [rad] its slope along the deck
// (x from the bridge start). Consistent mass, uniform EI and m within each span. Pinned
// supports at every span end remove the w coordinate of those nodes from the numbering, so
//     ndof = 2 · nodes − (spans + 1),
// numbered node by node from the bridge start (w before θ at a node that has both).
//
// Damping: Rayleigh C = a0 M + a1 K with ζ at two frequencies (default: the model's 1st and
// 3rd natural frequency), or modal C = M Φ diag(2 ζ ω) Φᵀ M over all modes (dense; every
// mode then has ratio ζ exactly).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/structure.hpp"

namespace vbi {

/// Euler–Bernoulli girder of Hermite beam elements (Przemieniecki 1968, ch. 5 and 11):
///   element stiffness  EI/h³ [12 6h −12 6h; 6h 4h² −6h 2h²; …],
///   consistent mass    m h/420 [156 22h 54 −13h; 22h 4h² 13h −3h²; …].
/// A loaded model never changes; solve state lives in the integrator.
class FeGirder : public Structure {
 public:
  /// One beam element: its left node, left station, length, section and coordinates.
  struct Element {
    int node = 0;       ///< left node index (right node is node + 1)
    int span = 0;       ///< span index
    double x0 = 0.0;    ///< station of the left node [m]
    double h = 0.0;     ///< element length [m]
    double EI = 0.0;    ///< bending stiffness [N·m²]
    double m = 0.0;     ///< mass per length [kg/m]
    std::array<int, 4> dof{};  ///< (w0, θ0, w1, θ1) coordinates; −1 where w is fixed
  };

  /// Builds the model. Throws InputError if the spec breaks a physical rule
  /// (ValidateBridge), SolverError if a frequency solve fails.
  explicit FeGirder(BridgeSpec spec);

  // --- Structure
  int ndof() const override { return ndof_; }
  const Eigen::SparseMatrix<double>& M() const override { return M_; }
  const Eigen::SparseMatrix<double>& C() const override { return C_; }
  const Eigen::SparseMatrix<double>& K() const override { return K_; }
  bool diagonal() const override { return false; }
  double length() const override { return length_; }
  /// Hermite shape values and slopes of the element containing x. Always 4 entries (the
  /// row never changes size, so Shape never allocates after the first call): at a pinned
  /// support the removed w coordinate is replaced by a zero-weight entry on that node's θ.
  /// x is clamped into [0, length()] to find the element; off the deck (x < 0 or
  /// x > length()) all weights are zero: no deflection, no slope. O(log spans).
  void Shape(double x, double y, ShapeRow& row) const override;
  std::unique_ptr<GirderResponses> Responses(std::vector<ResponseSection> sections) const override;
  /// "FE, 30 elements, 58 dof, Rayleigh 2 % at 5.55 and 9.27 Hz".
  std::string Describe() const override;

  // --- The model
  const BridgeSpec& spec() const { return spec_; }
  int nodes() const { return static_cast<int>(x_.size()); }
  int elements() const { return static_cast<int>(elements_.size()); }
  const Element& element(int e) const { return elements_[e]; }
  /// Stations of the nodes [m], from 0 to length().
  const std::vector<double>& node_stations() const { return x_; }
  /// Stations of the supports [m] (spans + 1 values).
  const std::vector<double>& support_stations() const { return span_start_; }
  /// Coordinate index of w at a node, or −1 at a support (w fixed).
  int w_dof(int node) const { return w_dof_[node]; }
  /// Coordinate index of θ at a node.
  int theta_dof(int node) const { return theta_dof_[node]; }
  /// Element containing station x (clamped to the deck). O(log spans), no allocation.
  int ElementAt(double x) const;

  // --- Loads and static solution
  /// Consistent load vector f = N(x)ᵀ P of a downward point force P [N] at station x [m].
  Eigen::VectorXd PointLoad(double x, double P) const;
  /// Deflection w(x) = N(x)·u [m, positive down] of a coordinate vector u.
  double Deflection(const Eigen::VectorXd& u, double x) const;
  /// Slope w'(x) [rad] of a coordinate vector u.
  double Slope(const Eigen::VectorXd& u, double x) const;
  /// Static coordinates u solving K u = f (sparse LDLᵀ). Throws SolverError on failure.
  Eigen::VectorXd StaticDeflection(const Eigen::VectorXd& f) const;

  // --- Natural frequencies
  /// Eigenpairs of K φ = ω² M φ: ω [rad/s] ascending and Φ with Φᵀ M Φ = I.
  struct Modes {
    Eigen::VectorXd omega;
    Eigen::MatrixXd phi;
  };
  /// All modes by a dense generalized eigen solve (Eigen's GeneralizedSelfAdjointEigenSolver
  /// on M φ = K φ / ω², which keeps the lowest modes accurate to round-off; O(ndof³): meant
  /// for tests and for models up to a few thousand coordinates).
  Modes DenseModes() const;
  /// All natural frequencies [Hz], ascending (dense solve).
  Eigen::VectorXd FrequenciesHz() const;
  /// The lowest n natural frequencies [Hz]: dense solve for small models, sparse subspace
  /// iteration (Bathe 1996, §11.6) above kDenseDofLimit coordinates.
  Eigen::VectorXd LowestFrequenciesHz(int n) const;
  /// Largest model solved densely by LowestFrequenciesHz.
  static constexpr int kDenseDofLimit = 800;

  // --- Damping
  /// Rayleigh coefficients of C = a0 M + a1 K: a0 [1/s], a1 [s] (both 0 for modal kind).
  double rayleigh_a0() const { return a0_; }
  double rayleigh_a1() const { return a1_; }
  /// The two frequencies [Hz] at which the Rayleigh ratio equals ζ (given or f1 and f3).
  const std::array<double, 2>& rayleigh_freqs_hz() const { return rayleigh_hz_; }
  /// Damping ratio [-] of a mode with circular frequency omega [rad/s] under this model's
  /// damping: a0/(2ω) + a1 ω/2 (Rayleigh) or ζ (modal).
  double DampingRatioAt(double omega) const;

 private:
  void Assemble();
  void BuildDamping();
  // Hermite values/slopes at local coordinate xi in [0, 1] of an element of length h.
  static void Hermite(double xi, double h, double N[4], double dN[4]);

  BridgeSpec spec_;
  double length_ = 0.0;
  int ndof_ = 0;
  std::vector<double> x_;           // node stations
  std::vector<int> w_dof_, theta_dof_;
  std::vector<Element> elements_;
  std::vector<std::array<int, 4>> shape_idx_;  // dof with the padding at supports
  std::vector<double> span_start_;  // spans + 1 support stations
  std::vector<int> span_first_;     // first element of each span
  std::vector<double> span_h_;      // element length in each span
  Eigen::SparseMatrix<double> M_, C_, K_;
  double a0_ = 0.0, a1_ = 0.0;
  std::array<double, 2> rayleigh_hz_{0.0, 0.0};
};

}  // namespace vbi

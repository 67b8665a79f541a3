// girder_responses.hpp — the responses engineers design with, recovered from a girder state:
// deflection, bending moment, shear and deck acceleration at named sections, and the support
// reactions.
//
// Conventions: x [m] from the deck start; w, loads and accelerations positive DOWNWARD (as the
// FE model); bending moment M SAGGING positive (tension at the bottom fibre); shear V = dM/dx
// (positive when the resultant of the forces left of the section is upward); reactions
// positive UPWARD.
//
// Recovery (no differentiation of displacements):
//   FE element end forces, the forces the rest of the structure puts on element e,
//       q_e = k_e (u_e + a1 u̇_e) + m_e a_e − f_e,      a = ü + (damping acceleration field)
//   with f_e the consistent loads of the point forces on the element and the mass-distributed
//   damping written as an acceleration field: Rayleigh C = a0 M + a1 K gives a = ü + a0 u̇ and
//   the stiffness term a1 k_e u̇_e; modal damping C = M Φ D Φᵀ M gives a = ü + Φ D Φᵀ M u̇
//   (D = diag(2 ζ ω)), exact rewriting of C u̇ = M (Φ D Φᵀ M u̇). Inside an element the free
//   body from its left node gives (p = −m a(s) the d'Alembert load density, P_j the point
//   forces on [x0, x]):
//       M(x) = T0 − Q0 (x − x0) − ∫ p(s)(x − s) ds − Σ P_j (x − s_j),
//       V(x) = −Q0 − ∫ p(s) ds − Σ P_j                       (3-point Gauss: exact for cubics)
//   and the reaction at a support node is R = −Σ q_e,w of the elements meeting there.
//   Because K u + C u̇ + M ü = f holds at every free coordinate, the end forces of two
//   elements at a node agree and the reactions balance loads plus inertia exactly.
//
//   Modal form: the mode-ACCELERATION method (the static response to the loads minus the
//   inertia and damping forces of the kept modes):
//       u_ma = K_FE⁻¹ (f − M_FE Φ (q̈ + D q̇)),     a = Φ (q̈ + D q̇),
//   then the same FE recovery. Static loads are carried exactly (u_ma = K⁻¹ f when q̈ = q̇ = 0),
//   the inertia and damping of the kept modes only: modes above the truncation contribute
//   their quasi-static part, not their dynamics. The deflection and acceleration at a section
//   are the modal ones, Σ φ_k(x) q_k and Σ φ_k(x) q̈_k (as the gauges), so they miss the
//   static deflection of the dropped modes (small: see docs/bridge_responses.md).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/modal_bridge.hpp"
#include "vbi/bridge/structure.hpp"

namespace vbi {

/// A named section of the deck where responses are recovered.
struct ResponseSection {
  std::string name;
  double station = 0;  ///< [m from the deck start]
};

/// The default sections: every support (A1, P1 … P(n−1), A2) and every midspan (M1 … Mn),
/// in station order.
std::vector<ResponseSection> DefaultSections(const std::vector<double>& support_stations);
/// Every section of a bridge file, in station order (at one station: defaults, then S<k>,
/// then the file's): the defaults (unless `[sections] defaults = false`), a section S<k> at
/// each k·`[sections] every` that is not already a default's station, and the `[[section]]`s.
std::vector<ResponseSection> ResponseSectionsOf(const BridgeSpec& spec);
/// Names of the supports: "A1", "P1", …, "A2".
std::vector<std::string> SupportNames(int supports);

/// A downward point force on the girder [N] at deck station x [m].
struct PointForce {
  double x = 0;
  double P = 0;
};

/// Responses at one instant (SI).
struct GirderResponseValues {
  std::vector<double> deflection;    ///< per section [m, down]
  std::vector<double> moment;        ///< per section [N·m, sagging +]
  std::vector<double> shear_left;    ///< per section, just left of it [N]; NaN at the deck start
  std::vector<double> shear_right;   ///< per section, just right of it [N]; NaN at the deck end
  std::vector<double> acceleration;  ///< per section [m/s², down]
  std::vector<double> reaction;      ///< per support [N, up]
};

/// Recovery of section forces and reactions for an FeGirder or a ModalBridge.
class GirderResponses {
 public:
  /// Recovery on an FE girder, or (modal non-null) on the modal form of it. Throws InputError
  /// if a section is off the deck or two sections share a name. Usually made by the structure
  /// itself: Structure::Responses.
  GirderResponses(const FeGirder& fe, const ModalBridge* modal, std::vector<ResponseSection> sections);
  GirderResponses(const FeGirder& fe, std::vector<ResponseSection> sections)
      : GirderResponses(fe, nullptr, std::move(sections)) {}

  const std::vector<ResponseSection>& sections() const { return sections_; }
  const std::vector<std::string>& support_names() const { return support_names_; }
  const std::vector<double>& support_stations() const { return fe_->support_stations(); }
  /// Whether section i lies at an interior support (its shear has two sides) or at the deck
  /// start / end (one side).
  bool at_interior_support(int i) const { return kind_[static_cast<std::size_t>(i)] == 1; }
  bool at_deck_start(int i) const { return kind_[static_cast<std::size_t>(i)] == 2; }
  bool at_deck_end(int i) const { return kind_[static_cast<std::size_t>(i)] == 3; }
  bool modal() const { return modal_ != nullptr; }
  const FeGirder& fe() const { return *fe_; }

  /// Responses of the structure's state: coordinates q, q̇, q̈ of `s` (FE or modal) under the
  /// point forces `loads` (what the girder carries at that instant).
  void Dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
               const std::vector<PointForce>& loads, GirderResponseValues& out) const;
  /// Static responses of the full FE girder, K u = f (the static crawl, both forms).
  void Static(const std::vector<PointForce>& loads, GirderResponseValues& out) const;

 private:
  Eigen::VectorXd Loads(const std::vector<PointForce>& loads) const;
  // u, a: FE coordinates (size fe ndof), ud1: the stiffness-proportional damping term a1 u̇.
  void Recover(const Eigen::VectorXd& u, const Eigen::VectorXd& a, const Eigen::VectorXd* ud1,
               const std::vector<PointForce>& loads, GirderResponseValues& out) const;
  Eigen::Vector4d EndForces(int e, const Eigen::VectorXd& u, const Eigen::VectorXd& a,
                            const Eigen::VectorXd* ud1, const std::vector<PointForce>& loads) const;
  // Moment and shear at x inside element e (x0 <= x <= x0 + h), loads with s <= x included.
  void Cut(int e, double x, const Eigen::Vector4d& q, const Eigen::VectorXd& a,
           const std::vector<PointForce>& loads, double& M, double& V) const;

  const Structure& s_;
  const FeGirder* fe_ = nullptr;
  const ModalBridge* modal_ = nullptr;
  std::vector<ResponseSection> sections_;
  std::vector<std::string> support_names_;
  std::vector<int> kind_;             // 0 inside, 1 interior support, 2 deck start, 3 deck end
  std::vector<int> elem_left_, elem_right_;  // element just left / right of each section (−1)
  std::vector<int> support_node_;     // node index of each support
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;  // FE K
  Eigen::MatrixXd MPhi_;              // modal form: M_FE Φ
  Eigen::VectorXd two_zeta_omega_;    // modal form: diag D
  Eigen::MatrixXd G_;                 // FE with modal damping: Φ D Φᵀ M
  std::vector<Eigen::Matrix4d> ke_, me_;
  std::vector<ShapeRow> rows_;        // Structure shape rows of the sections
};

}  // namespace vbi

// structure.hpp — the interface the coupling sees of a bridge: a linear structure
//     M ü + C u̇ + K u = f
// in generalized coordinates u (FE nodal displacements/rotations, or modal coordinates),
// with deflection w(x, y) = N(x, y)·u at deck point (x, y) — station x [m from the bridge
// start] and lateral offset y [m from the structure's reference line, + to the left of the
// direction of travel] — positive DOWNWARD, and a point force P (downward) at (x, y) entering
// as f += N(x, y)ᵀ P (consistent nodal loads). The full FE girder and its modal reduction
// implement it (a line girder: N does not depend on y); a grillage or plate would too, and
// say so with varies_across().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace vbi {

class GirderResponses;   // bridge/girder_responses.hpp
struct ResponseSection;  // bridge/girder_responses.hpp

/// Shape functions of the deflection at one station: w = Σ N[k] u[idx[k]], w' = Σ dN[k] u[idx[k]].
/// Only the non-zero entries are stored (4 for a Hermite beam element, n for n modes).
struct ShapeRow {
  Eigen::VectorXi idx;  ///< generalized-coordinate indices
  Eigen::VectorXd N;    ///< deflection shape values [m per unit coordinate]
  Eigen::VectorXd dN;   ///< slope dN/dx [1/m per unit coordinate]
  int size() const { return static_cast<int>(idx.size()); }
};

class Structure {
 public:
  virtual ~Structure() = default;
  /// Number of generalized coordinates.
  virtual int ndof() const = 0;
  /// Mass, damping and stiffness matrices in generalized coordinates (SI).
  virtual const Eigen::SparseMatrix<double>& M() const = 0;
  virtual const Eigen::SparseMatrix<double>& C() const = 0;
  virtual const Eigen::SparseMatrix<double>& K() const = 0;
  /// True when M, C, K are diagonal (modal form): integrators may then work per coordinate,
  /// and every shape row lists all coordinates in order (idx = 0..ndof−1).
  virtual bool diagonal() const = 0;
  /// Deck length [m]; stations outside [0, length()] have no deflection.
  virtual double length() const = 0;
  /// Shape functions at deck point (x, y), x in [0, length()]. Fills `row` (reusing its
  /// storage). A line girder ignores y.
  virtual void Shape(double x, double y, ShapeRow& row) const = 0;
  /// True when the response varies across the deck: two load points at one station but at
  /// different offsets then have different shape rows (integrators may share a row between
  /// tyres only when they are at the same point, or at one station of a structure that does not
  /// vary across). A line girder: false.
  virtual bool varies_across() const { return false; }
  /// Short description for reports ("FE, 30 elements, 58 dof", "modal, 10 modes").
  virtual std::string Describe() const = 0;
  /// Section forces, reactions and deck accelerations at `sections` (bridge/
  /// girder_responses.hpp), if this structure can recover them; null when it cannot (no
  /// response channels are then recorded). A declared capability: no caller asks which class a
  /// structure is. Throws InputError for a section off the deck or a repeated name.
  virtual std::unique_ptr<GirderResponses> Responses(std::vector<ResponseSection> sections) const;
};

/// Largest model a dense O(n³) solve or a dense n × n matrix is formed for (a dense
/// generalized eigen solve of 4000 coordinates holds ~0.6 GB and takes about a minute; the
/// sparse paths have no such limit). Above it CheckDenseSize refuses, so that no command
/// silently spends minutes and gigabytes where the sparse path takes seconds.
inline constexpr int kDenseStructureLimit = 4000;

/// Throws SolverError naming `what` when a dense solve of `ndof` coordinates exceeds
/// kDenseStructureLimit (with the memory it would need and what to use instead).
void CheckDenseSize(int ndof, const char* what, const char* instead);

/// The lowest natural frequencies [Hz] of a structure, ascending: at least the lowest `n`
/// (all of them for a model of at most FeGirder::kDenseDofLimit coordinates), and with
/// cutoff_hz > 0 every one below the cutoff and the first above it. Small models are solved
/// densely (exactly as always); larger ones by shift-invert Lanczos on the sparse K and M
/// (Spectra): time and memory in proportion to the model, never a dense solve of it.
std::vector<double> LowestFrequenciesHz(const Structure& s, int n, double cutoff_hz = 0.0);

}  // namespace vbi

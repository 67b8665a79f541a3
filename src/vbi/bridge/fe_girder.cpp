// fe_girder.cpp — assembly, shape functions, static and eigen solves of the FE girder.
#include "vbi/bridge/fe_girder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Lowest n eigenvalues λ = ω² of K φ = λ M φ by subspace iteration with q = max(2n, n + 8)
// vectors (Bathe 1996, §11.6). Each step: Y = K⁻¹ M X, Rayleigh–Ritz on span(Y).
Eigen::VectorXd LowestEigenvaluesSubspace(const SpMat& K, const SpMat& M, int n) {
  const int N = static_cast<int>(K.rows());
  const int q = std::min(N, std::max(2 * n, n + 8));
  Eigen::SimplicialLDLT<SpMat> ldlt(K);
  if (ldlt.info() != Eigen::Success)
    throw SolverError("FE girder: K is not positive definite (sparse LDLT failed); "
                      "is every span supported?");
  // Start vectors: diag(M) (excites every coordinate) and seeded pseudo-random vectors.
  std::mt19937 rng(20240601u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd X(N, q);
  X.col(0) = Eigen::VectorXd(M.diagonal());
  for (int j = 1; j < q; ++j)
    for (int i = 0; i < N; ++i) X(i, j) = u(rng);

  // Ritz values converge from above at the rate r = λ_i / λ_{q+1} per step, so a change
  // below 1e-10 leaves an error below 1e-10 · r/(1 − r). Tighter stops can stall: the
  // round-off of K⁻¹ on a fine mesh (cond K ~ (L/h)⁴) puts ~1e-12 noise on the Ritz values.
  constexpr double kRelTol = 1e-10;
  constexpr int kMaxIter = 500;
  Eigen::VectorXd old = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (int it = 0; it < kMaxIter; ++it) {
    Eigen::MatrixXd Y = ldlt.solve(M * X);
    Eigen::MatrixXd Kr = Y.transpose() * (K * Y);
    Eigen::MatrixXd Mr = Y.transpose() * (M * Y);
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
    if (es.info() != Eigen::Success)
      throw SolverError("FE girder: subspace iteration: projected eigenproblem failed");
    X = Y * es.eigenvectors();
    Eigen::VectorXd lambda = es.eigenvalues().head(n);
    if (((lambda - old).array().abs() <= kRelTol * lambda.array().abs()).all()) return lambda;
    old = lambda;
  }
  throw SolverError(fmt::format(
      "FE girder: subspace iteration for the lowest {} frequencies did not converge in {} "
      "iterations",
      n, kMaxIter));
}

}  // namespace

FeGirder::FeGirder(BridgeSpec spec) : spec_(std::move(spec)) {
  ValidateBridge(spec_);
  Assemble();
  BuildDamping();
}

void FeGirder::Hermite(double xi, double h, double N[4], double dN[4]) {
  const double xi2 = xi * xi, xi3 = xi2 * xi;
  N[0] = 1.0 - 3.0 * xi2 + 2.0 * xi3;
  N[1] = h * (xi - 2.0 * xi2 + xi3);
  N[2] = 3.0 * xi2 - 2.0 * xi3;
  N[3] = h * (xi3 - xi2);
  const double inv_h = 1.0 / h;
  dN[0] = 6.0 * (xi2 - xi) * inv_h;
  dN[1] = 1.0 - 4.0 * xi + 3.0 * xi2;
  dN[2] = 6.0 * (xi - xi2) * inv_h;
  dN[3] = 3.0 * xi2 - 2.0 * xi;
}

void FeGirder::Assemble() {
  const int nspans = static_cast<int>(spec_.spans.size());
  const int nelem = spec_.total_elements();
  const int nnodes = nelem + 1;

  // Mesh: supports at the span ends, equal elements within a span.
  span_start_ = spec_.support_stations();
  length_ = span_start_.back();
  x_.assign(nnodes, 0.0);
  std::vector<bool> support(nnodes, false);
  elements_.clear();
  span_first_.clear();
  span_h_.clear();
  int node = 0;
  for (int s = 0; s < nspans; ++s) {
    const SpanSpec& sp = spec_.spans[s];
    const double h = sp.length / sp.elements;
    span_first_.push_back(static_cast<int>(elements_.size()));
    span_h_.push_back(h);
    support[node] = true;
    for (int j = 0; j < sp.elements; ++j) {
      x_[node + j] = span_start_[s] + j * h;
      Element el;
      el.node = node + j;
      el.span = s;
      el.x0 = x_[node + j];
      el.h = h;
      el.EI = sp.EI;
      el.m = sp.mass_per_length;
      elements_.push_back(el);
    }
    node += sp.elements;
  }
  x_[nnodes - 1] = length_;
  support[nnodes - 1] = true;

  // Numbering: node by node, w (unless at a support) then θ.
  w_dof_.assign(nnodes, -1);
  theta_dof_.assign(nnodes, -1);
  int next = 0;
  for (int i = 0; i < nnodes; ++i) {
    if (!support[i]) w_dof_[i] = next++;
    theta_dof_[i] = next++;
  }
  ndof_ = next;
  VBI_CHECK(ndof_ == 2 * nnodes - (nspans + 1), "FE numbering");

  shape_idx_.resize(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    Element& el = elements_[e];
    const int i = el.node, j = el.node + 1;
    el.dof = {w_dof_[i], theta_dof_[i], w_dof_[j], theta_dof_[j]};
    shape_idx_[e] = {w_dof_[i] >= 0 ? w_dof_[i] : theta_dof_[i], theta_dof_[i],
                     w_dof_[j] >= 0 ? w_dof_[j] : theta_dof_[j], theta_dof_[j]};
  }

  // Element matrices, assembled by triplets (removed coordinates skipped).
  std::vector<Eigen::Triplet<double>> tk, tm;
  tk.reserve(16 * elements_.size());
  tm.reserve(16 * elements_.size());
  for (const Element& el : elements_) {
    const double h = el.h, h2 = h * h;
    Eigen::Matrix4d ke, me;
    ke << 12, 6 * h, -12, 6 * h,
          6 * h, 4 * h2, -6 * h, 2 * h2,
          -12, -6 * h, 12, -6 * h,
          6 * h, 2 * h2, -6 * h, 4 * h2;
    ke *= el.EI / (h2 * h);
    me << 156, 22 * h, 54, -13 * h,
          22 * h, 4 * h2, 13 * h, -3 * h2,
          54, 13 * h, 156, -22 * h,
          -13 * h, -3 * h2, -22 * h, 4 * h2;
    me *= el.m * h / 420.0;
    for (int a = 0; a < 4; ++a) {
      if (el.dof[a] < 0) continue;
      for (int b = 0; b < 4; ++b) {
        if (el.dof[b] < 0) continue;
        tk.emplace_back(el.dof[a], el.dof[b], ke(a, b));
        tm.emplace_back(el.dof[a], el.dof[b], me(a, b));
      }
    }
  }
  K_.resize(ndof_, ndof_);
  M_.resize(ndof_, ndof_);
  K_.setFromTriplets(tk.begin(), tk.end());
  M_.setFromTriplets(tm.begin(), tm.end());
  K_.makeCompressed();
  M_.makeCompressed();
}

void FeGirder::BuildDamping() {
  const double zeta = spec_.damping_ratio;
  C_.resize(ndof_, ndof_);
  if (spec_.damping_kind == "modal") {
    a0_ = a1_ = 0.0;
    if (zeta == 0.0) return;
    // C = M Φ diag(2 ζ ω) Φᵀ M: Φᵀ C Φ = diag(2 ζ ω) for every mode.
    const Modes md = DenseModes();
    const Eigen::MatrixXd MPhi = M_ * md.phi;
    const Eigen::VectorXd c = 2.0 * zeta * md.omega;
    const Eigen::MatrixXd Cd = MPhi * c.asDiagonal() * MPhi.transpose();
    C_ = Cd.sparseView();
    return;
  }

  // Rayleigh: ζ(ω) = a0/(2ω) + a1 ω/2 equals ζ at ω1 and ω2.
  if (spec_.rayleigh_freqs_hz[0] > 0.0) {
    rayleigh_hz_ = spec_.rayleigh_freqs_hz;
  } else {
    const Eigen::VectorXd f = LowestFrequenciesHz(std::min(3, ndof_));
    rayleigh_hz_ = {f(0), f(f.size() - 1)};
  }
  const double w1 = kTwoPi * rayleigh_hz_[0], w2 = kTwoPi * rayleigh_hz_[1];
  if (w1 == w2) {
    a0_ = 0.0;
    a1_ = 2.0 * zeta / w1;
  } else {
    a0_ = 2.0 * zeta * w1 * w2 / (w1 + w2);
    a1_ = 2.0 * zeta / (w1 + w2);
  }
  if (zeta == 0.0) return;
  C_ = a0_ * M_ + a1_ * K_;
  C_.makeCompressed();
}

double FeGirder::DampingRatioAt(double omega) const {
  if (spec_.damping_kind == "modal") return spec_.damping_ratio;
  return a0_ / (2.0 * omega) + a1_ * omega / 2.0;
}

int FeGirder::ElementAt(double x) const {
  const int nspans = static_cast<int>(span_h_.size());
  // Span: last support station <= x (binary search over spans + 1 stations).
  int s = static_cast<int>(std::upper_bound(span_start_.begin(), span_start_.end(), x) -
                           span_start_.begin()) - 1;
  s = std::clamp(s, 0, nspans - 1);
  const int ne = spec_.spans[s].elements;
  int local = static_cast<int>(std::floor((x - span_start_[s]) / span_h_[s]));
  local = std::clamp(local, 0, ne - 1);
  return span_first_[s] + local;
}

void FeGirder::Shape(double x, double /*y: a line girder*/, ShapeRow& row) const {
  if (row.idx.size() != 4) {
    row.idx.resize(4);
    row.N.resize(4);
    row.dN.resize(4);
  }
  const double xc = std::clamp(x, 0.0, length_);
  const int e = ElementAt(xc);
  const Element& el = elements_[e];
  const std::array<int, 4>& idx = shape_idx_[e];
  for (int k = 0; k < 4; ++k) row.idx[k] = idx[k];
  if (x < 0.0 || x > length_) {
    row.N.setZero();
    row.dN.setZero();
    return;
  }
  const double xi = std::clamp((xc - el.x0) / el.h, 0.0, 1.0);
  double N[4], dN[4];
  Hermite(xi, el.h, N, dN);
  for (int k = 0; k < 4; ++k) {
    const bool active = el.dof[k] >= 0;
    row.N[k] = active ? N[k] : 0.0;
    row.dN[k] = active ? dN[k] : 0.0;
  }
}

std::string FeGirder::Describe() const {
  std::string damping;
  if (spec_.damping_ratio == 0.0)
    damping = "undamped";
  else if (spec_.damping_kind == "modal")
    damping = fmt::format("modal damping {:.3g} %", 100.0 * spec_.damping_ratio);
  else
    damping = fmt::format("Rayleigh {:.3g} % at {:.3g} and {:.3g} Hz",
                          100.0 * spec_.damping_ratio, rayleigh_hz_[0], rayleigh_hz_[1]);
  return fmt::format("FE, {} elements, {} dof, {}", elements(), ndof_, damping);
}

Eigen::VectorXd FeGirder::PointLoad(double x, double P) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(ndof_);
  ShapeRow row;
  Shape(x, 0.0, row);
  for (int k = 0; k < row.size(); ++k) f(row.idx[k]) += row.N[k] * P;
  return f;
}

double FeGirder::Deflection(const Eigen::VectorXd& u, double x) const {
  ShapeRow row;
  Shape(x, 0.0, row);
  double w = 0.0;
  for (int k = 0; k < row.size(); ++k) w += row.N[k] * u(row.idx[k]);
  return w;
}

double FeGirder::Slope(const Eigen::VectorXd& u, double x) const {
  ShapeRow row;
  Shape(x, 0.0, row);
  double s = 0.0;
  for (int k = 0; k < row.size(); ++k) s += row.dN[k] * u(row.idx[k]);
  return s;
}

Eigen::VectorXd FeGirder::StaticDeflection(const Eigen::VectorXd& f) const {
  VBI_CHECK(f.size() == ndof_, "load vector size");
  Eigen::SimplicialLDLT<SpMat> ldlt(K_);
  if (ldlt.info() != Eigen::Success)
    throw SolverError("FE girder: static solve: K is not positive definite (LDLT failed)");
  Eigen::VectorXd u = ldlt.solve(f);
  if (ldlt.info() != Eigen::Success) throw SolverError("FE girder: static solve failed");
  return u;
}

FeGirder::Modes FeGirder::DenseModes() const {
  // Solved as M φ = μ K φ, μ = 1/ω²: a symmetric eigen solver is accurate relative to the
  // largest eigenvalue, so this form gets the LOWEST modes (largest μ) to round-off, while
  // K φ = ω² M φ loses them on fine meshes (measured: 2e-7 on f1 at 898 dof, vs 1e-10).
  CheckDenseSize(ndof_, "FE girder: a dense solve for all modes",
                 "use [damping] kind = \"rayleigh\" (modal damping needs every mode) or fewer elements");
  const Eigen::MatrixXd Kd(K_), Md(M_);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Md, Kd);
  if (es.info() != Eigen::Success)
    throw SolverError(fmt::format(
        "FE girder: dense generalized eigen solve of {} dof failed (K not positive definite?)",
        ndof_));
  // μ ascending → ω ascending is the reverse order; φᵀ K φ = 1 → φᵀ M φ = μ.
  Modes out;
  out.omega.resize(ndof_);
  out.phi.resize(ndof_, ndof_);
  for (int i = 0; i < ndof_; ++i) {
    const int j = ndof_ - 1 - i;
    const double mu = es.eigenvalues()(j);
    VBI_CHECK(mu > 0.0, "M is not positive definite");
    out.omega(i) = 1.0 / std::sqrt(mu);
    out.phi.col(i) = es.eigenvectors().col(j) / std::sqrt(mu);
  }
  return out;
}

Eigen::VectorXd FeGirder::FrequenciesHz() const { return DenseModes().omega / kTwoPi; }

Eigen::VectorXd FeGirder::LowestFrequenciesHz(int n) const {
  VBI_CHECK(n >= 1 && n <= ndof_, fmt::format("n = {} of {} dof", n, ndof_));
  if (ndof_ <= kDenseDofLimit) return FrequenciesHz().head(n);
  return LowestEigenvaluesSubspace(K_, M_, n).cwiseMax(0.0).cwiseSqrt() / kTwoPi;
}

}  // namespace vbi

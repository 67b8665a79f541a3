// modal_bridge.cpp — modes of the FE girder by Spectra (the only file that includes it),
// mass normalization, sign convention and the per-element mode-shape polynomials.
#include "vbi/bridge/modal_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Shift σ [rad²/s²] of the shift-invert transform. Slightly negative so that K − σM stays
// positive definite even for a nearly singular K; bridges have ω1² ≫ 1 rad²/s² (f1 ≫ 0.16 Hz),
// so the modes nearest σ are still the lowest ones.
constexpr double kShift = -1.0;
// Lanczos convergence tolerance on the Ritz values (relative); Spectra's default.
constexpr double kLanczosTol = 1e-10;
constexpr int kLanczosMaxIter = 1000;
// Below this size the dense solve is both faster and exact; Spectra also needs nev < ndof.
constexpr int kDenseBelow = 24;

struct Eigenpairs {
  Eigen::VectorXd lambda;  // ω² ascending
  Eigen::MatrixXd vec;
};

std::string Why(Spectra::CompInfo info) {
  switch (info) {
    case Spectra::CompInfo::Successful: return "successful";
    case Spectra::CompInfo::NotComputed: return "not computed";
    case Spectra::CompInfo::NotConverging: return "some eigenvalues did not converge";
    case Spectra::CompInfo::NumericalIssue: return "numerical issue (matrix not positive definite?)";
  }
  return "unknown status";
}

// The lowest nev eigenpairs of K φ = λ M φ by shift-invert Lanczos around kShift.
Eigenpairs SpectraLowest(const SpMat& K, const SpMat& M, int nev) {
  using OpType = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOpType = Spectra::SparseSymMatProd<double>;
  const int N = static_cast<int>(K.rows());
  const int ncv = std::min(N, std::max(2 * nev + 1, nev + 20));
  Eigenpairs out;
  try {
    OpType op(K, M);
    BOpType bop(M);
    Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> eigs(
        op, bop, nev, ncv, kShift);
    eigs.init();
    const Eigen::Index nconv = eigs.compute(Spectra::SortRule::LargestMagn, kLanczosMaxIter,
                                            kLanczosTol, Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful)
      throw SolverError(fmt::format(
          "modal bridge: Spectra shift-invert Lanczos for the lowest {} modes of {} dof: {} "
          "({} converged after {} iterations)",
          nev, N, Why(eigs.info()), nconv, eigs.num_iterations()));
    out.lambda = eigs.eigenvalues();
    out.vec = eigs.eigenvectors();
  } catch (const SolverError&) {
    throw;
  } catch (const std::exception& e) {
    // Spectra reports factorization failures of K − σM as std::invalid_argument.
    throw SolverError(fmt::format("modal bridge: Spectra eigen solve of {} dof failed: {}", N,
                                  e.what()));
  }
  return out;
}

Eigenpairs DenseAll(const FeGirder& fe) {
  FeGirder::Modes m = fe.DenseModes();
  return {m.omega.array().square().matrix(), std::move(m.phi)};
}

// Lowest nev pairs: dense for tiny models or when (nearly) all modes are asked.
Eigenpairs Lowest(const FeGirder& fe, int nev, std::string& solver) {
  const int N = fe.ndof();
  if (N < kDenseBelow || nev >= N - 1) {
    solver = "dense";
    Eigenpairs all = DenseAll(fe);
    return {all.lambda.head(nev), all.vec.leftCols(nev)};
  }
  solver = "Spectra shift-invert Lanczos";
  return SpectraLowest(fe.K(), fe.M(), nev);
}

}  // namespace

ModalBridge::ModalBridge(FeGirder fe, int n_modes, double cutoff_hz) : fe_(std::move(fe)) {
  Solve(n_modes, cutoff_hz);
  Finish();
}

ModalBridge::ModalBridge(const BridgeSpec& spec)
    : ModalBridge(FeGirder(spec), spec.n_modes, spec.cutoff_hz) {}

void ModalBridge::Solve(int n_modes, double cutoff_hz) {
  const int N = fe_.ndof();
  const std::string& name = fe_.spec().name;
  Eigenpairs ep;
  if (cutoff_hz > 0.0) {
    // All modes below the cutoff: ask for more until the last one found is above it.
    const double lambda_cut = std::pow(kTwoPi * cutoff_hz, 2);
    int nev = std::min(N, 12);
    for (;;) {
      ep = Lowest(fe_, nev, solver_);
      if (ep.lambda.maxCoeff() >= lambda_cut || nev == N) break;
      nev = std::min(N, 2 * nev);
    }
    const int below = static_cast<int>((ep.lambda.array() < lambda_cut).count());
    if (below == 0)
      throw InputError(fmt::format(
          "bridge \"{}\": cutoff = {:.4g} Hz: no natural frequency lies below it (f1 = {:.4g} Hz)",
          name, cutoff_hz, std::sqrt(ep.lambda.minCoeff()) / kTwoPi));
    // Keep the `below` smallest (sorted in Finish).
    std::vector<int> order(ep.lambda.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return ep.lambda(a) < ep.lambda(b); });
    Eigenpairs kept{Eigen::VectorXd(below), Eigen::MatrixXd(N, below)};
    for (int i = 0; i < below; ++i) {
      kept.lambda(i) = ep.lambda(order[i]);
      kept.vec.col(i) = ep.vec.col(order[i]);
    }
    ep = std::move(kept);
  } else {
    if (n_modes < 1)
      throw InputError(fmt::format("bridge \"{}\": modes = {}: must be >= 1", name, n_modes));
    if (n_modes > N)
      throw InputError(fmt::format(
          "bridge \"{}\": modes = {}: the FE model has only {} coordinates ({}); ask for "
          "fewer modes or use more elements",
          name, n_modes, N, fe_.Describe()));
    ep = Lowest(fe_, n_modes, solver_);
  }
  if (ep.lambda.size() == 0 || !ep.lambda.allFinite() || !ep.vec.allFinite())
    throw SolverError(fmt::format("modal bridge \"{}\": eigen solve returned no usable modes",
                                  name));

  // Ascending order (whatever the solver's).
  const int n = static_cast<int>(ep.lambda.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ep.lambda(a) < ep.lambda(b); });
  n_ = n;
  omega_.resize(n);
  phi_.resize(N, n);
  for (int i = 0; i < n; ++i) {
    omega_(i) = std::sqrt(std::max(0.0, ep.lambda(order[i])));
    phi_.col(i) = ep.vec.col(order[i]);
  }
}

void ModalBridge::Finish() {
  const int N = fe_.ndof();
  const int n = n_;
  std::vector<int> w_rows;
  for (int i = 0; i < fe_.nodes(); ++i)
    if (fe_.w_dof(i) >= 0) w_rows.push_back(fe_.w_dof(i));

  // Mass normalization Φᵀ M Φ = I and sign: the largest |w| positive; of peaks equal to
  // 1e-6 (symmetric bridges: antisymmetric modes) the one nearest the bridge start.
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd v = phi_.col(k);
    const double mass = v.dot(fe_.M() * v);
    VBI_CHECK(mass > 0.0, "modal mass of an eigenvector is not positive");
    v /= std::sqrt(mass);
    double peak = 0.0;
    for (int r : w_rows) peak = std::max(peak, std::abs(v(r)));
    for (int r : w_rows) {
      if (std::abs(v(r)) >= (1.0 - 1e-6) * peak) {
        if (v(r) < 0.0) v = -v;
        break;
      }
    }
    phi_.col(k) = v;
  }

  f_hz_ = omega_ / kTwoPi;
  zeta_.resize(n);
  for (int k = 0; k < n; ++k) zeta_(k) = fe_.DampingRatioAt(omega_(k));

  // Effective mass fraction for uniform vertical motion r (1 on every w coordinate).
  Eigen::VectorXd r = Eigen::VectorXd::Zero(N);
  for (int row : w_rows) r(row) = 1.0;
  double total_mass = 0.0;
  for (const SpanSpec& s : fe_.spec().spans) total_mass += s.mass_per_length * s.length;
  const Eigen::VectorXd gamma = phi_.transpose() * (fe_.M() * r);
  meff_ = gamma.array().square().matrix() / total_mass;

  // Diagonal modal matrices (explicit diagonal entries, also when zero).
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  for (int k = 0; k < n; ++k) {
    tm.emplace_back(k, k, 1.0);
    tc.emplace_back(k, k, 2.0 * zeta_(k) * omega_(k));
    tk.emplace_back(k, k, omega_(k) * omega_(k));
  }
  M_.resize(n, n);
  C_.resize(n, n);
  K_.resize(n, n);
  M_.setFromTriplets(tm.begin(), tm.end());
  C_.setFromTriplets(tc.begin(), tc.end());
  K_.setFromTriplets(tk.begin(), tk.end());

  // Mode-shape cubics per element from the Hermite nodal values (w, θ) of each mode:
  // φ(ξ) = N1 w0 + N2 θ0 + N3 w1 + N4 θ1 expanded in powers of ξ.
  const int ne = fe_.elements();
  coef_.resize(n, 4 * ne);
  for (int e = 0; e < ne; ++e) {
    const FeGirder::Element& el = fe_.element(e);
    const double h = el.h;
    for (int k = 0; k < n; ++k) {
      auto at = [&](int d) { return d >= 0 ? phi_(d, k) : 0.0; };
      const double w0 = at(el.dof[0]), t0 = at(el.dof[1]), w1 = at(el.dof[2]), t1 = at(el.dof[3]);
      coef_(k, 4 * e + 0) = w0;
      coef_(k, 4 * e + 1) = h * t0;
      coef_(k, 4 * e + 2) = -3.0 * w0 - 2.0 * h * t0 + 3.0 * w1 - h * t1;
      coef_(k, 4 * e + 3) = 2.0 * w0 + h * t0 - 2.0 * w1 + h * t1;
    }
  }
}

void ModalBridge::Shape(double x, double /*y: modes of a line girder*/, ShapeRow& row) const {
  if (row.idx.size() != n_) {
    row.idx.resize(n_);
    row.N.resize(n_);
    row.dN.resize(n_);
  }
  // idx is rewritten every call (O(n)) so a row reused from another structure is right.
  for (int k = 0; k < n_; ++k) row.idx[k] = k;
  const double L = fe_.length();
  if (x < 0.0 || x > L) {
    row.N.setZero();
    row.dN.setZero();
    return;
  }
  const int e = fe_.ElementAt(x);
  const FeGirder::Element& el = fe_.element(e);
  const double xi = std::clamp((x - el.x0) / el.h, 0.0, 1.0);
  const auto c0 = coef_.col(4 * e), c1 = coef_.col(4 * e + 1), c2 = coef_.col(4 * e + 2),
             c3 = coef_.col(4 * e + 3);
  row.N = c0 + xi * (c1 + xi * (c2 + xi * c3));
  row.dN = (c1 + xi * (2.0 * c2 + (3.0 * xi) * c3)) * (1.0 / el.h);
}

double ModalBridge::ModeShape(int k, double x) const {
  VBI_CHECK(k >= 0 && k < n_, "mode index");
  if (x < 0.0 || x > fe_.length()) return 0.0;
  const int e = fe_.ElementAt(x);
  const FeGirder::Element& el = fe_.element(e);
  const double xi = std::clamp((x - el.x0) / el.h, 0.0, 1.0);
  const int j = 4 * e;
  return coef_(k, j) + xi * (coef_(k, j + 1) + xi * (coef_(k, j + 2) + xi * coef_(k, j + 3)));
}

double ModalBridge::ModeSlope(int k, double x) const {
  VBI_CHECK(k >= 0 && k < n_, "mode index");
  if (x < 0.0 || x > fe_.length()) return 0.0;
  const int e = fe_.ElementAt(x);
  const FeGirder::Element& el = fe_.element(e);
  const double xi = std::clamp((x - el.x0) / el.h, 0.0, 1.0);
  const int j = 4 * e;
  return (coef_(k, j + 1) + xi * (2.0 * coef_(k, j + 2) + 3.0 * xi * coef_(k, j + 3))) / el.h;
}

std::string ModalBridge::Describe() const {
  return fmt::format("modal, {} mode{} ({:.3g}–{:.3g} Hz) of {}", n_, n_ == 1 ? "" : "s",
                     f_hz_(0), f_hz_(n_ - 1), fe_.Describe());
}

void CheckDenseSize(int ndof, const char* what, const char* instead) {
  if (ndof <= kDenseStructureLimit) return;
  const double gb = 8.0 * double(ndof) * double(ndof) / 1e9;
  throw SolverError(fmt::format("{} of {} coordinates refused: a dense {} x {} matrix alone is "
                                "{:.1f} GB (limit {} coordinates); {}",
                                what, ndof, ndof, ndof, gb, kDenseStructureLimit, instead));
}

std::vector<double> LowestFrequenciesHz(const Structure& s, int n, double cutoff_hz) {
  const int N = s.ndof();
  std::vector<double> f;
  if (N == 0) return f;
  auto hz = [](double lambda) { return std::sqrt(std::max(0.0, lambda)) / kTwoPi; };
  if (N <= FeGirder::kDenseDofLimit) {  // all of them, densely
    const Eigen::MatrixXd K(s.K()), M(s.M());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
    for (int i = 0; i < N; ++i) f.push_back(hz(es.eigenvalues()(i)));
    return f;
  }
  // Sparse: ask for more until the cutoff is passed (as ModalBridge::Solve does).
  const double lambda_cut = cutoff_hz > 0 ? std::pow(kTwoPi * cutoff_hz, 2) : 0.0;
  int nev = std::min(N - 2, std::max(n, 1));
  Eigenpairs ep;
  for (;;) {
    ep = SpectraLowest(s.K(), s.M(), nev);
    if (ep.lambda.maxCoeff() >= lambda_cut || nev == N - 2) break;
    nev = std::min(N - 2, 2 * nev);
  }
  for (int i = 0; i < ep.lambda.size(); ++i) f.push_back(hz(ep.lambda(i)));
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace vbi

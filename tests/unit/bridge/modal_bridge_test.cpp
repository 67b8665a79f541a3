// modal_bridge_test.cpp — modal reduction: Spectra frequencies vs the dense FE solve,
// mass normalization, sign, cutoff, damping, shape interpolation and the static limit.
#include "vbi/bridge/modal_bridge.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vbi/bridge/make_structure.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr double kPi = std::numbers::pi;
// Lanczos stops at 1e-10 relative on the Ritz values; frequencies are their square roots.
constexpr double kLanczosTol = 1e-9;

BridgeSpec ThreeSpan(int elements = 10, double zeta = 0.02) {
  BridgeSpec b;
  b.name = "three";
  for (int i = 0; i < 3; ++i) b.spans.push_back({20.0, 3e9, 1500.0, elements});
  b.damping_ratio = zeta;
  return b;
}

TEST(bridge_ModalBridge, FrequenciesMatchDenseFe) {
  const ModalBridge mb(FeGirder(ThreeSpan()), 10);
  EXPECT_EQ(mb.solver(), "Spectra shift-invert Lanczos");
  ASSERT_EQ(mb.ndof(), 10);
  const Eigen::VectorXd dense = mb.fe().FrequenciesHz();
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(mb.frequencies_hz()(i) / dense(i), 1.0, kLanczosTol) << "mode " << i + 1;
  for (int i = 1; i < 10; ++i) EXPECT_GT(mb.frequencies_hz()(i), mb.frequencies_hz()(i - 1));
}

TEST(bridge_ModalBridge, ModesAreMassNormalizedAndKOrthogonal) {
  const ModalBridge mb(FeGirder(ThreeSpan()), 8);
  const Eigen::MatrixXd& P = mb.modes();
  const Eigen::MatrixXd PtMP = P.transpose() * mb.fe().M() * P;
  const Eigen::MatrixXd PtKP = P.transpose() * mb.fe().K() * P;
  EXPECT_LE((PtMP - Eigen::MatrixXd::Identity(8, 8)).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::VectorXd w2 = mb.omega().array().square();
  EXPECT_LE((PtKP - Eigen::MatrixXd(w2.asDiagonal())).cwiseAbs().maxCoeff(), 1e-9 * w2.maxCoeff());
  // Modal matrices.
  EXPECT_TRUE(mb.diagonal());
  EXPECT_EQ(Eigen::MatrixXd(mb.M()), Eigen::MatrixXd::Identity(8, 8));
  EXPECT_NEAR(mb.K().coeff(3, 3), w2(3), 1e-12 * w2(3));
  EXPECT_NEAR(mb.C().coeff(3, 3), 2 * mb.damping_ratios()(3) * mb.omega()(3), 1e-12);
  EXPECT_EQ(mb.C().nonZeros(), 8);
}

TEST(bridge_ModalBridge, SignLargestDeflectionPositive) {
  const ModalBridge mb(FeGirder(ThreeSpan()), 6);
  const FeGirder& fe = mb.fe();
  for (int k = 0; k < 6; ++k) {
    double peak = 0.0, signed_peak = 0.0;
    for (int n = 0; n < fe.nodes(); ++n) {
      if (fe.w_dof(n) < 0) continue;
      const double v = mb.modes()(fe.w_dof(n), k);
      if (std::abs(v) > peak * (1 + 1e-6)) {
        peak = std::abs(v);
        signed_peak = v;
      }
    }
    EXPECT_GT(signed_peak, 0.0) << "mode " << k + 1;
  }
  // The first mode of three equal spans has one half-wave per span, alternating; the
  // peak nearest the start is positive.
  EXPECT_GT(mb.ModeShape(0, 10.0), 0.0);
  EXPECT_LT(mb.ModeShape(0, 30.0), 0.0);
}

TEST(bridge_ModalBridge, ShapeIsTheFeShapeTimesTheModes) {
  BridgeSpec b = ThreeSpan(8);
  b.spans[1] = {27.0, 4e9, 1800.0, 11};
  const ModalBridge mb(FeGirder(b), 7);
  ShapeRow fe_row, row;
  for (double x : {0.0, 1.3, 8.0, 20.0, 25.55, 47.0, 66.9, 67.0}) {
    mb.fe().Shape(x, 0.0, fe_row);
    mb.Shape(x, 0.0, row);
    ASSERT_EQ(row.size(), 7);
    for (int k = 0; k < 7; ++k) {
      double N = 0, dN = 0;
      for (int j = 0; j < fe_row.size(); ++j) {
        N += fe_row.N[j] * mb.modes()(fe_row.idx[j], k);
        dN += fe_row.dN[j] * mb.modes()(fe_row.idx[j], k);
      }
      EXPECT_EQ(row.idx[k], k);
      EXPECT_NEAR(row.N[k], N, 1e-12) << x << " " << k;
      EXPECT_NEAR(row.dN[k], dN, 1e-12) << x << " " << k;
      EXPECT_NEAR(mb.ModeShape(k, x), N, 1e-12);
      EXPECT_NEAR(mb.ModeSlope(k, x), dN, 1e-12);
    }
  }
  // Off the deck: no deflection; same storage reused.
  const double* data = row.N.data();
  mb.Shape(-1.0, 0.0, row);
  EXPECT_EQ(row.N.data(), data);
  EXPECT_EQ(row.N.cwiseAbs().maxCoeff() + row.dN.cwiseAbs().maxCoeff(), 0.0);
  // A row last used by the FE model (4 entries) is resized and re-indexed.
  mb.fe().Shape(5.0, 0.0, row);
  mb.Shape(5.0, 0.0, row);
  EXPECT_EQ(row.size(), 7);
  EXPECT_EQ(row.idx[6], 6);
}

TEST(bridge_ModalBridge, CutoffKeepsEveryModeBelow) {
  const FeGirder fe(ThreeSpan());
  const Eigen::VectorXd dense = fe.FrequenciesHz();
  for (double cutoff : {6.0, 40.0, 200.0}) {
    const ModalBridge mb(FeGirder(ThreeSpan()), 0, cutoff);
    const int expected = static_cast<int>((dense.array() < cutoff).count());
    EXPECT_EQ(mb.ndof(), expected) << cutoff;
    EXPECT_LT(mb.frequencies_hz()(mb.ndof() - 1), cutoff);
  }
  EXPECT_THROW(ModalBridge(FeGirder(ThreeSpan()), 0, 1.0), InputError);  // f1 = 5.55 Hz
}

TEST(bridge_ModalBridge, AllModesUseTheDenseSolverAndGiveTheStaticSolution) {
  // With every mode kept, Σ φ φᵀ f / ω² is exactly K⁻¹ f.
  BridgeSpec b = ThreeSpan(4);
  const FeGirder fe(b);
  const int n = fe.ndof();
  const ModalBridge mb(FeGirder(b), n);
  EXPECT_EQ(mb.solver(), "dense");
  const Eigen::VectorXd f = fe.PointLoad(27.3, 1e5);
  const Eigen::VectorXd u = fe.StaticDeflection(f);
  const Eigen::VectorXd q = (mb.modes().transpose() * f).cwiseQuotient(mb.omega().array().square().matrix());
  ShapeRow row;
  for (double x : {5.0, 27.3, 44.0}) {
    mb.Shape(x, 0.0, row);
    EXPECT_NEAR(row.N.dot(q), fe.Deflection(u, x), 1e-9 * std::abs(fe.Deflection(u, 27.3)));
  }
  EXPECT_THROW(ModalBridge(FeGirder(b), n + 1), InputError);
}

TEST(bridge_ModalBridge, DampingRatiosPerKind) {
  const ModalBridge ray(FeGirder(ThreeSpan(10, 0.02)), 6);
  EXPECT_NEAR(ray.damping_ratios()(0), 0.02, 1e-9);
  EXPECT_NEAR(ray.damping_ratios()(2), 0.02, 1e-9);
  EXPECT_LT(ray.damping_ratios()(1), 0.02);
  EXPECT_GT(ray.damping_ratios()(5), 0.02);
  BridgeSpec b = ThreeSpan(10, 0.015);
  b.damping_kind = "modal";
  const ModalBridge modal(FeGirder(b), 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(modal.damping_ratios()(i), 0.015);
}

TEST(bridge_ModalBridge, EffectiveMassOverAllModesIsTheMovingMass) {
  // Over all modes Φ Φᵀ = M⁻¹, so Σ Γ² = rᵀ M r: the mass moving with the interior
  // deflections, less than Σ m L by the share of the fixed support coordinates.
  const FeGirder fe(ThreeSpan(4));
  const ModalBridge mb(FeGirder(ThreeSpan(4)), fe.ndof());
  Eigen::VectorXd r = Eigen::VectorXd::Zero(fe.ndof());
  for (int n = 0; n < fe.nodes(); ++n)
    if (fe.w_dof(n) >= 0) r(fe.w_dof(n)) = 1.0;
  const double moving = r.dot(fe.M() * r) / (3 * 20.0 * 1500.0);
  EXPECT_NEAR(mb.effective_mass_fraction().sum(), moving, 1e-10);
  EXPECT_LT(moving, 1.0);
  // Symmetric bridge: antisymmetric modes (the 2nd) have no net vertical participation.
  EXPECT_LT(mb.effective_mass_fraction()(1), 1e-12);
  // The first mode alternates span by span (+ − +): little net mass; the third, with all
  // spans sagging together, carries most (measured 7.5 % and 55 % at 4 elements/span).
  EXPECT_GT(mb.effective_mass_fraction()(2), 0.4);
  EXPECT_LT(mb.effective_mass_fraction()(0), 0.15);
}

TEST(bridge_ModalBridge, MakeStructureChoosesTheForm) {
  BridgeSpec b = ThreeSpan();
  b.n_modes = 5;
  auto fe = MakeStructure(b);
  EXPECT_EQ(fe->ndof(), 58);
  EXPECT_FALSE(fe->diagonal());
  auto modal = MakeStructure(b, "modal");
  EXPECT_EQ(modal->ndof(), 5);
  EXPECT_TRUE(modal->diagonal());
  EXPECT_NE(modal->Describe().find("modal, 5 modes"), std::string::npos) << modal->Describe();
  b.form = "modal";
  EXPECT_EQ(MakeStructure(b)->ndof(), 5);
  EXPECT_EQ(MakeStructure(b, "fe")->ndof(), 58);
  EXPECT_THROW(MakeStructure(b, "shell"), InputError);
}

}  // namespace
}  // namespace vbi

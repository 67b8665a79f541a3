// fe_girder_test.cpp — the FE girder: numbering, matrices, shape functions, static and
// eigen solutions, damping.
#include "vbi/bridge/fe_girder.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr double kPi = std::numbers::pi;
// Double round-off on sums of O(ndof) terms of similar size.
constexpr double kRoundOff = 1e-10;

BridgeSpec Uniform(int spans, double L, int elements, double zeta = 0.02) {
  BridgeSpec b;
  b.name = "test";
  for (int i = 0; i < spans; ++i) b.spans.push_back({L, 3e9, 1500.0, elements});
  b.damping_ratio = zeta;
  return b;
}

TEST(bridge_FeGirder, NumberingDropsSupportDeflections) {
  const FeGirder g(Uniform(3, 20.0, 10));
  EXPECT_EQ(g.nodes(), 31);
  EXPECT_EQ(g.elements(), 30);
  EXPECT_EQ(g.ndof(), 2 * 31 - 4);
  EXPECT_EQ(g.M().rows(), g.ndof());
  EXPECT_DOUBLE_EQ(g.length(), 60.0);
  for (int n : {0, 10, 20, 30}) EXPECT_EQ(g.w_dof(n), -1) << n;
  EXPECT_EQ(g.theta_dof(0), 0);
  EXPECT_EQ(g.w_dof(1), 1);
  EXPECT_EQ(g.theta_dof(30), g.ndof() - 1);
  EXPECT_NEAR(g.node_stations()[10], 20.0, 1e-12);
  EXPECT_EQ(g.support_stations().size(), 4u);
  EXPECT_FALSE(g.diagonal());
  EXPECT_NE(g.Describe().find("FE, 30 elements, 58 dof, Rayleigh 2 %"), std::string::npos)
      << g.Describe();
}

TEST(bridge_FeGirder, MatricesAreSymmetricAndPositiveDefinite) {
  BridgeSpec b = Uniform(2, 15.0, 6);
  b.spans[1] = {25.0, 5e9, 2000.0, 9};
  const FeGirder g(b);
  const Eigen::MatrixXd K(g.K()), M(g.M()), C(g.C());
  EXPECT_LE((K - K.transpose()).norm(), kRoundOff * K.norm());
  EXPECT_LE((M - M.transpose()).norm(), kRoundOff * M.norm());
  EXPECT_LE((C - C.transpose()).norm(), kRoundOff * C.norm());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(K).info(), Eigen::Success);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  // Consistent mass of a unit deflection of every interior node: each element adds
  // m h (156 + 54 + 54 + 156)/420 = m h when both its nodes move, m h · 156/420 when one
  // end is a support (the support's w is removed).
  Eigen::VectorXd v = Eigen::VectorXd::Zero(g.ndof());
  for (int n = 0; n < g.nodes(); ++n)
    if (g.w_dof(n) >= 0) v(g.w_dof(n)) = 1.0;
  double expected = 0.0;
  for (int e = 0; e < g.elements(); ++e) {
    const auto& el = g.element(e);
    const int moving = (el.dof[0] >= 0) + (el.dof[2] >= 0);
    expected += el.m * el.h * (moving == 2 ? 1.0 : moving == 1 ? 156.0 / 420.0 : 0.0);
  }
  EXPECT_NEAR(v.dot(M * v), expected, kRoundOff * expected);
}

TEST(bridge_FeGirder, ShapeReproducesCubicsExactly) {
  // Hermite elements interpolate a cubic exactly; this one is zero at both supports.
  const double L = 17.0;
  const FeGirder g(Uniform(1, L, 7));
  auto f = [&](double x) { return 1e-3 * x * (L - x) * (2 * x + L); };
  auto df = [&](double x) { return 1e-3 * (L * L + 2 * L * x - 6 * x * x); };
  Eigen::VectorXd u(g.ndof());
  for (int n = 0; n < g.nodes(); ++n) {
    const double x = g.node_stations()[n];
    if (g.w_dof(n) >= 0) u(g.w_dof(n)) = f(x);
    u(g.theta_dof(n)) = df(x);
  }
  for (double x = 0.0; x <= L; x += 0.37) {
    EXPECT_NEAR(g.Deflection(u, x), f(x), 1e-13) << x;
    EXPECT_NEAR(g.Slope(u, x), df(x), 1e-12) << x;
  }
}

TEST(bridge_FeGirder, ShapeRowHasFourEntriesAndDoesNotReallocate) {
  const FeGirder g(Uniform(3, 20.0, 10));
  ShapeRow row;
  g.Shape(5.0, 0.0, row);
  ASSERT_EQ(row.size(), 4);
  const int* idx = row.idx.data();
  const double* N = row.N.data();
  for (double x : {-3.0, 0.0, 0.5, 19.99, 20.0, 33.3, 60.0, 70.0}) {
    g.Shape(x, 0.0, row);
    EXPECT_EQ(row.size(), 4);
    EXPECT_EQ(row.idx.data(), idx);  // same storage: no allocation in the hot loop
    EXPECT_EQ(row.N.data(), N);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(row.idx[k], 0);
      EXPECT_LT(row.idx[k], g.ndof());
    }
  }
  // At a support the deflection weight is exactly zero; off the deck everything is zero.
  g.Shape(20.0, 0.0, row);
  EXPECT_EQ(row.N.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(row.dN.cwiseAbs().maxCoeff(), 0.0);  // the support rotates
  g.Shape(-0.1, 0.0, row);
  EXPECT_EQ(row.N.cwiseAbs().maxCoeff() + row.dN.cwiseAbs().maxCoeff(), 0.0);
  g.Shape(60.1, 0.0, row);
  EXPECT_EQ(row.N.cwiseAbs().maxCoeff() + row.dN.cwiseAbs().maxCoeff(), 0.0);
  // Interior: the Hermite deflection weights sum to one (rigid translation).
  g.Shape(33.3, 0.0, row);
  EXPECT_NEAR(row.N[0] + row.N[2], 1.0, 1e-14);
}

TEST(bridge_FeGirder, ElementLookupAcrossUnequalSpans) {
  BridgeSpec b = Uniform(3, 10.0, 4);
  b.spans[1] = {25.0, 3e9, 1500.0, 5};
  const FeGirder g(b);
  EXPECT_EQ(g.ElementAt(0.0), 0);
  EXPECT_EQ(g.ElementAt(9.99), 3);
  EXPECT_EQ(g.ElementAt(10.0), 4);
  EXPECT_EQ(g.ElementAt(34.99), 8);
  EXPECT_EQ(g.ElementAt(35.0), 9);
  EXPECT_EQ(g.ElementAt(45.0), 12);
  EXPECT_EQ(g.ElementAt(-5.0), 0);
  EXPECT_EQ(g.ElementAt(99.0), 12);
  for (int e = 0; e < g.elements(); ++e) {
    const auto& el = g.element(e);
    EXPECT_EQ(g.ElementAt(el.x0 + 0.5 * el.h), e);
  }
}

TEST(bridge_FeGirder, StaticMidspanPointLoad) {
  // Load at a node: Hermite elements give the exact P L³ / (48 EI) (round-off only).
  const double L = 20.0, EI = 3e9, P = 1e5;
  const FeGirder g(Uniform(1, L, 10));
  const Eigen::VectorXd u = g.StaticDeflection(g.PointLoad(L / 2, P));
  EXPECT_NEAR(g.Deflection(u, L / 2), P * L * L * L / (48 * EI), 1e-12 * P * L * L * L / EI);
  EXPECT_NEAR(g.Slope(u, 0.0), P * L * L / (16 * EI), 1e-12 * P * L * L / EI);
}

TEST(bridge_FeGirder, SimplySupportedFrequenciesConverge) {
  // Single span, 10 elements: Hermite + consistent mass converge as (kh)⁴ in ω²; with
  // k h = jπ/10 the relative ω error is about (kh)⁴/1440: 7e-6 for j = 1, growing as j⁴ to
  // 1.7e-3 for j = 4. Bounds with margin: 2e-5 (j = 1), 3e-3 (j = 4).
  const double L = 20.0;
  const FeGirder g(Uniform(1, L, 10));
  const Eigen::VectorXd f = g.FrequenciesHz();
  const double f1 = kPi / (2 * L * L) * std::sqrt(3e9 / 1500.0);
  EXPECT_NEAR(f(0) / f1, 1.0, 2e-5);
  EXPECT_NEAR(f(3) / (16 * f1), 1.0, 3e-3);
  // FE frequencies converge from above (consistent mass is an upper-bound Rayleigh–Ritz).
  for (int j = 1; j <= 4; ++j) EXPECT_GT(f(j - 1), j * j * f1);
  // LowestFrequenciesHz takes the dense path here and agrees with it exactly.
  EXPECT_EQ((g.LowestFrequenciesHz(3) - f.head(3)).norm(), 0.0);
}

TEST(bridge_FeGirder, SubspaceIterationMatchesDenseOnALargeModel) {
  // 3 × 150 elements = 898 dof > kDenseDofLimit: the sparse subspace iteration runs.
  // It stops when the Ritz values change < 1e-10 relative (error far below that); the
  // dense solve (as M φ = μ K φ) is good to ~1e-10 on the lowest modes of this fine
  // (h = 0.13 m) mesh. 1e-9 covers both.
  constexpr double kSubspaceTol = 1e-9;
  const FeGirder g(Uniform(3, 20.0, 150));
  ASSERT_GT(g.ndof(), FeGirder::kDenseDofLimit);
  const Eigen::VectorXd sparse = g.LowestFrequenciesHz(5);
  const Eigen::VectorXd dense = g.FrequenciesHz().head(5);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(sparse(i) / dense(i), 1.0, kSubspaceTol) << i;
}

TEST(bridge_FeGirder, RayleighDampingHitsTheRatioAtF1AndF3) {
  constexpr double kZeta = 0.02;
  const FeGirder g(Uniform(3, 20.0, 10, kZeta));
  const FeGirder::Modes md = g.DenseModes();
  EXPECT_NEAR(g.rayleigh_freqs_hz()[0], md.omega(0) / (2 * kPi), 1e-12 * md.omega(0));
  EXPECT_NEAR(g.rayleigh_freqs_hz()[1], md.omega(2) / (2 * kPi), 1e-12 * md.omega(2));
  const Eigen::MatrixXd Cm = md.phi.transpose() * g.C() * md.phi;
  for (int i : {0, 2}) EXPECT_NEAR(Cm(i, i) / (2 * md.omega(i)), kZeta, 1e-10) << i;
  // Between them less, outside more (the Rayleigh curve).
  EXPECT_LT(Cm(1, 1) / (2 * md.omega(1)), kZeta);
  EXPECT_GT(Cm(5, 5) / (2 * md.omega(5)), kZeta);
  EXPECT_NEAR(g.DampingRatioAt(md.omega(5)), Cm(5, 5) / (2 * md.omega(5)), 1e-10);
  // Classical (proportional) damping: off-diagonal modal terms vanish.
  EXPECT_LE(std::abs(Cm(0, 1)), 1e-10 * Cm(0, 0));
}

TEST(bridge_FeGirder, RayleighAtGivenFrequencies) {
  BridgeSpec b = Uniform(2, 20.0, 8, 0.05);
  b.rayleigh_freqs_hz = {4.0, 30.0};
  const FeGirder g(b);
  for (double f : {4.0, 30.0}) EXPECT_NEAR(g.DampingRatioAt(2 * kPi * f), 0.05, 1e-14);
  EXPECT_NE(g.Describe().find("at 4 and 30 Hz"), std::string::npos) << g.Describe();
}

TEST(bridge_FeGirder, ModalDampingGivesTheRatioInEveryMode) {
  constexpr double kZeta = 0.03;
  BridgeSpec b = Uniform(2, 12.0, 5, kZeta);
  b.damping_kind = "modal";
  const FeGirder g(b);
  const FeGirder::Modes md = g.DenseModes();
  const Eigen::MatrixXd Cm = md.phi.transpose() * g.C() * md.phi;
  const Eigen::MatrixXd expected = (2 * kZeta * md.omega).asDiagonal();
  EXPECT_LE((Cm - expected).norm(), 1e-8 * expected.norm());
  EXPECT_EQ(g.rayleigh_a0(), 0.0);
  EXPECT_NE(g.Describe().find("modal damping 3 %"), std::string::npos) << g.Describe();
}

TEST(bridge_FeGirder, UndampedHasAnEmptyC) {
  const FeGirder g(Uniform(1, 10.0, 4, 0.0));
  EXPECT_EQ(g.C().rows(), g.ndof());
  EXPECT_EQ(g.C().nonZeros(), 0);
  EXPECT_NE(g.Describe().find("undamped"), std::string::npos);
}

TEST(bridge_FeGirder, RejectsABadSpec) {
  BridgeSpec b = Uniform(1, 10.0, 4);
  b.spans[0].mass_per_length = -1.0;
  EXPECT_THROW(FeGirder{b}, InputError);
  b = Uniform(1, 10.0, 0);
  EXPECT_THROW(FeGirder{b}, InputError);
}

}  // namespace
}  // namespace vbi

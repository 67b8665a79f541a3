// criterion_test.cpp — effective samples, BIC and the naming rule (diagnose/criterion.hpp),
// including N ≫ N_eff; FitBounded's fit and uncertainty on a black box with a known answer, and
// the correlation inflation of the uncertainty (diagnose/fit.hpp).
#include "vbi/diagnose/criterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "vbi/diagnose/fit.hpp"

namespace vbi {
namespace {

TEST(CorrelationLength, WhiteNoiseIsAboutOneSample) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> x(20000);
  for (double& v : x) v = n(rng);
  EXPECT_NEAR(CorrelationLength(x), 1.0, 0.1);  // sampling error of Σρ_k ~ a few 1/√N
  EXPECT_NEAR(EffectiveSamples(x), 20000, 2000);
}

TEST(CorrelationLength, Ar1MatchesItsIntegratedTime) {
  // AR(1) x_i = φ x_{i−1} + w_i: τ = (1 + φ)/(1 − φ) (= 19 for φ = 0.9).
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0, 1);
  const double phi = 0.9;
  std::vector<double> x(200000);
  double v = 0;
  for (double& xi : x) xi = v = phi * v + n(rng);
  EXPECT_NEAR(CorrelationLength(x), 19.0, 19.0 * 0.15);  // truncation at the first ρ ≤ 0 and sampling
}

TEST(CorrelationLength, SmoothSignalHasALongOne) {
  std::vector<double> x(1000);
  for (int i = 0; i < 1000; ++i) x[i] = std::sin(2 * M_PI * i / 200.0);
  EXPECT_GT(CorrelationLength(x), 30);
}

TEST(Bic, PenalisesParametersByLogNeff) {
  EXPECT_NEAR(Bic(1.0, 100, 100, 1) - Bic(1.0, 100, 100, 0), std::log(100.0), 1e-12);
  EXPECT_NEAR(Bic(0.5, 100, 10, 0) - Bic(1.0, 100, 10, 0), 10 * std::log(0.5), 1e-12);
}

// N ≫ N_eff (a smooth residual: 10 000 samples carrying 100 independent ones): the penalty is
// ln N_eff per parameter, ln 100 = 4.61, not ln N = 9.21; the fit term is N_eff ln(RSS/N).
TEST(Bic, WithFarFewerEffectiveSamplesThanSamples) {
  EXPECT_NEAR(Bic(1.0, 10000, 100, 1) - Bic(1.0, 10000, 100, 0), std::log(100.0), 1e-12);
  EXPECT_NEAR(Bic(2.0, 10000, 100, 2), 100 * std::log(2.0 / 10000) + 2 * std::log(100.0), 1e-9);
  // The demonstration's numbers (docs/diagnose.md): N = 13 600, N_eff = 13 109, p = 2.
  EXPECT_NEAR(Bic(12.0, 13600, 13109, 2), 13109 * std::log(12.0 / 13600) + 2 * std::log(13109.0), 1e-7);
}

std::vector<CandidateScore> Scores(double none, double a, double b) {
  return {{"none", 0, none * none * 1000, none, 0}, {"a", 1, a * a * 1000, a, 0},
          {"b", 1, b * b * 1000, b, 0}};
}

TEST(NameEffect, NamesAClearImprovementWithItsMargin) {
  auto s = Scores(0.40, 0.05, 0.30);
  NamingDecision d = NameEffect(s, 0, 1000, 100);
  EXPECT_EQ(s[d.named].name, "a");
  EXPECT_EQ(s[d.runner_up].name, "b");
  EXPECT_NEAR(d.margin, s[2].bic - s[1].bic, 1e-9);
  EXPECT_GT(d.margin, 10);
}

// Two forms of one effect (Coulomb and leaf friction) are not rivals: the margin is to the
// best candidate of another effect.
TEST(NameEffect, RunnerUpIsAnotherEffect) {
  auto s = Scores(0.40, 0.05, 0.30);
  s.push_back({"a", 2, 0.051 * 0.051 * 1000, 0.051, 0});
  NamingDecision d = NameEffect(s, 0, 1000, 100);
  EXPECT_EQ(s[d.named].name, "a");
  EXPECT_EQ(d.runner_up, 2);
  EXPECT_NEAR(d.margin, s[2].bic - s[d.best].bic, 1e-9);
}

TEST(NameEffect, BelowTheModelFormFloorItIsNone) {
  // A 1 % (absolute) gain is a significant BIC gain with 10⁴ effective samples, but within what
  // two honest simulators differ by.
  auto s = Scores(0.050, 0.040, 0.049);
  NamingDecision d = NameEffect(s, 0, 100000, 10000);
  EXPECT_EQ(d.best, 1);
  EXPECT_EQ(s[d.named].name, "none");
  EXPECT_NE(d.reason.find("floor"), std::string::npos);
  // ...but its BIC beats none by far: suggested, not named (issue 16: the hidden 5 % damping
  // an engineer must see), with the reason saying so.
  EXPECT_EQ(d.suggested, 1);
  EXPECT_NE(d.reason.find("suggested, not named"), std::string::npos) << d.reason;
}

TEST(NameEffect, NothingIsSuggestedWhenNamedOrWhenTheBicMarginIsWeak) {
  auto named = Scores(0.10, 0.07, 0.095);
  EXPECT_EQ(NameEffect(named, 0, 10000, 1000).suggested, -1);  // named: nothing merely suggested
  auto weak = Scores(0.050, 0.049, 0.0495);                     // below the floor and ΔBIC < 10
  const NamingDecision d = NameEffect(weak, 0, 100, 5);
  EXPECT_EQ(weak[d.named].name, "none");
  EXPECT_EQ(d.suggested, -1) << d.reason;
}

TEST(NameEffect, RelativeFloorGuardsLargeBaselines) {
  auto s = Scores(1.0, 0.95, 0.99);  // 5 % of the baseline < 15 %
  EXPECT_EQ(s[NameEffect(s, 0, 1000, 100).named].name, "none");
}

// The relative floor is a share of the baseline: on a small baseline (0.10) an improvement of
// 0.03 passes both floors (0.03 ≥ 0.02 and ≥ 0.15 × 0.10 = 0.015) and is named.
TEST(NameEffect, RelativeFloorIsAShareOfTheBaseline) {
  auto s = Scores(0.10, 0.07, 0.095);
  const NamingDecision d = NameEffect(s, 0, 10000, 1000);
  EXPECT_EQ(s[d.named].name, "a") << d.reason;
  EXPECT_NEAR(d.improvement, 0.10 - 0.07, 1e-12);
}

TEST(NameEffect, WeakEvidenceIsNone) {
  // Large improvement but only 3 effective samples: ΔBIC = 3 ln(0.4²/0.3²) − ln 3 < 10.
  auto s = Scores(0.40, 0.30, 0.39);
  NamingDecision d = NameEffect(s, 0, 1000, 3);
  EXPECT_EQ(s[d.named].name, "none");
}

// A candidate near the threshold: N = 20 000 samples carry N_eff = 20; its NRMSE 0.268 against
// 0.40 (improvement 0.132, well past both floors) with one parameter:
//   ΔBIC = 20 ln(0.40²/0.268²) − ln 20 = 16.02 − 3.00 = 13.0 ≥ 10: named;
// with the penalty ln N it would be 16.02 − 9.90 = 6.1 < 10: none.
TEST(NameEffect, NamingNearTheThresholdUsesTheEffectiveSamples) {
  const double n = 20000, n_eff = 20;
  std::vector<CandidateScore> s = {{"none", 0, 0.40 * 0.40 * n, 0.40, 0}, {"a", 1, 0.268 * 0.268 * n, 0.268, 0}};
  const NamingDecision d = NameEffect(s, 0, n, n_eff);
  const double dbic = 20 * std::log(0.40 * 0.40 / (0.268 * 0.268)) - std::log(20.0);
  EXPECT_NEAR(s[0].bic - s[1].bic, dbic, 1e-9);
  EXPECT_NEAR(dbic, 13.02, 0.01);
  EXPECT_EQ(s[d.named].name, "a") << d.reason;
  // The same scores with 15 effective samples: 15·0.801 − ln 15 = 9.3 < 10, none.
  std::vector<CandidateScore> s15 = s;
  EXPECT_EQ(s15[NameEffect(s15, 0, n, 15).named].name, "none");
}

// A fit with no degrees of freedom left is no candidate (issue 16: the reduced IH-35 diagnosis
// fitted 9 parameters to 9 groups and "named" them at NRMSE 0.0001 ± inf): with 9 independent
// samples, 9 parameters that explain everything are passed over and the 2-parameter one named.
TEST(NameEffect, AFitWithNoDegreesOfFreedomLeftIsNeverNamed) {
  const double n = 9;
  std::vector<CandidateScore> s = {{"none", 0, n * 0.5 * 0.5, 0.5},
                                   {"scale_heights", 9, n * 1e-8, 1e-4},
                                   {"transducer_proud", 2, n * 0.05 * 0.05, 0.05}};
  const NamingDecision d = NameEffect(s, 0, n, n);
  EXPECT_EQ(s[d.best].name, "transducer_proud");
  EXPECT_NE(s[d.runner_up].name, "scale_heights");
  EXPECT_EQ(s[d.named].name, "transducer_proud");
  EXPECT_NE(d.reason.find("scale_heights fits 9 parameters to 9 independent samples"), std::string::npos) << d.reason;
  // Alone with none, the saturated fit leaves `none`.
  std::vector<CandidateScore> t = {s[0], s[1]};
  EXPECT_EQ(NameEffect(t, 0, n, n).named, 0);
}

TEST(NameEffect, NoneBestIsNone) {
  auto s = Scores(0.04, 0.04, 0.04);
  NamingDecision d = NameEffect(s, 0, 1000, 500);
  EXPECT_EQ(d.best, 0);
  EXPECT_EQ(d.named, 0);
}

TEST(FitBounded, RecoversALinearParameterAndItsUncertainty) {
  // r_i = a·x_i − y_i, y = 2x + σ w: â, σ_a = σ/√Σx² (white residual, inflation 1).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 0.1);
  std::vector<double> x(400), y(400);
  double sxx = 0;
  for (int i = 0; i < 400; ++i) {
    x[i] = i / 400.0;
    y[i] = 2 * x[i] + n(rng);
    sxx += x[i] * x[i];
  }
  FitProblem p;
  p.residual = [&](const std::vector<double>& a) {
    std::vector<double> r(400);
    for (int i = 0; i < 400; ++i) r[i] = a[0] * x[i] - y[i];
    return r;
  };
  p.lower = {0};
  p.upper = {5};
  p.start = {0.5};
  FitResult f = FitBounded(p);
  double sxy = 0;
  for (int i = 0; i < 400; ++i) sxy += x[i] * y[i];
  // The least-squares answer, to the fit's stopping rule (relative step 1e-3: a few % of σ).
  EXPECT_NEAR(f.x[0], sxy / sxx, 2e-3 * sxy / sxx);
  double rss = 0;
  for (double r : f.residual) rss += r * r;
  const double s_hat = std::sqrt(rss / (400 - 1));  // the residual's own variance
  EXPECT_NEAR(f.sigma[0], s_hat / std::sqrt(sxx), 1e-6 * s_hat);
  EXPECT_NEAR(f.sigma[0], 0.1 / std::sqrt(sxx), 0.1 * 0.1 / std::sqrt(sxx));  // s ≈ σ (sampling ~4 %)
  EXPECT_FALSE(f.at_bound);
  EXPECT_LT(f.evaluations, 40);
}

// The inflation κ = N/N_eff multiplies the covariance: σ ∝ √κ, κ < 1 is taken as 1 (a residual
// is never more than white).
TEST(StandardUncertainty, InflationScalesTheVarianceAndNeverShrinksIt) {
  std::vector<std::vector<double>> J(2, std::vector<double>(50));
  std::vector<double> r(50);
  for (int i = 0; i < 50; ++i) {
    J[0][i] = 1.0;
    J[1][i] = i / 50.0;
    r[i] = std::sin(0.7 * i);
  }
  const std::vector<double> s1 = StandardUncertainty(J, r, 1.0);
  const std::vector<double> s4 = StandardUncertainty(J, r, 4.0);
  const std::vector<double> s05 = StandardUncertainty(J, r, 0.5);
  for (int j = 0; j < 2; ++j) {
    ASSERT_TRUE(std::isfinite(s1[j]) && s1[j] > 0);
    EXPECT_NEAR(s4[j], 2.0 * s1[j], 1e-12 * s1[j]);  // √4
    EXPECT_NEAR(s05[j], s1[j], 1e-12 * s1[j]);
  }
  // One column of ones: σ = s/√N, s² = Σr²/(N − 1).
  std::vector<std::vector<double>> J1 = {J[0]};
  double rr = 0;
  for (double v : r) rr += v * v;
  EXPECT_NEAR(StandardUncertainty(J1, r, 9.0)[0], 3.0 * std::sqrt(rr / 49 / 50), 1e-12);
}

// Coverage with a correlated residual: a level a fitted to y = a + e, e AR(1) with φ = 0.8
// (τ = (1 + φ)/(1 − φ) = 9), over 200 seeds. The σ reported with κ = N/N_eff (N_eff from the
// fit's own residual, as vbi diagnose does) matches the spread of â over the seeds; without κ
// it would be 3 times too small. Tolerance 20 %: the standard deviation of 200 draws scatters
// by 5 %, and the truncated τ of a 2000-sample residual is biased low by a few %.
TEST(StandardUncertainty, MatchesTheSpreadOfTheFitOverSeedsForAnAr1Residual) {
  constexpr int kSeeds = 200, kN = 2000;
  constexpr double kPhi = 0.8, kTruth = 0.2;
  double sum = 0, sumsq = 0, sigma_mean = 0, white_mean = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937_64 rng(100 + seed);
    std::normal_distribution<double> w(0, 0.1);
    std::vector<double> y(kN);
    double e = w(rng) / std::sqrt(1 - kPhi * kPhi);  // stationary start
    for (double& v : y) {
      v = kTruth + e;
      e = kPhi * e + w(rng);
    }
    FitProblem p;
    p.residual = [&](const std::vector<double>& a) {
      std::vector<double> r(kN);
      for (int i = 0; i < kN; ++i) r[i] = a[0] - y[i];
      return r;
    };
    p.lower = {-1};
    p.upper = {1};
    p.start = {-0.5};
    const FitResult f = FitBounded(p);
    const double kappa = kN / EffectiveSamples(f.residual);
    const double sigma = StandardUncertainty(f.jacobian, f.residual, kappa)[0];
    sum += f.x[0];
    sumsq += f.x[0] * f.x[0];
    sigma_mean += sigma / kSeeds;
    white_mean += f.sigma[0] / kSeeds;  // FitBounded's own, inflation 1
  }
  const double mean = sum / kSeeds, spread = std::sqrt((sumsq - kSeeds * mean * mean) / (kSeeds - 1));
  EXPECT_NEAR(mean, kTruth, 3 * spread / std::sqrt(kSeeds));
  std::printf("AR(1), phi 0.8, %d seeds: spread of the fit %.5f, mean sigma %.5f (ratio %.3f), uninflated %.5f\n",
              kSeeds, spread, sigma_mean, sigma_mean / spread, white_mean);
  EXPECT_NEAR(sigma_mean / spread, 1.0, 0.20) << "sigma " << sigma_mean << ", spread " << spread;
  EXPECT_NEAR(white_mean / spread, 1.0 / 3.0, 0.10);  // 1/√τ: the uninflated σ undercovers
}

TEST(FitBounded, StopsAtABound) {
  FitProblem p;
  p.residual = [](const std::vector<double>& a) { return std::vector<double>{a[0] - 3, 0.1 * (a[0] - 3)}; };
  p.lower = {0};
  p.upper = {1};
  p.start = {0.2};
  FitResult f = FitBounded(p);
  EXPECT_NEAR(f.x[0], 1.0, 1e-6);
  EXPECT_TRUE(f.at_bound);
}

}  // namespace
}  // namespace vbi

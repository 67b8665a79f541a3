// criterion.hpp — naming an effect: an information criterion on the residual that knows the
// residual is not white, and a floor for honest model-form differences.
//
// Effective samples. The residual e_1..e_N of one channel (uniform samples) has the
// autocorrelation ρ_k; its integrated correlation length is τ = 1 + 2 Σ_{k≥1} ρ_k, the sum
// stopped at the first k with ρ_k ≤ 0 (the initial positive sequence, Geyer 1992), and the
// channel carries N_eff = N/τ independent samples. Over channels and runs N_eff adds up.
//
// BIC (Schwarz 1978) with N_eff in place of N:
//     BIC = N_eff · ln(RSS/N) + p · ln(N_eff)
// where RSS is the sum of squared normalised residuals and p the candidate's parameter count.
// The candidate with the smallest BIC wins; ΔBIC to the runner-up is the margin (≥ 10 is
// "very strong" on Kass & Raftery's scale, 6–10 strong, 2–6 positive).
//
// Floor. Two honest simulators of one crossing differ by a few per cent of the signal (another
// integrator, step, discretisation): an effect is named only if it lowers the overall NRMSE
// by at least `floor_absolute` (in NRMSE, 0.02 = 2 % of the measured RMS) AND by
// `floor_relative` of the baseline, and if it beats `none` by `min_delta_bic`. Otherwise the
// diagnosis is `none`; a best candidate that beats `none` by the BIC margin but not by the
// floor is reported as suggested, not named (NamingDecision::suggested).
#pragma once

#include <string>
#include <vector>

namespace vbi {

/// Integrated correlation length τ ≥ 1 of a uniformly sampled series (initial positive sequence).
double CorrelationLength(const std::vector<double>& x);
/// N/τ.
double EffectiveSamples(const std::vector<double>& x);

struct NamingOptions {
  double floor_absolute = 0.02;  ///< least NRMSE improvement named [-]
  double floor_relative = 0.15;  ///< least improvement as a share of the baseline NRMSE [-]
  double min_delta_bic = 10;     ///< least ΔBIC against `none` [-]
};

struct CandidateScore {
  std::string name;
  int parameters = 0;
  double rss = 0;    ///< Σ normalised residual² [-]
  double nrmse = 0;  ///< overall NRMSE [-]
  double bic = 0;
};

struct NamingDecision {
  int best = -1;        ///< index of the lowest BIC
  int runner_up = -1;   ///< lowest BIC of another effect than the best
  int named = -1;       ///< the named candidate (the best, or `none` if the floor is not passed)
  /// The best when it beats `none` by the BIC margin but not by the floor: "suggested, not
  /// named" (an engineer should see a 5 % damping the floor hides); −1 otherwise.
  int suggested = -1;
  double margin = 0;    ///< ΔBIC of the runner-up over the best [-]
  double improvement = 0;  ///< baseline NRMSE − best NRMSE [-]
  std::string reason;   ///< one sentence
};

/// BIC of a residual sum of squares over N samples that carry n_eff independent ones.
double Bic(double rss, double n, double n_eff, int parameters);

/// Fills each score's bic (N samples, N_eff independent) and chooses. `none_index` is the
/// candidate with no effect (its NRMSE is the baseline). A candidate with as many parameters as
/// N_eff or more (no degrees of freedom left) is never the best nor the runner-up.
NamingDecision NameEffect(std::vector<CandidateScore>& scores, int none_index, double n,
                          double n_eff, const NamingOptions& o = {});

}  // namespace vbi

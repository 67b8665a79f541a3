// criterion.cpp — effective samples, BIC, and the naming rule (criterion.hpp).
#include "vbi/diagnose/criterion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vbi {

double CorrelationLength(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 4) return 1.0;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = x[i] - mean;
  double c0 = 0;
  for (double v : d) c0 += v * v;
  if (!(c0 > 0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    double ck = 0;
    for (std::size_t i = 0; i + k < n; ++i) ck += d[i] * d[i + k];
    const double rho = ck / c0;
    if (rho <= 0) break;
    tau += 2 * rho;
  }
  return std::min(tau, static_cast<double>(n));
}

double EffectiveSamples(const std::vector<double>& x) {
  return x.empty() ? 0.0 : static_cast<double>(x.size()) / CorrelationLength(x);
}

double Bic(double rss, double n, double n_eff, int parameters) {
  const double mse = std::max(rss / n, 1e-300);
  return n_eff * std::log(mse) + parameters * std::log(std::max(n_eff, 2.0));
}

NamingDecision NameEffect(std::vector<CandidateScore>& s, int none_index, double n, double n_eff,
                          const NamingOptions& o) {
  NamingDecision d;
  for (auto& c : s) c.bic = Bic(c.rss, n, n_eff, c.parameters);
  std::vector<int> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return s[a].bic < s[b].bic; });
  // A fit with no degrees of freedom left (as many parameters as independent samples, or more)
  // explains the data by construction: it is never the best (nor the runner-up), whatever its
  // BIC (issue 16: 9 parameters fitted to 9 groups "named" at NRMSE 0.0001 ± inf).
  std::string saturated;
  std::erase_if(order, [&](int k) {
    const bool no_dof = k != none_index && s[k].parameters > 0 && s[k].parameters >= n_eff;
    if (no_dof && saturated.empty())
      saturated = fmt::format(" ({} fits {} parameters to {:.0f} independent samples: no degrees of "
                              "freedom left, not a candidate)", s[k].name, s[k].parameters, n_eff);
    return no_dof;
  });
  d.best = order.empty() ? -1 : order[0];
  // The runner-up is the best candidate of another effect (two forms of one effect, e.g.
  // Coulomb and leaf friction, are not rivals for the name).
  d.runner_up = -1;
  for (std::size_t k = 1; k < order.size() && d.runner_up < 0; ++k)
    if (s[order[k]].name != s[order[0]].name) d.runner_up = order[k];
  d.margin = d.runner_up >= 0 ? s[d.runner_up].bic - s[d.best].bic : 0;
  d.named = none_index;
  if (d.best < 0 || d.best == none_index) {
    d.reason = "no candidate scores better than the model as it is (lowest BIC: none)" + saturated;
    return d;
  }
  const double base = s[none_index].nrmse;
  d.improvement = base - s[d.best].nrmse;
  const double dbic = s[none_index].bic - s[d.best].bic;
  if (d.improvement < o.floor_absolute || d.improvement < o.floor_relative * base) {
    if (dbic >= o.min_delta_bic) d.suggested = d.best;
    d.reason = fmt::format(
        "{} scores best but lowers the NRMSE only by {:.4f} (from {:.4f}); the floor for honest "
        "model-form differences is {:.3f} and {:.0f} % of the baseline",
        s[d.best].name, d.improvement, base, o.floor_absolute, 100 * o.floor_relative) +
        (d.suggested >= 0 ? fmt::format("; its BIC beats none by {:.1f}: suggested, not named", dbic) : "") + saturated;
    return d;
  }
  if (dbic < o.min_delta_bic) {
    d.reason = fmt::format("{} lowers the NRMSE by {:.4f} but its BIC beats none only by {:.1f} < {:.0f}",
                           s[d.best].name, d.improvement, dbic, o.min_delta_bic) + saturated;
    return d;
  }
  d.named = d.best;
  d.reason = fmt::format("{} lowers the NRMSE from {:.4f} to {:.4f} and its BIC beats none by {:.1f}",
                         s[d.best].name, base, s[d.best].nrmse, dbic) + saturated;
  return d;
}

}  // namespace vbi

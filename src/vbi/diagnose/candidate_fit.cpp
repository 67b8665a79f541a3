#include "vbi/diagnose/candidate_fit.hpp"

#include <algorithm>
#include <cmath>

namespace vbi {

FitResult FitCandidate(const CandidateEffect& e, const ResidualFn& residual, const CandidateFitOptions& o,
                       int* scanned) {
  FitProblem p;
  for (const auto& q : e.parameters) {
    p.lower.push_back(q.lower);
    p.upper.push_back(q.upper);
    p.start.push_back(q.start);
  }
  p.residual = residual;
  p.max_iterations = o.max_iterations;
  // The start points, in order: the own start, the grid, the candidate's extra starts.
  const bool grid = !p.start.empty() && o.starts.points > 1 &&
                    static_cast<int>(p.start.size()) <= o.starts.max_parameters;
  std::vector<std::vector<double>> starts;
  if (!grid || o.starts.own_start) starts.push_back(p.start);
  for (int k = 0; grid && k < o.starts.points; ++k) {
    std::vector<double> x = p.start;
    x[0] = p.lower[0] + (p.upper[0] - p.lower[0]) * (k + 0.5) / o.starts.points;
    starts.push_back(x);
  }
  for (const auto& x : e.scan) starts.push_back(x);
  int n = 0;
  if (!p.start.empty() && starts.size() > 1) {
    double best = INFINITY;
    for (const auto& x : starts) {
      const std::vector<double> r = residual(x);
      ++n;
      if (r.empty()) continue;
      double s = 0;
      for (double v : r) s += v * v;
      if (s < best) best = s, p.start = x;
    }
  }
  if (scanned) *scanned = n;
  return FitBounded(p, 1.0);
}

bool CandidateSelected(const std::vector<std::string>& only, const std::string& name) {
  return name == "none" || only.empty() || std::find(only.begin(), only.end(), name) != only.end();
}

}  // namespace vbi

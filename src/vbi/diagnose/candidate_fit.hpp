// candidate_fit.hpp — the part of a diagnosis that is the same whatever is compared (a time
// history in `vbi diagnose`, a study's own cells in its diagnosis): which candidates
// are tried, and how one candidate is fitted — the start chosen among its own start, a coarse
// grid over its first parameter and the candidate's extra starts by the sum of squares (the
// misfit of a nonlinear effect can have shallow side minima), then the bounded least-squares
// fit (fit.hpp). The residual is the caller's: the comparison it makes is its study's.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vbi/diagnose/candidates.hpp"
#include "vbi/diagnose/fit.hpp"

namespace vbi {

/// A residual of the model with a candidate's parameters x; empty: the model cannot be
/// simulated at x (a start there is passed over).
using ResidualFn = std::function<std::vector<double>(const std::vector<double>&)>;

/// How a fit chooses its start.
struct StartSearch {
  int points = 5;          ///< grid over the first parameter at (k + ½)/points of its range; ≤ 1: none
  int max_parameters = 1;  ///< only candidates with at most this many parameters get the grid
  bool own_start = true;   ///< the parameters' own start competes with the grid (it always does
                           ///< without a grid)
};

struct CandidateFitOptions {
  int max_iterations = 12;
  StartSearch starts;
};

/// Fits one candidate: FitBounded from the best start (the first of equals). The starts are
/// evaluated only when there are two or more; `scanned`, when given, receives how many were.
FitResult FitCandidate(const CandidateEffect& e, const ResidualFn& residual, const CandidateFitOptions& o,
                       int* scanned = nullptr);

/// Whether candidate `name` is tried: `none` always, the others when `only` is empty or names it.
bool CandidateSelected(const std::vector<std::string>& only, const std::string& name);

}  // namespace vbi

// parallel.hpp — the one thread pool of vbi: independent tasks 0..n−1 side by side.
//
// Every parallel loop (the runs of a study, the time-series files of its output, the samples
// of a Monte Carlo study) goes through ParallelFor, so the rules are the same everywhere: `threads`
// workers (0 = one per core), the calling thread being one of them; tasks are taken in index
// order; the first exception stops the taking of new tasks and is rethrown once every worker
// has finished its task in hand. Results must not depend on which worker ran a task (each
// task's randomness is seeded by its index, never by its worker).
#pragma once

#include <functional>

namespace vbi {

/// Workers for a loop of `n` tasks asked to run on `threads` (0 or less: one per core).
int WorkerCount(int threads, int n);

/// Runs task(i) for every i in [0, n) on WorkerCount(threads, n) threads; rethrows the first
/// exception a task threw (the other tasks already started finish; no new one starts).
void ParallelFor(int n, int threads, const std::function<void(int)>& task);

}  // namespace vbi

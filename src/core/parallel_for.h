#ifndef ANTENNA_CORE_PARALLEL_FOR_H_
#define ANTENNA_CORE_PARALLEL_FOR_H_

// The one thread pool of the project: design starts, slew design starts,
// robust members and dense checks, Monte Carlo members. Items are taken
// from a shared counter; each item writes only its own slot, so a result
// does not depend on the thread count (each caller's test checks that).

#include <cstdint>
#include <functional>

#include "core/run_control.h"

namespace antenna {

struct ParallelForOptions {
  /// Threads; 0: every core. Never more than the items.
  int threads = 0;
  /// Items taken at a time from the counter (cheap items: 256).
  std::int64_t chunk = 1;
  /// Checked before each chunk: once the time is up no new chunk starts
  /// (null: none). Items not started are left as they were.
  const RunControl* control = nullptr;
  /// Advanced by one per finished item (null: none).
  RunControl::Progress* progress = nullptr;
};

/// The threads ParallelFor uses for `n` items: `wanted` (0: every core),
/// at least 1, at most n.
int ParallelThreads(int wanted, std::int64_t n);

/// Runs body(k) for every k in [0, n). Returns false if the time limit
/// stopped it before every item ran. An exception thrown by body stops the
/// loop (no new chunk starts); after every thread has joined, the exception
/// of the lowest item that threw is rethrown.
bool ParallelFor(std::int64_t n, const ParallelForOptions& options, const std::function<void(std::int64_t)>& body);

}  // namespace antenna

#endif  // ANTENNA_CORE_PARALLEL_FOR_H_

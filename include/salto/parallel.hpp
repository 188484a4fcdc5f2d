// Running independent pieces of work (dives of a batch, points of a scan) on several threads,
// with results that do not depend on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace salto {

/// Called after each finished item with (items done, items in all). Calls are serialised (never
/// two at once) but may come from any worker thread; `done` increases by one per call.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// How to spread work over threads.
struct ParallelOptions {
  /// Worker threads; 0 means one per hardware thread (std::thread::hardware_concurrency). The
  /// result never depends on this: each item is computed alone, by the same code, from the same
  /// inputs, and stored at its own index.
  int threads = 0;
  ProgressFn progress;  ///< optional
};

/// The thread count ParallelOptions::threads stands for (at least 1, at most `items`).
int ResolveThreads(int threads, std::size_t items);

/// Runs body(i) for i = 0..n-1, handing out indices in increasing order to the workers. If
/// bodies throw, no further indices are handed out and, once the running ones have finished,
/// the exception of the smallest failing index is rethrown: the same one for every thread count,
/// since every smaller index has then been run. body must be safe to call concurrently for
/// different i.
void ParallelFor(std::size_t n, const ParallelOptions& options,
                 const std::function<void(std::size_t)>& body);

}  // namespace salto

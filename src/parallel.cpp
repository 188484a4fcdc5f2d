#include "salto/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace salto {

int ResolveThreads(int threads, std::size_t items) {
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads)
                              : std::max(1u, std::thread::hardware_concurrency());
  t = std::min(t, std::max<std::size_t>(items, 1));
  return static_cast<int>(t);
}

void ParallelFor(std::size_t n, const ParallelOptions& options,
                 const std::function<void(std::size_t)>& body) {
  if (n == 0) return;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards done, first_error, error and the progress callback
  std::size_t done = 0;
  std::size_t first_error = std::numeric_limits<std::size_t>::max();
  std::exception_ptr error;

  auto work = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < first_error) {
          first_error = i;
          error = std::current_exception();
        }
        failed = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (options.progress) {
        try {
          options.progress(done, n);
        } catch (...) {
          // a failing progress report stops the work like a failing item would
          if (first_error == std::numeric_limits<std::size_t>::max()) {
            first_error = n;
            error = std::current_exception();
          }
          failed = true;
          return;
        }
      }
    }
  };

  const int threads = ResolveThreads(options.threads, n);
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  for (int k = 1; k < threads; ++k) workers.emplace_back(work);
  work();  // the calling thread is a worker too
  for (std::thread& w : workers) w.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace salto

// A progress bar on standard error for long commands (scans), drawn only when standard error is
// a terminal, so pipes, files and tests see nothing.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "salto/parallel.hpp"

namespace salto::cli {

/// Draws "label [#####.....] done/total" on stderr, at most ~10 times a second, and clears the
/// line when finished. Inactive (draws nothing) unless stderr is a terminal or `force` is set.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = true, bool force = false);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  bool active() const { return active_; }
  /// A callback for ParallelOptions::progress (empty when inactive, so the work pays nothing).
  ProgressFn Callback();

 private:
  void Draw(std::size_t done, std::size_t total);

  std::string label_;
  bool active_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace salto::cli

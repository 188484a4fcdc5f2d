#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace salto::cli {

ProgressBar::ProgressBar(std::string label, bool enabled, bool force)
    : label_(std::move(label)), active_(enabled && (force || ::isatty(STDERR_FILENO) == 1)) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputs("\r\033[K", stderr);  // clear the bar's line
}

ProgressFn ProgressBar::Callback() {
  if (!active_) return {};
  return [this](std::size_t done, std::size_t total) { Draw(done, total); };
}

void ProgressBar::Draw(std::size_t done, std::size_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (done < total && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
  const std::string bar = std::string(filled, '#').append(kWidth - filled, '.');
  std::fputs(fmt::format("\r{} [{}] {}/{}", label_, bar, done, total).c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace salto::cli

#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace gaplan::cli {

Progress::Progress(long long total, bool enabled, std::string label)
    : total_(std::max(0LL, total)),
      active_(enabled && ::isatty(STDERR_FILENO) == 1),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

std::string Progress::line(long long done, long long total, double elapsed_s,
                           const std::string& label, int width) {
  const double share =
      total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0)
                : 1.0;
  const int filled = static_cast<int>(std::lround(share * width));
  std::string eta = "--:--";
  if (done > 0 && done < total) {
    const auto left = static_cast<long long>(
        std::lround(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done)));
    eta = left >= 3600 ? fmt::format("{}:{:02}:{:02}", left / 3600, left / 60 % 60, left % 60)
                       : fmt::format("{}:{:02}", left / 60, left % 60);
  } else if (done >= total) {
    eta = "0:00";
  }
  return fmt::format("[{}{}] {}/{} {}  ETA {}", std::string(static_cast<std::size_t>(filled), '#'),
                     std::string(static_cast<std::size_t>(width - filled), '.'), done, total, label,
                     eta);
}

void Progress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // \r and clear-to-end-of-line: the bar redraws in place.
  std::fprintf(stderr, "\r%s\x1b[K", line(done_, total_, elapsed, label_).c_str());
  std::fflush(stderr);
}

void Progress::tick(long long n) {
  if (!active_) return;
  std::lock_guard lock(mu_);
  if (finished_) return;
  done_ = std::min(total_, done_ + n);
  draw(false);
}

void Progress::finish() {
  if (!active_) return;
  std::lock_guard lock(mu_);
  if (finished_) return;
  finished_ = true;
  if (done_ < total_) {
    // Stopped early (a run that reached its goal): nothing worth keeping on screen.
    std::fputs("\r\x1b[K", stderr);
    std::fflush(stderr);
    return;
  }
  draw(true);
  std::fputc('\n', stderr);
}

}  // namespace gaplan::cli

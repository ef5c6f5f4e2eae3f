#pragma once
// A progress bar for long commands: "runs done / total, ETA", drawn on stderr
// only when stderr is a terminal, and never when disabled (--quiet). Safe to
// tick from several threads.

#include <chrono>
#include <mutex>
#include <string>

namespace gaplan::cli {

class Progress {
 public:
  // `enabled` false (e.g. --quiet) keeps it silent even on a terminal.
  Progress(long long total, bool enabled, std::string label = "runs");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // One unit done. Redraws at most every 100 ms.
  void tick(long long n = 1);
  // Draws the final state and ends the line, or erases the bar when fewer than
  // `total` were done (also done by the destructor).
  void finish();

  bool active() const { return active_; }
  // The text of the bar, e.g. "[#####.....] 5/10 runs  ETA 0:12"; exposed for tests.
  static std::string line(long long done, long long total, double elapsed_s,
                          const std::string& label, int width = 30);

 private:
  void draw(bool force);

  std::mutex mu_;
  long long total_, done_ = 0;
  bool active_, finished_ = false;
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace gaplan::cli

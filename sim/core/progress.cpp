#include "sim/core/progress.h"

#include <unistd.h>

#include <cstdio>

#include "sim/core/log.h"

namespace millimap {

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_),
      enabled_(CurrentVerbosity() != Verbosity::kQuiet),
      tty_(isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() { Finish(); }

void Progress::Advance(size_t n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // Lines go to a log file when stderr is not a terminal: report less often there.
  const auto interval = tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(5000);
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_print_ < interval) return;
  last_print_ = now;
  Print(false);
}

void Progress::SetDetail(const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  detail_ = detail;
}

void Progress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_) Print(true);
}

void Progress::Print(bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const size_t done = done_;
  char line[384];
  const std::string detail = detail_.empty() ? "" : ", " + detail_;
  if (total_ > 0) {
    const double fraction = static_cast<double>(done) / static_cast<double>(total_);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::snprintf(line, sizeof line, "%s: %zu/%zu (%.0f%%) %.1f s%s%s", label_.c_str(), done,
                  total_, 100 * fraction, elapsed,
                  final ? "" : (", eta " + std::to_string(static_cast<int>(eta)) + " s").c_str(),
                  detail.c_str());
  } else {
    std::snprintf(line, sizeof line, "%s: %zu %.1f s%s", label_.c_str(), done, elapsed,
                  detail.c_str());
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line, final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace millimap

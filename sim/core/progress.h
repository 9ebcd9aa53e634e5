#pragma once
// Progress of a long job, reported on stderr at most a few times a second; silent when the
// process runs with --quiet. Safe to advance from several threads.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace millimap {

class Progress {
 public:
  // `total` is the number of work items (frames, patches, ...); 0 means unknown.
  Progress(std::string label, size_t total);
  ~Progress();  // Finishes the report if Finish was not called.

  void Advance(size_t n = 1);
  // Text shown after the count, e.g. the current losses of a training ("G 3.2 D 0.41").
  void SetDetail(const std::string& detail);
  // Prints the final line: items done and the time taken.
  void Finish();

  size_t done() const { return done_; }

 private:
  void Print(bool final);

  std::string label_;
  std::string detail_;  // guarded by mutex_
  size_t total_;
  std::atomic<size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::mutex mutex_;
  bool finished_ = false;
  bool enabled_;
  bool tty_;
};

}  // namespace millimap

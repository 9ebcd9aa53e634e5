#pragma once
// CPU time of the calling thread (POSIX CLOCK_THREAD_CPUTIME_ID), s: what the benchmarks
// report as "one core", unaffected by other processes time-slicing the machine.

#include <ctime>

namespace millimap {

inline double ThreadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace millimap

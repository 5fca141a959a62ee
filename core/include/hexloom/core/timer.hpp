#pragma once
/// @file timer.hpp
#include <chrono>
#include <ctime>

namespace hexloom {
/// Wall-clock stopwatch.
class Timer {
 public:
  Timer() : t0_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
 private:
  std::chrono::steady_clock::time_point t0_;
};

/// CPU seconds of the calling thread: budgets that do not depend on the machine's load.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace hexloom

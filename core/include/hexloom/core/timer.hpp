#pragma once
/// @file timer.hpp
#include <chrono>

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
}  // namespace hexloom

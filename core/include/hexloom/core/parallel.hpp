#pragma once
/// @file parallel.hpp
/// hexloom's parallel loops (oneTBB underneath; no TBB type in this header). Every loop here splits its range into
/// blocks whose bounds depend only on the range and the block size, never on the number of threads, and a
/// reduction adds the blocks' partial results in block order: a result is the same, bit for bit, with 1 thread
/// or many (the `--threads N` option and `set threads N` choose how many).
#include <cstddef>
#include <functional>
#include <memory>

namespace hexloom::parallel {

/// Use at most n threads in hexloom's loops (n <= 0: as many as the machine has cores). Process-wide.
void set_threads(int n);
/// The number of threads the loops may use now. With n set, the loops get n threads even on a machine with fewer cores.
int threads();
/// The machine's cores (what set_threads(0) gives).
int hardware_threads();

/// Call f(begin, end) for the blocks [b*grain, min(n, (b+1)*grain)) of [0, n), in parallel. Blocks must not write
/// to the same memory.
void for_blocks(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& f);

/// Call f(i) for every i in [0, n), in parallel blocks of `grain`.
template <class F>
void for_each(std::size_t n, std::size_t grain, const F& f) {
  for_blocks(n, grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) f(i);
  });
}

/// The sum of block(begin, end) over the blocks of [0, n) (as for_blocks), added in block order: deterministic.
double sum_blocks(std::size_t n, std::size_t grain, const std::function<double(std::size_t, std::size_t)>& block);

/// While one lives, counts the threads that run blocks of the loops above (for tests: that a loop meant to use two
/// threads did, so that a comparison of 1 and 2 threads can fail), and makes every parallel loop of two or more blocks
/// use two threads: the calling thread waits (at most a second) before its first block until another thread has run
/// one. One at a time; costs the loops an atomic load per block when none lives.
class ThreadCensus {
 public:
  ThreadCensus();
  ~ThreadCensus();
  ThreadCensus(const ThreadCensus&) = delete;
  ThreadCensus& operator=(const ThreadCensus&) = delete;
  /// The threads that ran at least one block since construction.
  int threads() const;
  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace hexloom::parallel

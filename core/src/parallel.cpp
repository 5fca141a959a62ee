// hexloom's parallel loops on oneTBB (parallel.hpp).
#include "hexloom/core/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hexloom::parallel {

struct ThreadCensus::State {
  std::mutex mutex;
  std::set<std::thread::id> ids;
  void note() {
    std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  }
};

namespace {
/// One loop run under a census: the thread that called the loop holds back from its blocks (for at most a second)
/// until another thread has run one, so a loop of two or more blocks in an arena of two or more slots uses two threads
/// however short it is (without it, a worker that is slow to wake finds a short loop done; on this machine a 2-thread
/// smoothing test ran every block on one thread). Which thread runs which block cannot change a result (the blocks'
/// bounds do not depend on the threads), only whether two threads ran.
struct CensusLoop {
  std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> other_ran{false};
  void before_block() {
    if (std::this_thread::get_id() != caller) {
      other_ran.store(true, std::memory_order_release);
      return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (!other_ran.load(std::memory_order_acquire) && std::chrono::steady_clock::now() < until)
      std::this_thread::yield();
  }
};
}  // namespace

namespace {
std::mutex g_mutex;
std::unique_ptr<tbb::global_control> g_control;
// With a thread count set, the loops run in an arena of that many slots: the count is then what they get even where
// it is more than the machine's cores (the global control lets oneTBB start the workers; an arena of the default size
// on a one-core machine would have a single slot, and a "2 threads" run would use one).
std::shared_ptr<tbb::task_arena> g_arena;
int g_threads = 0;  // 0: not set (all cores)
std::atomic<ThreadCensus::State*> g_census{nullptr};

void note_block() {
  if (ThreadCensus::State* c = g_census.load(std::memory_order_acquire)) c->note();
}
}  // namespace

ThreadCensus::ThreadCensus() : state_(std::make_unique<State>()) {
  State* expected = nullptr;
  if (!g_census.compare_exchange_strong(expected, state_.get())) throw std::logic_error("ThreadCensus: one at a time");
}
ThreadCensus::~ThreadCensus() { g_census.store(nullptr, std::memory_order_release); }
int ThreadCensus::threads() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return static_cast<int>(state_->ids.size());
}

int hardware_threads() { return std::max(1, tbb::info::default_concurrency()); }

void set_threads(int n) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_arena.reset();
  g_control.reset();
  g_threads = n > 0 ? n : 0;
  if (g_threads > 0) {
    g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<std::size_t>(g_threads));
    if (g_threads > 1) g_arena = std::make_shared<tbb::task_arena>(g_threads);
  }
}

int threads() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_threads > 0 ? g_threads : hardware_threads();
}

void for_blocks(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& f) {
  if (n == 0) return;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t nb = (n + grain - 1) / grain;
  std::shared_ptr<tbb::task_arena> arena;
  int nthreads = 0;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    arena = g_arena;
    nthreads = g_threads > 0 ? g_threads : hardware_threads();
  }
  if (nb == 1 || nthreads == 1) {
    note_block();
    for (std::size_t b = 0; b < nb; ++b) f(b * grain, std::min(n, (b + 1) * grain));
    return;
  }
  std::optional<CensusLoop> census;
  if (g_census.load(std::memory_order_acquire)) census.emplace();
  auto loop = [&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, nb, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          if (census) census->before_block();
          note_block();
          for (std::size_t b = r.begin(); b != r.end(); ++b) f(b * grain, std::min(n, (b + 1) * grain));
        },
        tbb::simple_partitioner());
  };
  if (arena) arena->execute(loop);
  else loop();
}

double sum_blocks(std::size_t n, std::size_t grain, const std::function<double(std::size_t, std::size_t)>& block) {
  if (n == 0) return 0;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t nb = (n + grain - 1) / grain;
  std::vector<double> part(nb, 0.0);
  for_blocks(nb, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) part[i] = block(i * grain, std::min(n, (i + 1) * grain));
  });
  double s = 0;
  for (double p : part) s += p;
  return s;
}

}  // namespace hexloom::parallel

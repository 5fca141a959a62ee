// hexloom's parallel loops on oneTBB (parallel.hpp).
#include "hexloom/core/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <vector>

namespace hexloom::parallel {

namespace {
std::mutex g_mutex;
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;  // 0: not set (all cores)
}  // namespace

int hardware_threads() { return std::max(1, tbb::info::default_concurrency()); }

void set_threads(int n) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_control.reset();
  g_threads = n > 0 ? n : 0;
  if (g_threads > 0)
    g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<std::size_t>(g_threads));
}

int threads() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_threads > 0 ? g_threads : hardware_threads();
}

void for_blocks(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& f) {
  if (n == 0) return;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t nb = (n + grain - 1) / grain;
  if (nb == 1 || threads() == 1) {
    for (std::size_t b = 0; b < nb; ++b) f(b * grain, std::min(n, (b + 1) * grain));
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nb, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b != r.end(); ++b) f(b * grain, std::min(n, (b + 1) * grain));
      },
      tbb::simple_partitioner());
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

// Smoothing cost vs mesh size: a structured n^3 grid with interior nodes perturbed by +-0.3 h
// (valid but distorted), smoothed with the defaults (condition number, fixed boundary), and the
// untangler on a grid perturbed by +-1.0 h (many inverted hexes). Run:
//   build/primal/bench/primal/primal_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "fixtures/structured.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/primal/link_repair.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/core/timer.hpp"

using namespace hexloom;

namespace {
HexMesh perturbed_grid(int n, double amp, unsigned seed) {
  HexMesh m = fixtures::structured_grid(n, n, n);
  fixtures::perturb_interior(m, amp / n, seed);
  return m;
}

void set_counters(benchmark::State& st, const HexMesh& m, const primal::SmoothResult& r) {
  st.counters["hexes"] = static_cast<double>(m.num_hexes());
  st.counters["sweeps"] = r.passes;
  st.counters["min_sj_before"] = r.min_sj_before;
  st.counters["min_sj_after"] = r.min_sj_after;
  st.counters["inverted_after"] = static_cast<double>(r.inverted_after);
  st.counters["us_per_hex"] = 1e6 * r.seconds / static_cast<double>(m.num_hexes());
}

void BM_SmoothConditionNumber(benchmark::State& st) {
  log::set_level(log::Level::Warning);
  for (auto _ : st) {
    st.PauseTiming();
    HexMesh m = perturbed_grid(static_cast<int>(st.range(0)), 0.3, 1);
    st.ResumeTiming();
    auto r = primal::smooth_shape(m);
    st.PauseTiming();
    set_counters(st, m, r);
    st.ResumeTiming();
  }
}
void BM_SmoothLaplacian(benchmark::State& st) {
  log::set_level(log::Level::Warning);
  for (auto _ : st) {
    st.PauseTiming();
    HexMesh m = perturbed_grid(static_cast<int>(st.range(0)), 0.3, 1);
    st.ResumeTiming();
    auto r = primal::smooth_laplacian(m);
    st.PauseTiming();
    set_counters(st, m, r);
    st.ResumeTiming();
  }
}
void BM_Untangle(benchmark::State& st) {
  log::set_level(log::Level::Warning);
  for (auto _ : st) {
    st.PauseTiming();
    HexMesh m = perturbed_grid(static_cast<int>(st.range(0)), 1.0, 2);
    st.ResumeTiming();
    auto r = primal::untangle(m);
    st.PauseTiming();
    set_counters(st, m, r);
    st.ResumeTiming();
  }
}
}  // namespace

// 22^3 = 10648, 46^3 = 97336, 74^3 = 405224 hexes (about 1e4, 1e5, 4e5).
BENCHMARK(BM_SmoothConditionNumber)->Arg(22)->Arg(46)->Arg(74)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SmoothLaplacian)->Arg(22)->Arg(46)->Arg(74)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Untangle)->Arg(22)->Arg(46)->Arg(74)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
// The connectivity scan place_interior_nodes runs first (find_link_defects: node links + improper hex pairs).
void BM_LinkScan(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  HexMesh m = fixtures::structured_grid(n, n, n);
  std::size_t defects = 0;
  double seconds = 0;
  for (auto _ : st) {
    Timer t;
    defects = primal::find_link_defects(m).defects.size();
    seconds = t.seconds();
  }
  st.counters["hexes"] = static_cast<double>(m.num_hexes());
  st.counters["defects"] = static_cast<double>(defects);
  st.counters["us_per_hex"] = 1e6 * seconds / static_cast<double>(m.num_hexes());
}
BENCHMARK(BM_LinkScan)->Arg(22)->Arg(46)->Arg(74)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_MAIN();

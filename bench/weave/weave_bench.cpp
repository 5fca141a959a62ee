// Weave time of mapped bricks of 1e3, 1e4, 1e5 and 1e6 hexes (issue 5: 1e6 < 10 s, time/hex at 1e6 within 1.5x of 1e4).
#include <benchmark/benchmark.h>

#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"

namespace {
void BM_WeaveBrick(benchmark::State& state) {
  const int a = static_cast<int>(state.range(0)), b = static_cast<int>(state.range(1)),
            c = static_cast<int>(state.range(2));
  hexloom::QuadMesh m = hexloom::weave::brick_surface(a, b, c);
  hexloom::weave::WeaveOptions o;
  o.build_stc = false;
  std::size_t hexes = 0;
  for (auto _ : state) {
    auto r = hexloom::weave::weave(m, o);
    if (!r.complete) state.SkipWithError("weave stalled");
    hexes = r.stats.hexes;
    benchmark::DoNotOptimize(r.hexes.num_hexes());
  }
  state.counters["hexes"] = static_cast<double>(hexes);
  state.counters["s_per_hex"] =
      benchmark::Counter(static_cast<double>(hexes), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
}  // namespace

BENCHMARK(BM_WeaveBrick)->Args({10, 10, 10})->Args({20, 25, 20})->Args({40, 50, 50})->Args({100, 100, 100})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();

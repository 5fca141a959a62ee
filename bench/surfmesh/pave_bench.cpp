// Paving time per 1000 quads on a disk (the top face of a cylinder of radius 10) for about 1e3, 1e4
// and 1e5 quads. Run: build/<dir>/bench/surfmesh/surfmesh_bench
// The counter `ms_per_1000_quads` must stay nearly constant (near-linear growth).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace {

void BM_PaveDisk(benchmark::State& state) {
  hexloom::log::set_level(hexloom::log::Level::Warning);
  const double target = static_cast<double>(state.range(0));
  const double radius = 10;
  // the pave scheme gives about 1.8 * area / size^2 quads
  const double size = std::sqrt(1.8 * std::numbers::pi * radius * radius / target);
  hexloom::geom::Model m;
  m.cylinder(2, radius);
  std::size_t quads = 0;
  double min_sj = 0, mean_sj = 0;
  double seconds = 0;
  for (auto _ : state) {
    hexloom::Timer t;
    hexloom::ModelMesh mm;
    hexloom::surfmesh::MeshSpecs specs;
    specs.default_size = size;
    specs.surfaces[1].scheme = hexloom::surfmesh::Scheme::Pave;
    auto r = hexloom::surfmesh::mesh_surfaces(m, mm, specs, {1});
    quads = r.at(0).quads;
    min_sj = r.at(0).min_scaled_jacobian;
    mean_sj = r.at(0).mean_scaled_jacobian;
    benchmark::DoNotOptimize(mm);
    seconds += t.seconds();
  }
  state.counters["quads"] = static_cast<double>(quads);
  state.counters["min_sj"] = min_sj;
  state.counters["mean_sj"] = mean_sj;
  state.counters["ms_per_1000_quads"] = 1000.0 * seconds / static_cast<double>(state.iterations()) /
                                        (static_cast<double>(quads) / 1000.0);
}
BENCHMARK(BM_PaveDisk)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();

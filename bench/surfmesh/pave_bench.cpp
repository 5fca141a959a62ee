// Paving time per 1000 quads on a disk (the top face of a cylinder of radius 10) for about 1e3, 1e4
// and 1e5 quads, with the advancing-front paver (the `scheme pave` default) and, for reference, the
// indirect method. Run: build/<dir>/bench/surfmesh/surfmesh_bench
// The counter `ms_per_1000_quads` must stay nearly constant (near-linear growth); `advancing_front`
// is 1 when the advancing-front paver produced the mesh (0: it fell back to the indirect method).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>

#include "detail/paver.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace {

void pave_disk(benchmark::State& state, bool advancing_front) {
  hexloom::log::set_level(std::getenv("HEXLOOM_PAVE_TRACE") ? hexloom::log::Level::Debug : hexloom::log::Level::Warning);
  const double target = static_cast<double>(state.range(0));
  const double radius = 10;
  // the advancing-front paver gives about area / size^2 quads, the indirect method about 1.8 x that
  const double per = advancing_front ? 1.0 : 1.8;
  const double size = std::sqrt(per * std::numbers::pi * radius * radius / target);
  hexloom::geom::Model m;
  m.cylinder(2, radius);
  auto& opt = hexloom::surfmesh::detail::default_pave_options();
  const bool saved = opt.advancing_front;
  opt.advancing_front = advancing_front;
  std::size_t quads = 0, irregular = 0;
  double min_sj = 0, mean_sj = 0;
  double seconds = 0;
  bool af = false;
  for (auto _ : state) {
    hexloom::Timer t;
    hexloom::ModelMesh mm;
    hexloom::surfmesh::MeshSpecs specs;
    specs.default_size = size;
    specs.surfaces[1].scheme = hexloom::surfmesh::Scheme::Pave;
    auto r = hexloom::surfmesh::mesh_surfaces(m, mm, specs, {1});
    seconds += t.seconds();
    quads = r.at(0).quads;
    irregular = r.at(0).irregular_nodes;
    min_sj = r.at(0).min_scaled_jacobian;
    mean_sj = r.at(0).mean_scaled_jacobian;
    af = hexloom::surfmesh::detail::last_pave_method(1) == hexloom::surfmesh::detail::PaveMethod::AdvancingFront;
    benchmark::DoNotOptimize(mm);
  }
  opt.advancing_front = saved;
  state.counters["quads"] = static_cast<double>(quads);
  state.counters["advancing_front"] = af ? 1 : 0;
  state.counters["irregular_nodes"] = static_cast<double>(irregular);
  state.counters["min_sj"] = min_sj;
  state.counters["mean_sj"] = mean_sj;
  state.counters["ms_per_1000_quads"] = 1000.0 * seconds / static_cast<double>(state.iterations()) /
                                        (static_cast<double>(quads) / 1000.0);
}

void BM_PaveDisk(benchmark::State& state) { pave_disk(state, true); }
void BM_PaveDiskIndirect(benchmark::State& state) { pave_disk(state, false); }
BENCHMARK(BM_PaveDisk)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PaveDiskIndirect)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();

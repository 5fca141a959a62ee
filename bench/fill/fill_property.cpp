// fill_property [cases=10000] [max_intervals=18]: the fill's property run over random quad spheres (fill/random_surfaces),
// as the default test does with 500 cases; prints the totals, the worst case and the time per case.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "hexloom/fill/fill.hpp"
#include "hexloom/fill/random_surfaces.hpp"

int main(int argc, char** argv) {
  using namespace hexloom;
  const int cases = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int max_n = argc > 2 ? std::atoi(argv[2]) : 18;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t quads = 0, hexes = 0, failures = 0, lo = 1u << 30, hi = 0;
  double worst = 1, worst_mean = 1;
  for (int i = 1; i <= cases; ++i) {
    fill::RandomSurfaceOptions o;
    const auto seed = static_cast<std::uint32_t>(i);
    o.cube_intervals = (i % 50 == 0) ? 1 + (i / 50) % max_n : 1 + i % 4;
    o.flips = (i % 7) * o.cube_intervals * o.cube_intervals;
    o.collapses = (i % 3) * o.cube_intervals;
    o.seed = seed;
    try {
      const QuadMesh s = fill::random_sphere_quads(o);
      fill::FillOptions fo;
      fo.smooth_sweeps = 5;
      const fill::FillResult r = fill::fill_by_tet_dicing(s, fo);
      if (!check_valid(r.hexes, &r.boundary).empty() || r.report.inverted) {
        ++failures;
        fmt::print("case {}: invalid fill ({} quads)\n", i, s.num_quads());
      }
      quads += s.num_quads();
      hexes += r.report.hexes;
      lo = std::min(lo, s.num_quads());
      hi = std::max(hi, s.num_quads());
      worst = std::min(worst, r.report.min_scaled_jacobian);
      worst_mean = std::min(worst_mean, r.report.mean_scaled_jacobian);
    } catch (const std::exception& e) {
      ++failures;
      fmt::print("case {}: {}\n", i, e.what());
    }
    if (i % 1000 == 0) fmt::print("{} cases...\n", i);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{} cases ({}..{} quads, {} in all) -> {} hexes; {} failed; worst min SJ {:.3f}, worst mean SJ {:.3f}; "
             "{:.1f} s ({:.1f} ms per case)\n",
             cases, lo, hi, quads, hexes, failures, worst, worst_mean, secs, 1000 * secs / cases);
  return failures ? 1 : 0;
}

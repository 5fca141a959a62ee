// fill_probe JOURNAL VOLUME [size_factor=1.5] [opt=3] [sweeps=10] [smooth=1]: fill the journal's volume surface by tet
// dicing (no projection: the diced boundary stays on the surface triangles) and print the counts, times and quality.
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "hexloom/core/log.hpp"
#include "hexloom/fill/fill.hpp"
#include "journal_surface.hpp"

int main(int argc, char** argv) {
  using namespace hexloom;
  if (argc < 3) {
    fmt::print(stderr, "usage: fill_probe JOURNAL VOLUME [size_factor=1.5] [opt=3] [sweeps=10] [smooth=1]\n");
    return 2;
  }
  const QuadMesh s = bench::journal_volume_surface(argv[1], std::atoi(argv[2]));
  fill::FillOptions o;
  if (argc > 3) o.tets.size_factor = std::atof(argv[3]);
  if (argc > 4) o.tets.optimize_steps = std::atoi(argv[4]);
  if (argc > 5) o.smooth_sweeps = std::atoi(argv[5]);
  if (argc > 6) o.smooth = std::atoi(argv[6]) != 0;
  const fill::FillResult r = fill::fill_by_tet_dicing(s, o);
  const fill::FillReport& p = r.report;
  fmt::print("{} quads -> {} triangles -> {} tets -> {} hexes; boundary {} quads; tets {:.3f} s, dice {:.3f} s, smooth "
             "{:.3f} s; scaled Jacobian min {:.3f} mean {:.3f}, {} inverted; tet mean ratio min {:.3f} mean {:.3f}\n",
             p.surface_quads, p.triangles, p.tets, p.hexes, p.boundary_quads, p.seconds_tets, p.seconds_dice,
             p.seconds_smooth, p.min_scaled_jacobian, p.mean_scaled_jacobian, p.inverted, p.tet_min_quality,
             p.tet_mean_quality);
  return 0;
}

// The untangler alone on a weave dump (primal_weave_dump): the interior placed as `mesh volume` places it (link
// repair, front offset, harmonic solve; no smoothing), then primal::untangle with the boundary nodes fixed, as
// place_interior_nodes calls it. Prints the untangler's result and its CPU time, so changes to the untangler can be
// compared on real weave output without the rest of the pipeline. Run:
//   build/release/bench/primal/primal_untangle_bench DUMP.txt [threads] [repeats]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/smooth.hpp"
#include "weave_case.hpp"

using namespace hexloom;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: primal_untangle_bench DUMP.txt [threads] [repeats]\n");
    return 2;
  }
  const int threads = argc > 2 ? std::atoi(argv[2]) : 0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 1;
  parallel::set_threads(threads);
  if (std::getenv("HEXLOOM_DEBUG")) log::set_level(log::Level::Debug);
  weave_case::Case c = weave_case::read(argv[1]);
  primal::PlacementOptions po;
  po.smooth = false;
  primal::place_interior_nodes(c.mesh, c.k, po);
  for (int i = 0; i < repeats; ++i) {
    HexMesh m = c.mesh;
    primal::UntangleOptions uo;
    for (std::size_t n = 0; n < c.k; ++n) uo.boundary.fixed_nodes.push_back(NodeId(n));
    const Timer t;
    const primal::SmoothResult r = primal::untangle(m, uo);
    std::printf("untangle: %zu hexes, %zu -> %zu inverted, min SJ %.4f -> %.4f, %d passes, %.3f s\n", m.num_hexes(),
                r.inverted_before, r.inverted_after, r.min_sj_before, r.min_sj_after, r.passes, t.seconds());
  }
  return 0;
}

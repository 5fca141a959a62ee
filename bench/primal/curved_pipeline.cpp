// The primal pipeline on weave-like connectivity of curved shapes (see curved_shapes.hpp):
// place_interior_nodes -> auto_pillow, with scaled Jacobian after each step. Run:
//   build/primal/bench/primal/primal_curved [scale = 1]
#include <cstdio>
#include <cstdlib>

#include "curved_shapes.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/validity.hpp"

using namespace hexloom;

int main(int argc, char** argv) {
  log::set_level(log::Level::Warning);
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  auto n = [&](int v) { return std::max(2, static_cast<int>(v * scale + 0.5)); };
  struct Case {
    const char* name;
    shapes::ShapeMesh s;
  };
  Case cases[] = {{"cylinder", shapes::cylinder(n(8), n(10))},
                  {"quarter_torus", shapes::quarter_torus(n(4), n(12))},
                  {"sphere", shapes::sphere(n(8))}};
  std::printf("%-14s %7s %8s %10s %10s %8s %7s %8s %8s %7s\n", "shape", "hexes", "surf_min", "placed_min",
              "placed_avg", "doublets", "hexes", "min_sj", "mean_sj", "time_s");
  std::printf("(then: certified = hexes whose det J > 0 is proved by Bezier bounds)\n");
  for (auto& c : cases) {
    Timer t;
    HexMesh& m = c.s.mesh;
    const double surf_min = primal::quad_quality(boundary_quads(m), quality::Metric::ScaledJacobian).min;
    primal::place_interior_nodes(m, c.s.k);
    auto q1 = primal::hex_quality(m, quality::Metric::ScaledJacobian);
    std::size_t hexes0 = m.num_hexes();
    auto d = primal::find_doublets(m);
    const HexMesh placed = m;
    // the default auto pillow, then the other shrink sets for comparison
    struct Scope {
      const char* name;
      primal::PillowScope scope;
      int rings;
    } scopes[] = {{"default", primal::PillowOptions{}.scope, primal::PillowOptions{}.local_rings},
                  {"whole", primal::PillowScope::Whole, 0},
                  {"local+0", primal::PillowScope::Local, 0},
                  {"local+1", primal::PillowScope::Local, 1},
                  {"local+2", primal::PillowScope::Local, 2}};
    for (const Scope& sc : scopes) {
      m = placed;
      Timer tp;
      primal::PillowOptions po;
      po.scope = sc.scope;
      po.local_rings = sc.rings;
      primal::auto_pillow(m, po);
      auto q2 = primal::hex_quality(m, quality::Metric::ScaledJacobian);
      bool valid = check_valid(m).empty();
      auto cert = primal::check_jacobians(m);
      std::printf("%-14s %7zu %8.3f %10.3f %10.3f %8zu %7zu %8.3f %8.3f %7.2f%s  %s, certified %zu/%zu\n", c.name,
                  hexes0, surf_min, q1.min, q1.average, d.flat_boundary_hexes.size(), m.num_hexes(), q2.min,
                  q2.average, tp.seconds(), valid ? "" : " INVALID", sc.name, cert.valid, m.num_hexes());
    }
    (void)t;
  }
  return 0;
}

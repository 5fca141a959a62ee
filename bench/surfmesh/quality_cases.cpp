// Prints the paving quality of the test faces as CSV (case,quads,min_sj,mean_sj,irregular,seconds),
// for bench/surfmesh/gmsh_compare.sh. The faces and sizes are those of tests/surfmesh/geometry_test.cpp
// (SurfMeshPaveQuality.*) and tests/surfmesh/pave_front_test.cpp (PaveFront.WholeSphere).
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "fixtures/paving_faces.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

using namespace hexloom;

int main() {
  log::set_level(log::Level::Warning);
  struct Case {
    std::string name;
    std::function<void(geom::Model&)> make;
    int surface;
    double size;
  };
  std::vector<Case> cases{
      {"plate_3_holes",
       [](geom::Model& m) { fixtures::plate_with_three_holes(m); },
       1, 0.5},
      {"disk", [](geom::Model& m) { m.cylinder(2, 5); }, 1, 0.4},
      {"cylinder_side", [](geom::Model& m) { m.cylinder(6, 2); }, 3, 0.4},
      {"hemisphere",
       [](geom::Model& m) {
         geom::SphereOptions o;
         o.z = 1;
         m.sphere(3, o);
       },
       1, 0.3},
      {"sphere", [](geom::Model& m) { m.sphere(3); }, 1, 0.3},  // the whole sphere: two paved domes
      {"torus", [](geom::Model& m) { m.torus(5, 1.5); }, 1, 0.5},
  };
  std::printf("case,quads,min_sj,mean_sj,irregular,seconds\n");
  for (const Case& c : cases) {
    geom::Model m;
    c.make(m);
    ModelMesh mm;
    surfmesh::MeshSpecs specs;
    specs.default_size = c.size;
    specs.surfaces[c.surface].scheme = surfmesh::Scheme::Pave;
    Timer t;
    auto r = surfmesh::mesh_surfaces(m, mm, specs, {c.surface});
    double sec = t.seconds();
    auto q = surfmesh::surface_quality(m, mm, c.surface);
    std::printf("%s,%zu,%.4f,%.4f,%zu,%.4f\n", c.name.c_str(), q.quads, q.min_scaled_jacobian, q.mean_scaled_jacobian,
                q.irregular_nodes, sec);
  }
}

// Faces of real CAD parts (issue 13): each bad case of the corpus (bench/cad/corpus.sh) as a small model.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

/// The faces of volume v whose surface kind is k.
std::vector<int> faces_of_kind(const geom::Model& m, int v, geom::SurfaceKind k) {
  std::vector<int> out;
  for (int s : m.volume_surfaces(v))
    if (m.surface_kind(s) == k) out.push_back(s);
  return out;
}

TEST(SurfMeshCadFaces, SphericalZoneBetweenTwoCirclesMeshesClosed) {
  // a sphere cut by two parallel planes: the zone's wire runs circle, seam, circle, seam back; the sphere
  // domain drops the seam, and the two circles are its loops (before: "surface 2: loop 1 does not close in the
  // parameter domain", on Gmsh's boolean and primitives demos)
  geom::Model m;
  const int b = m.sphere(1);
  const int box = m.brick(4, 4, 0.8);
  const std::vector<int> r = m.intersect({b, box});
  ASSERT_EQ(r.size(), 1u);
  const int v = r.front();
  const std::vector<int> zone = faces_of_kind(m, v, geom::SurfaceKind::Sphere);
  ASSERT_EQ(zone.size(), 1u);
  ASSERT_EQ(m.surface_loops(zone[0]).size(), 1u) << "one wire through the seam";
  MeshSpecs specs;
  specs.volumes[v].size = 0.25;
  ModelMesh mm;
  mesh_volume_surfaces(m, mm, specs, {v});
  test::expect_done_when(m, mm, v);
  const SurfaceQuality q = surface_quality(m, mm, zone[0]);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GT(q.min_scaled_jacobian, 0.3);
}

}  // namespace
}  // namespace hexloom::surfmesh

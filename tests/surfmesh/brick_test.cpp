#include <gtest/gtest.h>

#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

TEST(SurfMeshBrick, Size1Gives136MappedQuadsClosedAndOutward) {
  geom::Model m;
  int v = m.brick(10, 4, 2);
  ModelMesh mm;
  MeshSpecs specs;
  specs.volumes[v].size = 1.0;
  auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  ASSERT_EQ(reports.size(), 6u);
  std::size_t total = 0;
  for (const auto& r : reports) {
    EXPECT_EQ(r.scheme_used, Scheme::Map) << "surface " << r.surface;
    EXPECT_NEAR(r.min_scaled_jacobian, 1.0, 1e-9);
    total += r.quads;
  }
  EXPECT_EQ(total, 136u);
  for (int c : m.volume_curves(v)) {
    double len = m.curve_length(c);
    EXPECT_EQ(curve_intervals(mm, c), static_cast<int>(std::lround(len))) << "curve " << c;
  }
  test::expect_closed_outward(m, mm, v);
  // nodes lie on their surfaces
  for (int s : m.volume_surfaces(v)) EXPECT_LT(surface_quality(m, mm, s).max_distance_to_surface, 1e-9);
}

TEST(SurfMeshBrick, MeshingSurfacesTwiceIsANoOp) {
  geom::Model m;
  int v = m.brick(2, 2, 2);
  ModelMesh mm;
  MeshSpecs specs;
  specs.default_size = 0.5;
  auto r1 = mesh_surfaces(m, mm, specs, {1});
  ASSERT_EQ(r1.size(), 1u);
  EXPECT_EQ(r1[0].quads, 16u);
  std::size_t nodes = mm.num_nodes();
  EXPECT_TRUE(mesh_surfaces(m, mm, specs, {1}).empty());
  EXPECT_EQ(mm.num_nodes(), nodes);
  // the rest of the volume conforms to surface 1's curves
  mesh_volume_surfaces(m, mm, specs, {v});
  test::expect_closed_outward(m, mm, v);
}

TEST(SurfMeshCurve, BiasFactorGrowsIntervalsFromStartVertex) {
  auto s = curve_node_lengths(7.0, 3, 2.0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[1], 1.0, 1e-12);
  EXPECT_NEAR(s[2], 3.0, 1e-12);
  EXPECT_NEAR(s[3], 7.0, 1e-12);
  auto r = curve_node_lengths(7.0, 3, 2.0, true);
  EXPECT_NEAR(r[1], 4.0, 1e-12);
  EXPECT_NEAR(r[2], 6.0, 1e-12);
}

TEST(SurfMeshCurve, AutoSizeScalesWithFactor) {
  geom::Model m;
  m.brick(10, 4, 2);
  EXPECT_NEAR(auto_size(m, 10.0), 2 * auto_size(m, 5.0), 1e-12);
  EXPECT_NEAR(auto_size(m, 5.0), (4 * (10 + 4 + 2) / 12.0) / 4.0, 1e-9);
}

}  // namespace
}  // namespace hexloom::surfmesh

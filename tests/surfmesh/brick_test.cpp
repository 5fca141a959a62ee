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

namespace hexloom::surfmesh {
namespace {

/// Interval lengths along a meshed curve, from its start vertex.
std::vector<double> interval_lengths(const geom::Model& m, const ModelMesh& mm, int c) {
  const auto& nodes = mm.curve_nodes.at(c);
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    out.push_back(m.curve_length_at_point(c, mm.position(nodes[i + 1])) - m.curve_length_at_point(c, mm.position(nodes[i])));
  return out;
}

TEST(SurfMeshCurve, BiasFactorOnAMeshedCurveStartsAtTheStartVertex) {
  geom::Model m;
  int v = m.brick(10, 4, 2);
  int c = 0;
  for (int k : m.volume_curves(v))
    if (std::abs(m.curve_length(k) - 10) < 1e-9) c = k;
  ASSERT_NE(c, 0);
  const auto ends = m.curve_vertices(c);
  for (int start : {0, ends[0], ends[1]}) {
    SCOPED_TRACE(start);
    ModelMesh mm;
    MeshSpecs specs;
    specs.curves[c].intervals = 5;
    specs.curves[c].hard = true;
    specs.curves[c].bias_factor = 1.5;
    if (start) specs.curves[c].bias_start_vertex = start;
    mesh_surfaces(m, mm, specs, {m.curve_surfaces(c)[0]});
    auto h = interval_lengths(m, mm, c);
    ASSERT_EQ(h.size(), 5u);
    const bool from_end = start == ends[1];
    for (std::size_t i = 0; i + 1 < h.size(); ++i) {
      double ratio = h[i + 1] / h[i];
      EXPECT_NEAR(ratio, from_end ? 1 / 1.5 : 1.5, 1e-6) << "interval " << i;
    }
    double sum = 0;
    for (double x : h) sum += x;
    EXPECT_NEAR(sum, 10.0, 1e-9);
    // nodes on the true curve
    for (NodeId n : mm.curve_nodes.at(c)) EXPECT_LT(m.project_to_curve(c, mm.position(n)).distance, 1e-9);
  }
}

TEST(SurfMeshCurve, DualBiasIsFineAtBothEnds) {
  auto s = curve_node_lengths_dual(14.0, 4, 2.0);  // 1 2 2 1 of 6 -> 14/6 each unit
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR(s[1], 14.0 / 6, 1e-12);
  EXPECT_NEAR(s[2], 7.0, 1e-12);
  EXPECT_NEAR(s[3], 14.0 - 14.0 / 6, 1e-12);
  auto o = curve_node_lengths_dual(9.0, 3, 2.0);  // 1 2 1
  EXPECT_NEAR(o[1], 9.0 / 4, 1e-12);
  EXPECT_NEAR(o[2], 9.0 - 9.0 / 4, 1e-12);
  geom::Model m;
  int v = m.brick(10, 4, 2);
  int c = 0;
  for (int k : m.volume_curves(v))
    if (std::abs(m.curve_length(k) - 10) < 1e-9) c = k;
  ModelMesh mm;
  MeshSpecs specs;
  specs.curves[c].intervals = 6;
  specs.curves[c].hard = true;
  specs.curves[c].bias_factor = 1.3;
  specs.curves[c].dual_bias = true;
  mesh_volume_surfaces(m, mm, specs, {v});
  auto h = interval_lengths(m, mm, c);
  ASSERT_EQ(h.size(), 6u);
  EXPECT_NEAR(h[1] / h[0], 1.3, 1e-6);
  EXPECT_NEAR(h[2] / h[1], 1.3, 1e-6);
  EXPECT_NEAR(h[3], h[2], 1e-6);
  EXPECT_NEAR(h[5], h[0], 1e-6);
  test::expect_closed_outward(m, mm, v);
}

}  // namespace
}  // namespace hexloom::surfmesh

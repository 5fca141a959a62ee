#include "hexloom/primal/pillow.hpp"

#include <gtest/gtest.h>

#include "fixtures/structured.hpp"
#include "hexloom/primal/quality_report.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
double min_sj(const HexMesh& m) { return hex_quality(m, quality::Metric::ScaledJacobian).min; }

// Prism over the pentagon (0,0) (1,-0.2) (2,0) (2,1) (0,1), z in [0,1], in three hexes. Hex 0 has two
// faces on the nearly flat side P-Q-R (normals 22.6 degrees apart): a doublet, its corner at Q is
// 157 degrees. (The end caps keep that angle, so the surface mesh stays valid but poor there.)
HexMesh flat_doublet_mesh() {
  HexMesh m;
  const Vec3 p2[7] = {{0, 0, 0}, {1, -0.2, 0}, {2, 0, 0}, {1, 0.5, 0}, {1, 1, 0}, {0, 1, 0}, {2, 1, 0}};
  NodeId n[2][7];
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < 7; ++i) n[z][i] = m.add_node(p2[i] + Vec3{0, 0, double(z)});
  auto hex = [&](int a, int b, int c, int d) {
    m.add_hex({n[0][a], n[0][b], n[0][c], n[0][d], n[1][a], n[1][b], n[1][c], n[1][d]});
  };
  hex(0, 1, 2, 3);  // P Q R T
  hex(0, 3, 4, 5);  // P T U V
  hex(3, 2, 6, 4);  // T R W U
  return m;
}
}  // namespace

TEST(Pillow, WholeGridGetsOneLayer) {
  HexMesh m = fixtures::structured_grid(3, 3, 3);
  std::vector<HexId> all;
  for (HexId h : id_range<HexId>(m.num_hexes())) all.push_back(h);
  QuadMesh before = boundary_quads(m);
  auto r = pillow(m, all);
  EXPECT_TRUE(r.status.is_ok()) << r.status.message;
  EXPECT_EQ(r.new_hexes, 54u);
  EXPECT_EQ(r.new_nodes, 56u);
  EXPECT_EQ(m.num_hexes(), 81u);
  EXPECT_EQ(m.num_nodes(), 64u + 56u);
  EXPECT_GT(min_sj(m), 0.3);
  // The boundary is the same quad mesh (same node ids) as before.
  EXPECT_TRUE(check_valid(m, &before).empty());
}

TEST(Pillow, SubsetOfHexesInsideTheVolume) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  std::vector<HexId> s;  // the 2x2x2 block in the middle
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    Vec3 c{};
    for (NodeId n : m.hex(h)) c += m.position(n) * 0.125;
    if (std::abs(c.x - 0.5) < 0.3 && std::abs(c.y - 0.5) < 0.3 && std::abs(c.z - 0.5) < 0.3) s.push_back(h);
  }
  ASSERT_EQ(s.size(), 8u);
  auto r = pillow(m, s);
  EXPECT_TRUE(r.status.is_ok()) << r.status.message;
  EXPECT_EQ(r.new_hexes, 24u);
  EXPECT_EQ(m.num_hexes(), 64u + 24u);
  EXPECT_GT(min_sj(m), 0.3);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(Pillow, NonManifoldShrinkSetFailsAndLeavesMeshUnchanged) {
  HexMesh m = fixtures::structured_grid(2, 2, 1);
  // Two hexes touching along one edge only: dS is non-manifold there.
  std::vector<HexId> s{HexId(0), HexId(3)};
  auto r = pillow(m, s);
  EXPECT_TRUE(r.status.failed());
  EXPECT_NE(r.status.message.find("non-manifold"), std::string::npos) << r.status.message;
  EXPECT_EQ(m.num_hexes(), 4u);
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_GT(min_sj(m), 0.0);
}

TEST(Pillow, DetectsAndRemovesFlatBoundaryDoublet) {
  HexMesh m = flat_doublet_mesh();
  ASSERT_TRUE(check_valid(m).empty());
  const double q0 = min_sj(m);
  EXPECT_LT(q0, 0.4);
  auto d = find_doublets(m);
  ASSERT_EQ(d.flat_boundary_hexes.size(), 1u);
  EXPECT_EQ(d.flat_boundary_hexes[0], HexId(0));
  auto r = auto_pillow(m);
  EXPECT_FALSE(r.status.failed()) << r.status.message;
  EXPECT_GT(r.new_hexes, 0u);
  EXPECT_TRUE(find_doublets(m).empty());
  EXPECT_GT(min_sj(m), 0.1);
  EXPECT_GT(hex_quality(m, quality::Metric::ScaledJacobian, std::vector<HexId>{HexId(0)}).min, q0)
      << "the doublet hex itself must improve";
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(Pillow, MappedGridNeedsNoPillow) {
  HexMesh m = fixtures::structured_grid(3, 2, 2);
  EXPECT_TRUE(find_doublets(m).empty());
  auto r = auto_pillow(m);
  EXPECT_EQ(r.new_hexes, 0u);
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_DOUBLE_EQ(min_sj(m), 1.0);
}

TEST(Pillow, ThroughSurfacePassesTheLayerThroughIt) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  std::vector<HexId> s;  // the half x < 0.5
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    Vec3 c{};
    for (NodeId n : m.hex(h)) c += m.position(n) * 0.125;
    if (c.x < 0.5) s.push_back(h);
  }
  ASSERT_EQ(s.size(), 32u);
  PillowOptions o;
  o.through_surfaces = {4};  // the fixture's x = 0 side
  auto r = pillow(m, s, o);
  EXPECT_TRUE(r.status.is_ok()) << r.status.message;
  EXPECT_EQ(r.new_hexes, 16u + 4u * 8u);  // interface x = 0.5 and the four sides, not x = 0
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    if (m.node_owner(n) == GeomRef::surface(4)) { EXPECT_NEAR(m.position(n).x, 0.0, 1e-12); }
  }
  std::size_t on_x0 = 0;  // boundary quads on x = 0
  for (const HexFace& f : m.boundary_faces()) {
    bool all = true;
    for (NodeId n : m.face_nodes(f.hex, f.face)) all = all && std::abs(m.position(n).x) < 1e-12;
    on_x0 += all;
  }
  // 16 before, plus one side face of each new hex along the patch's 4 edges (4 per edge)
  EXPECT_EQ(on_x0, 16u + 4u * 4u);
  EXPECT_GT(min_sj(m), 0.2);
  EXPECT_TRUE(check_valid(m).empty());
}

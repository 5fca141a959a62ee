#include "hexloom/primal/knife.hpp"

#include <gtest/gtest.h>

#include "fixtures/structured.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
NodeId node_at(const HexMesh& m, const Vec3& p) {
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (distance(m.position(n), p) < 1e-12) return n;
  return {};
}
// A 3x3x3 grid of [0,3]^3 in which the two diagonal nodes (2,1,2) and (1,2,2) are one node: the centre hex
// (1,1,1) and the one above it become knives whose collapsed faces are glued together.
struct KnifeCase {
  HexMesh mesh;
  std::vector<DegenerateHex> knives;
};
KnifeCase two_knives() {
  HexMesh g = fixtures::structured_grid(3, 3, 3, {3, 3, 3});
  NodeId keep = node_at(g, {2, 1, 2}), gone = node_at(g, {1, 2, 2});
  std::vector<std::array<NodeId, 8>> raw;
  for (const Hex& h : g.hexes()) {
    Hex e = h;
    for (NodeId& n : e)
      if (n == gone) n = keep;
    raw.push_back(e);
  }
  KnifeCase c;
  for (NodeId n : id_range<NodeId>(g.num_nodes())) c.mesh.add_node(g.position(n), g.node_owner(n));
  c.mesh.set_position(keep, {1.5, 1.5, 2});  // the shared node sits between the two it replaces
  c.knives = add_elements(c.mesh, raw, GeomRef::volume(1));
  return c;
}
}  // namespace

TEST(Knife, ShapeOfAKnifeAndOfOtherDegenerateElements) {
  DegenerateHex k{{NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4), NodeId(5), NodeId(6), NodeId(5)}, {}};
  auto s = knife_shape(k);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->collapsed_face, 5);  // +z: slots 5 and 7 are diagonal on {4,5,6,7}
  EXPECT_EQ(s->base_face, 4);
  EXPECT_EQ(s->merged[0], 5);
  EXPECT_EQ(s->merged[1], 7);
  DegenerateHex edge{{NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4), NodeId(4), NodeId(6), NodeId(7)}, {}};
  EXPECT_FALSE(knife_shape(edge)) << "an edge collapse is not a knife";
  DegenerateHex body{{NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4), NodeId(5), NodeId(0), NodeId(7)}, {}};
  EXPECT_FALSE(knife_shape(body)) << "a body-diagonal collapse is not a knife";
}

TEST(Knife, AddElementsSeparatesDegenerateOnes) {
  KnifeCase c = two_knives();
  EXPECT_EQ(c.knives.size(), 2u);
  EXPECT_EQ(c.mesh.num_hexes(), 25u);
  for (const auto& k : c.knives) EXPECT_TRUE(knife_shape(k));
}

TEST(Knife, CollapseResolvesBothKnivesToAValidAllHexMesh) {
  KnifeCase c = two_knives();
  std::vector<NodeId> map;
  auto r = resolve_knives(c.mesh, c.knives, {}, &map);
  EXPECT_EQ(r.knives, 2u);
  EXPECT_EQ(r.collapsed, 2u) << r.to_string();
  EXPECT_EQ(r.unresolved, 0u);
  EXPECT_EQ(r.removed_hexes, 1u);  // the hex below the lower knife
  EXPECT_EQ(r.removed_boundary_quads, 2u);
  EXPECT_TRUE(c.knives.empty());
  EXPECT_EQ(c.mesh.num_hexes(), 24u);
  EXPECT_EQ(c.mesh.num_nodes(), 64u - 4u);  // the column's diagonal merged on its 4 levels
  EXPECT_EQ(map.size(), 64u);
  EXPECT_TRUE(check_valid(c.mesh).empty());
  auto q = hex_quality(c.mesh, quality::Metric::ScaledJacobian);
  EXPECT_EQ(q.negative_jacobian, 0u);
  EXPECT_GT(q.min, 0.0);
  smooth_shape(c.mesh);
  EXPECT_GT(hex_quality(c.mesh, quality::Metric::ScaledJacobian).min, 0.3);
  EXPECT_TRUE(check_valid(c.mesh).empty());
}

TEST(Knife, NonKnifeDegenerateElementIsReportedAndKept) {
  HexMesh m = fixtures::structured_grid(1, 1, 1);
  std::vector<DegenerateHex> d{
      {{NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4), NodeId(4), NodeId(6), NodeId(7)}, {}}};
  auto r = resolve_knives(m, d, {});
  EXPECT_EQ(r.other_degenerate, 1u);
  EXPECT_EQ(r.knives, 0u);
  EXPECT_EQ(d.size(), 1u);
  EXPECT_EQ(m.num_hexes(), 1u);
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_GT(count_inverted(m).min_sj, 0.0);
}

TEST(Knife, KnivesBasedOnTheSameFaceCancel) {
  // 3x3x4 grid of [0,3]^2 x [0,4]; merging the diagonal (2,1)-(1,2) of the centre column at z = 1 and z = 3
  // makes four knives: (1,1,0) and (1,1,1) around z = 1, (1,1,2) and (1,1,3) around z = 3. The middle two
  // are based on the same face z = 2 and cancel; the outer two collapse to the boundary.
  HexMesh g = fixtures::structured_grid(3, 3, 4, {3, 3, 4});
  std::vector<std::pair<NodeId, NodeId>> merge;
  for (double z : {1.0, 3.0}) merge.emplace_back(node_at(g, {2, 1, z}), node_at(g, {1, 2, z}));
  std::vector<std::array<NodeId, 8>> raw;
  for (const Hex& h : g.hexes()) {
    Hex e = h;
    for (NodeId& n : e)
      for (auto& [keep, gone] : merge)
        if (n == gone) n = keep;
    raw.push_back(e);
  }
  HexMesh m;
  for (NodeId n : id_range<NodeId>(g.num_nodes())) m.add_node(g.position(n), g.node_owner(n));
  for (auto& [keep, gone] : merge) m.set_position(keep, {1.5, 1.5, m.position(keep).z});
  auto knives = add_elements(m, raw, GeomRef::volume(1));
  ASSERT_EQ(knives.size(), 4u);
  auto r = resolve_knives(m, knives);
  EXPECT_EQ(r.knives, 4u) << r.to_string();
  EXPECT_EQ(r.cancelled, 2u) << r.to_string();
  EXPECT_EQ(r.collapsed, 2u) << r.to_string();
  EXPECT_EQ(r.unresolved, 0u);
  EXPECT_TRUE(knives.empty());
  EXPECT_EQ(m.num_hexes(), 36u - 4u);
  EXPECT_EQ(m.num_nodes(), 80u - 5u);
  EXPECT_TRUE(check_valid(m).empty());
  smooth_shape(m);
  EXPECT_GT(hex_quality(m, quality::Metric::ScaledJacobian).min, 0.3);
  EXPECT_TRUE(check_valid(m).empty());
}

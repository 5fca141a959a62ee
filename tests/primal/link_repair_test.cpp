// Node-link defects (connectivity no placement can make valid) and their repair by local pillows, on
// hand-built meshes and on frozen weave output (tests/primal/data, written by bench/primal/weave_dump.cpp).
#include "hexloom/primal/link_repair.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fixtures/structured.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/validity.hpp"
#include "weave_case.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {

std::string data(const char* name) { return std::string(HEXLOOM_SOURCE_DIR) + "/tests/primal/data/" + name; }

/// Sorted node sets of the boundary quads (to check a repair leaves the surface mesh alone).
std::vector<std::array<std::uint32_t, 4>> surface_keys(const HexMesh& m) {
  std::vector<std::array<std::uint32_t, 4>> k;
  for (const HexFace& f : m.boundary_faces()) {
    Quad q = m.face_nodes(f.hex, f.face);
    std::array<std::uint32_t, 4> a{q[0].v, q[1].v, q[2].v, q[3].v};
    std::sort(a.begin(), a.end());
    k.push_back(a);
  }
  std::sort(k.begin(), k.end());
  return k;
}

/// Two 2x2x1 blocks side by side whose central vertical edges are one edge (the second block's two centre
/// nodes replaced by the first's): that edge is two edges merged, its hexes form two separate cycles.
HexMesh merged_edge_blocks() {
  HexMesh a = fixtures::structured_block(2, 2, 1);
  HexMesh m = a;
  const std::uint32_t n0 = static_cast<std::uint32_t>(m.num_nodes());
  const std::uint32_t c0 = 4, c1 = 4 + 9;  // centre nodes (1,1,0) and (1,1,1) of a 3x3x2 node grid
  std::vector<NodeId> map(a.num_nodes());
  for (NodeId n : id_range<NodeId>(a.num_nodes())) {
    if (n.v == c0 || n.v == c1) {
      map[n.idx()] = n;
      continue;
    }
    map[n.idx()] = m.add_node(a.position(n) + Vec3{5, 0, 0});
  }
  for (const Hex& h : a.hexes()) {
    Hex g;
    for (int i = 0; i < 8; ++i) g[i] = map[h[i].idx()];
    m.add_hex(g);
  }
  EXPECT_EQ(m.num_nodes(), n0 + a.num_nodes() - 2);
  return m;
}

}  // namespace

TEST(LinkRepair, EmbeddedMeshesHaveNoDefects) {
  EXPECT_TRUE(find_link_defects(fixtures::structured_grid(4, 3, 2)).empty());
  auto cyl = weave_case::read(data("cylinder_1_weave.txt"));  // a weave result that meshes validly
  const LinkReport r = find_link_defects(cyl.mesh);
  EXPECT_TRUE(r.empty()) << r.to_string();
  HexMesh before = cyl.mesh;
  auto rep = repair_link_defects(cyl.mesh);
  EXPECT_EQ(rep.pillows, 0u);
  EXPECT_EQ(cyl.mesh.num_hexes(), before.num_hexes());
}

TEST(LinkRepair, MergedEdgeIsFoundAndPillowedApart) {
  HexMesh m = merged_edge_blocks();
  ASSERT_TRUE(check_valid(m).empty());
  const LinkReport r = find_link_defects(m);
  ASSERT_EQ(r.defects.size(), 2u) << r.to_string();  // both ends of the merged edge
  for (const LinkDefect& d : r.defects) {
    EXPECT_TRUE(d.node.v == 4 || d.node.v == 13) << d.node.v;
    EXPECT_EQ(d.pinched_vertices, 1u);
    EXPECT_EQ(d.hexes.size(), 8u);
  }
  const auto surface = surface_keys(m);
  const std::size_t nodes = m.num_nodes(), hexes = m.num_hexes();
  auto res = repair_link_defects(m);
  EXPECT_EQ(res.defects_before, 2u);
  EXPECT_EQ(res.defects_after, 0u);
  EXPECT_EQ(res.pillows, 1u);  // one fan of the merged edge
  EXPECT_TRUE(find_link_defects(m).empty()) << find_link_defects(m).to_string();
  EXPECT_EQ(m.num_hexes(), hexes + res.new_hexes);
  EXPECT_EQ(m.num_nodes(), nodes + res.new_nodes);
  EXPECT_EQ(surface_keys(m), surface);  // boundary quads untouched, old ids kept
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(LinkRepair, CornerDoubletsOfTheQuarterTorusWeaveInvertAHexWhateverThePositions) {
  // The weave of the quarter torus at size 0.75 (examples/shapes/quarter_torus.jou) around node 283:
  // hexes 145 and 159 (and four more pairs) have corners at 283 with the same three edges in opposite
  // orders, so their corner determinants are exact negatives of each other.
  auto c = weave_case::read(data("quarter_torus_0.75_weave.txt"));
  ASSERT_TRUE(check_valid(c.mesh).empty());  // face matching alone does not see it
  const LinkReport r = find_link_defects(c.mesh);
  auto it = std::find_if(r.defects.begin(), r.defects.end(), [](const LinkDefect& d) { return d.node.v == 283; });
  ASSERT_NE(it, r.defects.end()) << r.to_string();
  EXPECT_GE(it->corner_doublets, 4u);
  EXPECT_EQ(it->pinched_vertices, 1u);  // edge 283-161: two cycles of five hexes
  EXPECT_FALSE(r.improper_pairs.empty());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    HexMesh m = c.mesh;
    for (std::size_t i = c.k; i < m.num_nodes(); ++i) {
      const NodeId n(static_cast<std::uint32_t>(i));
      m.set_position(n, m.position(n) + Vec3{u(rng), u(rng), u(rng)});
    }
    EXPECT_GE(count_inverted(m).inverted, 1u) << "trial " << trial;
  }
  // and the placement says why
  HexMesh m = c.mesh;
  PlacementOptions po;
  po.repair_links = false;
  auto pr = place_interior_nodes(m, c.k, po);
  EXPECT_GT(pr.smoothing.inverted_after, 0u);
}

TEST(LinkRepair, LocalPillowsMakeEveryLinkOfTheQuarterTorusWeaveManifold) {
  auto c = weave_case::read(data("quarter_torus_0.75_weave.txt"));
  HexMesh& m = c.mesh;
  const auto surface = surface_keys(m);
  std::vector<Vec3> bpos;
  for (std::size_t i = 0; i < c.k; ++i) bpos.push_back(m.position(NodeId(static_cast<std::uint32_t>(i))));
  const LinkReport before = find_link_defects(m);
  EXPECT_EQ(before.defects.size(), 3u) << before.to_string();  // nodes 161, 162, 283
  auto res = repair_link_defects(m);
  EXPECT_GT(res.pillows, 0u);
  EXPECT_LT(res.defects_after, res.defects_before);
  const LinkReport after = find_link_defects(m);
  EXPECT_TRUE(after.defects.empty()) << after.to_string();
  // Not repaired (the documented limit): hexes of the weave's last layer that share a face and one more node.
  EXPECT_FALSE(after.improper_pairs.empty());
  EXPECT_EQ(surface_keys(m), surface);
  for (std::size_t i = 0; i < c.k; ++i)
    EXPECT_EQ(norm(m.position(NodeId(static_cast<std::uint32_t>(i))) - bpos[i]), 0.0);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(LinkRepair, WovenCylinderGoesThroughThePipelineValid) {
  // The journal's weave pipeline (placement with link repair, then auto pillow) on a frozen weave result.
  auto c = weave_case::read(data("cylinder_1_weave.txt"));
  auto pr = place_interior_nodes(c.mesh, c.k);
  EXPECT_EQ(pr.links.defects_before, 0u);
  auto pl = auto_pillow(c.mesh);
  EXPECT_TRUE(pl.status.is_ok()) << pl.status.message;
  EXPECT_EQ(count_inverted(c.mesh).inverted, 0u);
  EXPECT_GT(hex_quality(c.mesh, quality::Metric::ScaledJacobian).min, 0.3);
  EXPECT_EQ(check_jacobians(c.mesh).valid, c.mesh.num_hexes());
  EXPECT_TRUE(check_valid(c.mesh).empty());
}

#include <gtest/gtest.h>

#include <set>

#include "fixtures/structured.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/numbering.hpp"

using namespace hexloom;

TEST(Numbering, FacesAreOutwardOnTheUnitCube) {
  for (int f = 0; f < 6; ++f) {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) {
      auto q = hexdesc::node_param[hexdesc::face_nodes[f][k]];
      p[k] = {double(q[0]), double(q[1]), double(q[2])};
    }
    Vec3 n = cross(p[1] - p[0], p[3] - p[0]);
    Vec3 c = (p[0] + p[1] + p[2] + p[3]) * 0.25 - Vec3{0.5, 0.5, 0.5};
    EXPECT_GT(dot(n, c), 0) << "face " << f;
    // the face is normal to its axis
    EXPECT_NE(c[hexdesc::face_axis[f]], 0.0);
    EXPECT_EQ(hexdesc::opposite_face[hexdesc::opposite_face[f]], f);
  }
}

TEST(Numbering, ExodusSidesMatchTheManual) {
  // Exodus II HEX8 sides (1-based nodes): 1:1265 2:2376 3:3487 4:1584 5:1432 6:5678
  const int exo[6][4] = {{1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {1, 5, 8, 4}, {1, 4, 3, 2}, {5, 6, 7, 8}};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(hexdesc::face_nodes[f][k] + 1, exo[f][k]);
}

TEST(Numbering, EdgesAreParallelToTheirAxis) {
  for (int e = 0; e < 12; ++e) {
    auto a = hexdesc::node_param[hexdesc::edge_nodes[e][0]], b = hexdesc::node_param[hexdesc::edge_nodes[e][1]];
    int axis = e / 4;
    for (int d = 0; d < 3; ++d) EXPECT_EQ(b[d] - a[d], d == axis ? 1 : 0);
  }
}

TEST(HexMesh, StructuredBlockIsValidWithClosedBoundary) {
  HexMesh m = fixtures::structured_block(2, 3, 4);
  EXPECT_EQ(m.num_hexes(), 24u);
  EXPECT_TRUE(check_valid(m).empty());
  QuadMesh b = boundary_quads(m);
  EXPECT_EQ(b.num_quads(), 2u * (6 + 12 + 8));
  EXPECT_TRUE(check_valid(b, true).empty());
  EXPECT_TRUE(check_valid(m, &b).empty());
}

TEST(HexMesh, CheckValidReportsDoubledFaceAndOrientation) {
  HexMesh m = fixtures::structured_block(1, 1, 1);
  Hex h = m.hex(HexId(0));
  m.add_hex(h);  // same hex twice: all six faces shared twice with the same orientation
  auto v = check_valid(m);
  EXPECT_FALSE(v.empty());
}

TEST(HexMesh, CheckValidReportsInvertedNeighbour) {
  HexMesh m = fixtures::structured_block(2, 1, 1);
  // rebuild the second hex mirrored (wrong orientation across the shared face)
  HexMesh bad;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) bad.add_node(m.position(n));
  bad.add_hex(m.hex(HexId(0)));
  Hex h = m.hex(HexId(1));
  std::swap(h[0], h[4]); std::swap(h[1], h[5]); std::swap(h[2], h[6]); std::swap(h[3], h[7]);
  bad.add_hex(h);
  EXPECT_FALSE(check_valid(bad).empty());
}

TEST(HexMesh, AddHexRejectsRepeatedNode) {
  HexMesh m = fixtures::structured_block(1, 1, 1);
  Hex h = m.hex(HexId(0));
  h[7] = h[0];
  EXPECT_THROW(m.add_hex(h), MeshError);
}

TEST(QuadMesh, AdjacencyOfAClosedCube) {
  HexMesh m = fixtures::structured_block(1, 1, 1);
  QuadMesh q = boundary_quads(m);
  EXPECT_EQ(q.num_quads(), 6u);
  EXPECT_EQ(q.num_edges(), 12u);
  EXPECT_TRUE(q.is_closed());
  for (NodeId n : id_range<NodeId>(q.num_nodes())) EXPECT_EQ(q.node_quads(n).size(), 3u);
  EXPECT_TRUE(q.find_edge(NodeId(0), NodeId(1)).valid());
  EXPECT_FALSE(q.find_edge(NodeId(0), NodeId(7)).valid());
}

TEST(QuadMesh, CheckValidFindsFlippedQuad) {
  HexMesh m = fixtures::structured_block(1, 1, 1);
  QuadMesh q = boundary_quads(m);
  QuadMesh bad;
  for (NodeId n : id_range<NodeId>(q.num_nodes())) bad.add_node(q.position(n));
  for (QuadId i : id_range<QuadId>(q.num_quads())) {
    Quad qq = q.quad(i);
    if (i.v == 0) std::swap(qq[1], qq[3]);
    bad.add_quad(qq);
  }
  EXPECT_FALSE(check_valid(bad, true).empty());
  EXPECT_TRUE(check_valid(q, true).empty());
}

TEST(ModelMesh, ExtractQuadsFlipsAndSharesNodes) {
  ModelMesh mm;
  NodeId a = mm.add_node({0, 0, 0}, GeomRef::vertex(1)), b = mm.add_node({1, 0, 0}, GeomRef::vertex(2)),
         c = mm.add_node({1, 1, 0}, GeomRef::vertex(3)), d = mm.add_node({0, 1, 0}, GeomRef::vertex(4));
  mm.surface_quads[1] = {{a, b, c, d}};
  std::vector<NodeId> l2g;
  QuadMesh q = mm.extract_quads({{1, true}}, l2g);
  ASSERT_EQ(q.num_quads(), 1u);
  EXPECT_EQ(l2g.size(), 4u);
  Quad f = q.quad(QuadId(0));
  EXPECT_EQ(l2g[f[1].idx()], d);  // reversed
  EXPECT_EQ(mm.nodes_of(GeomRef::surface(1)).size(), 4u);
  mm.delete_mesh(GeomRef::surface(1));
  EXPECT_FALSE(mm.is_meshed(GeomRef::surface(1)));
}

TEST(HexMesh, OwnershipIsRequiredWhenAsked) {
  HexMesh m = fixtures::structured_block(1, 1, 1);
  QuadMesh b = boundary_quads(m);
  EXPECT_TRUE(check_valid(m, &b).empty());
  EXPECT_FALSE(check_valid(m, &b, true).empty());  // no owners set
  HexMesh owned;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) owned.add_node(m.position(n));
  owned.add_hex(m.hex(HexId(0)), GeomRef::volume(1));
  QuadMesh ob;
  for (NodeId n : id_range<NodeId>(b.num_nodes())) ob.add_node(b.position(n));
  for (const Quad& q : b.quads()) ob.add_quad(q, GeomRef::surface(1));
  EXPECT_TRUE(check_valid(owned, &ob, true).empty());
}

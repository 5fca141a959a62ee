// Tet and triangle blocks in the Exodus model (io::assemble_exodus): TETRA4 and TRI3 by default, TETRA10 / TRI6 with
// their mid-edge nodes, side sets of tet faces, and the errors for mixed or wrong element types.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hexloom/core/error.hpp"
#include "hexloom/io/fe_model.hpp"
#include "hexloom/mesh/numbering.hpp"

using namespace hexloom;

namespace {

/// A unit brick (volume 1, surface 1 = +z) with its corners as nodes, cut into the six tets around the 0-6 diagonal,
/// and its +z surface as two triangles.
struct TetCube {
  geom::Model model;
  ModelMesh mesh;
  std::array<NodeId, 8> n;
  TetCube() {
    model.brick(1, 1, 1);
    for (int c = 0; c < 8; ++c) {
      const auto& p = hexdesc::node_param[static_cast<std::size_t>(c)];
      n[static_cast<std::size_t>(c)] = mesh.add_node({p[0] - 0.5, p[1] - 0.5, p[2] - 0.5}, GeomRef::volume(1));
    }
    const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
    for (const auto& t : tets) {
      Tet g{n[t[0]], n[t[1]], n[t[2]], n[t[3]]};
      const Vec3 a = mesh.position(g[0]);
      if (dot(cross(mesh.position(g[1]) - a, mesh.position(g[2]) - a), mesh.position(g[3]) - a) < 0) std::swap(g[1], g[2]);
      mesh.volume_tets[1].push_back(g);
    }
    mesh.surface_tris[1] = {Tri{n[4], n[5], n[6]}, Tri{n[4], n[6], n[7]}};
  }
};

TEST(SimplexBlocks, TetsAreTetra4AndTheirSideSetFacesPointOut) {
  TetCube c;
  io::FeModel fe;
  fe.side_sets[3] = {3, "top", {GeomRef::surface(1)}};
  const io::ExodusModel ex = io::assemble_exodus(c.mesh, c.model, fe, 3, "t");
  ASSERT_EQ(ex.blocks.size(), 1u);  // the default block of volume 1
  EXPECT_EQ(ex.blocks[0].id, 1);
  EXPECT_EQ(ex.blocks[0].elem_type, "TETRA4");
  EXPECT_EQ(ex.blocks[0].num_elems(), 6u);
  EXPECT_EQ(ex.coords.size(), 8u);
  ASSERT_EQ(ex.side_sets.size(), 1u);
  ASSERT_EQ(ex.side_sets[0].elems.size(), 2u);
  static constexpr int kSides[4][3] = {{0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 2, 1}};
  for (std::size_t i = 0; i < 2; ++i) {
    const std::int64_t* t = &ex.blocks[0].conn[4 * static_cast<std::size_t>(ex.side_sets[0].elems[i] - 1)];
    const int* s = kSides[ex.side_sets[0].sides[i] - 1];
    const Vec3 a = ex.coords[static_cast<std::size_t>(t[s[0]] - 1)], b = ex.coords[static_cast<std::size_t>(t[s[1]] - 1)],
               d = ex.coords[static_cast<std::size_t>(t[s[2]] - 1)];
    EXPECT_NEAR(a.z, 0.5, 1e-15);
    EXPECT_NEAR(b.z, 0.5, 1e-15);
    EXPECT_NEAR(d.z, 0.5, 1e-15);
    EXPECT_GT(cross(b - a, d - a).z, 0);
  }
}

TEST(SimplexBlocks, Tetra10AndTri6HaveTheirMidEdgeNodesOnce) {
  TetCube c;
  io::FeModel fe;
  fe.blocks[1] = {1, "", "tetra10", {GeomRef::volume(1)}};
  io::ExodusModel ex = io::assemble_exodus(c.mesh, c.model, fe, 3, "t");
  ASSERT_EQ(ex.blocks.size(), 1u);
  EXPECT_EQ(ex.blocks[0].elem_type, "TETRA10");
  ASSERT_EQ(ex.blocks[0].nodes_per_elem, 10);
  EXPECT_EQ(ex.coords.size(), 8u + 19);  // the cube's 12 edges, 6 face diagonals and its diagonal 0-6
  static constexpr int kEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  for (std::size_t e = 0; e < 6; ++e) {
    const std::int64_t* t = &ex.blocks[0].conn[10 * e];
    for (int k = 0; k < 6; ++k) {
      const Vec3 mid = (ex.coords[static_cast<std::size_t>(t[kEdges[k][0]] - 1)] + ex.coords[static_cast<std::size_t>(t[kEdges[k][1]] - 1)]) / 2;
      EXPECT_NEAR(distance(ex.coords[static_cast<std::size_t>(t[4 + k] - 1)], mid), 0, 1e-12);
    }
  }
  io::FeModel f2;
  f2.blocks[2] = {2, "", "tri6", {GeomRef::surface(1)}};
  ex = io::assemble_exodus(c.mesh, c.model, f2, 3, "t");
  EXPECT_EQ(ex.blocks[0].elem_type, "TRI6");
  EXPECT_EQ(ex.blocks[0].num_elems(), 2u);
  EXPECT_EQ(ex.coords.size(), 4u + 5);
  io::FeModel f3;
  f3.blocks[2] = {2, "", "", {GeomRef::surface(1)}};
  EXPECT_EQ(io::assemble_exodus(c.mesh, c.model, f3, 3, "t").blocks[0].elem_type, "TRI3");
}

TEST(SimplexBlocks, WrongTypesAndMixedBlocksAreClearErrors) {
  TetCube c;
  io::FeModel fe;
  fe.blocks[1] = {1, "", "hex8", {GeomRef::volume(1)}};
  try {
    io::assemble_exodus(c.mesh, c.model, fe, 3, "t");
    ADD_FAILURE() << "HEX8 accepted for tets";
  } catch (const ExodusError& e) {
    EXPECT_NE(std::string(e.what()).find("block 1: element type hex8 is not supported for volumes meshed with tets (use "
                                         "TETRA4, TETRA10)"),
              std::string::npos)
        << e.what();
  }
  // a hex volume and a tet volume in one block
  c.model.brick(1, 1, 1);
  c.mesh.volume_hexes[2] = {Hex{c.n[0], c.n[1], c.n[2], c.n[3], c.n[4], c.n[5], c.n[6], c.n[7]}};
  io::FeModel mixed;
  mixed.blocks[1] = {1, "", "", {GeomRef::volume(1), GeomRef::volume(2)}};
  try {
    io::assemble_exodus(c.mesh, c.model, mixed, 3, "t");
    ADD_FAILURE() << "a block of hexes and tets";
  } catch (const ExodusError& e) {
    EXPECT_NE(std::string(e.what()).find("have different element kinds (tets and hexes)"), std::string::npos) << e.what();
  }
}

}  // namespace

// Changes to a finished mesh (volmesh/mesh_edit.hpp): uniform refinement of hex and quad meshes (counts, volume,
// nodes on the geometry, refusals that leave the mesh as it was), node moves (refused when an element would invert),
// and the skin of volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hexloom/core/error.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/volmesh/mesh_edit.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "hexloom/volmesh/model_hexes.hpp"

using namespace hexloom;
using volmesh::VolumeScheme;

namespace {

struct Case {
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  void mesh_volume(int v, VolumeScheme s = VolumeScheme::Auto) {
    volmesh::VolumeRequest rq{v, s};
    volmesh::Options o;
    volmesh::mesh_volumes(model, mesh, specs, {rq}, o).rethrow_if_failed();
  }
  HexMesh hexes(int v) {
    std::vector<NodeId> l2g;
    return volmesh::volume_hex_mesh(mesh, v, l2g);
  }
};

/// Volume of a hex mesh by the divergence theorem over its boundary quads (each split about its centre).
double volume_of(const HexMesh& m) {
  double v = 0;
  for (const HexFace& f : m.boundary_faces()) {
    const Quad q = m.face_nodes(f.hex, f.face);
    Vec3 c{};
    for (NodeId n : q) c += m.position(n) / 4;
    for (int k = 0; k < 4; ++k)
      v += dot(c, cross(m.position(q[static_cast<std::size_t>(k)]), m.position(q[static_cast<std::size_t>((k + 1) % 4)]))) / 6;
  }
  return v;
}

TEST(Refine, NumsplitOneSplitsEveryHexInEightAndKeepsTheVolume) {
  Case s;
  const int v = s.model.brick(2, 1, 1);
  s.specs.volumes[v].size = 0.5;
  s.mesh_volume(v);
  ASSERT_EQ(s.mesh.volume_hexes.at(v).size(), 16u);
  const volmesh::RefineReport r = volmesh::refine(s.model, s.mesh, {v}, {}, 1);
  EXPECT_EQ(r.split, 2);
  EXPECT_EQ(r.hexes_before, 16u);
  EXPECT_EQ(r.hexes_after, 128u);
  EXPECT_EQ(r.quads_before, 40u);
  EXPECT_EQ(r.quads_after, 160u);
  const HexMesh m = s.hexes(v);
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_EQ(m.num_nodes(), 9u * 5 * 5);
  EXPECT_NEAR(volume_of(m), 2.0, 1e-12);
  EXPECT_NEAR(r.min_scaled_jacobian, 1.0, 1e-12);
  // curves are split too: 4 x 2 intervals on the x curves
  for (int c : s.model.volume_curves(v)) EXPECT_EQ(s.mesh.curve_nodes.at(c).size() % 2, 1u);
  // the boundary is exactly the refined surface meshes
  std::vector<NodeId> l2g;
  const QuadMesh qm = surfmesh::volume_boundary_quads(s.model, s.mesh, v, l2g);
  EXPECT_TRUE(check_valid(qm, true).empty());
  EXPECT_EQ(qm.num_quads(), 160u);
}

TEST(Refine, NumsplitTwoOnACurvedVolumePutsTheNewNodesOnTheSphere) {
  Case s;
  geom::SphereOptions o;
  o.x = o.y = o.z = 1;
  const int v = s.model.sphere(1.0, o);
  s.specs.volumes[v].intervals = 4;
  s.mesh_volume(v, VolumeScheme::Tetprimitive);
  const double before = volume_of(s.hexes(v));
  const volmesh::RefineReport r = volmesh::refine(s.model, s.mesh, {v}, {}, 2);
  EXPECT_EQ(r.hexes_after, 32u * 27);
  const HexMesh m = s.hexes(v);
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_EQ(primal::count_inverted(m).inverted, 0u);
  for (int f : s.model.volume_surfaces(v)) {
    if (s.model.surface_kind(f) != geom::SurfaceKind::Sphere) continue;
    for (NodeId n : s.mesh.nodes_of(GeomRef::surface(f))) EXPECT_NEAR(norm(s.mesh.position(n)), 1.0, 1e-7);
  }
  // closer to pi/6 than before: the new surface nodes are on the sphere (measured with hexcheck.py: 0.4897 -> 0.5197 against 0.5236)
  const double after = volume_of(m);
  EXPECT_GT(after, before);
  EXPECT_LT(after, std::numbers::pi / 6);
}

TEST(Refine, SurfacesAloneAndTheirCurves) {
  Case s;
  s.model.brick(1, 1, 1);
  s.specs.surfaces[1].intervals = 2;
  surfmesh::mesh_surfaces(s.model, s.mesh, s.specs, {1});
  const volmesh::RefineReport r = volmesh::refine(s.model, s.mesh, {}, {1}, 2);
  EXPECT_EQ(r.quads_after, 4u * 9);
  EXPECT_EQ(r.curves, 4u);
  for (int c : s.model.surface_curves(1)) EXPECT_EQ(s.mesh.curve_nodes.at(c).size(), 7u);
  std::vector<NodeId> l2g;
  const QuadMesh qm = s.mesh.extract_quads({{1, false}}, l2g);
  EXPECT_TRUE(check_valid(qm).empty());
  EXPECT_EQ(qm.num_nodes(), 49u);
}

TEST(Refine, UnrefinedNeighboursTetsAndBadCountsAreRefused) {
  Case s;
  const int a = s.model.brick(1, 1, 1), b = s.model.brick(1, 1, 1);
  s.model.move({b}, {1, 0, 0});
  ASSERT_GT(s.model.merge_all(), 0);
  s.specs.default_size = 0.5;
  s.mesh_volume(a);
  s.mesh_volume(b);
  const std::size_t nodes = s.mesh.num_nodes();
  const std::vector<Hex> hexes = s.mesh.volume_hexes.at(a);
  try {
    volmesh::refine(s.model, s.mesh, {a}, {}, 1);
    ADD_FAILURE() << "refined next to an unrefined neighbour";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("bounds meshed volume 2, which is not refined"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.mesh.num_nodes(), nodes);  // nothing changed
  EXPECT_EQ(s.mesh.volume_hexes.at(a), hexes);
  // both together conform
  const volmesh::RefineReport r = volmesh::refine(s.model, s.mesh, {a, b}, {}, 1);
  EXPECT_EQ(r.hexes_after, 2u * 8 * 8);
  std::vector<NodeId> l2g;
  EXPECT_TRUE(check_valid(volmesh::volumes_hex_mesh(s.mesh, {a, b}, l2g)).empty());
  EXPECT_THROW(volmesh::refine(s.model, s.mesh, {a}, {}, 0), MeshError);
  Case t;
  const int v = t.model.brick(1, 1, 1);
  t.mesh_volume(v, VolumeScheme::Tetmesh);
  try {
    volmesh::refine(t.model, t.mesh, {v}, {}, 1);
    ADD_FAILURE() << "refined tets";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("it is meshed with tets"), std::string::npos) << e.what();
  }
}

TEST(MoveNodes, MovesAndRefusesAnInversion) {
  Case s;
  const int v = s.model.brick(1, 1, 1);
  s.specs.volumes[v].intervals = 2;
  s.mesh_volume(v);
  // the centre node of the 2x2x2 block
  NodeId centre;
  for (NodeId n : s.mesh.nodes_of(GeomRef::volume(v)))
    if (norm(s.mesh.position(n)) < 1e-12) centre = n;
  ASSERT_TRUE(centre.valid());
  volmesh::move_nodes(s.mesh, {centre}, {0.1, 0, 0});
  EXPECT_NEAR(s.mesh.position(centre).x, 0.1, 1e-15);
  EXPECT_EQ(primal::count_inverted(s.hexes(v)).inverted, 0u);
  try {
    volmesh::move_nodes(s.mesh, {centre}, {2, 0, 0});
    ADD_FAILURE() << "moved into an inversion";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("would be inverted"), std::string::npos) << e.what();
  }
  EXPECT_NEAR(s.mesh.position(centre).x, 0.1, 1e-15);  // restored
  EXPECT_THROW(volmesh::move_nodes(s.mesh, {NodeId(100000)}, {1, 0, 0}), MeshError);
}

TEST(Skin, IsTheBoundaryOfTheVolumesTakenTogether) {
  Case s;
  const int a = s.model.brick(1, 1, 1), b = s.model.brick(1, 1, 1);
  s.model.move({b}, {1, 0, 0});
  ASSERT_GT(s.model.merge_all(), 0);
  s.specs.volumes[a].intervals = s.specs.volumes[b].intervals = 2;
  s.mesh_volume(a);
  s.mesh_volume(b, VolumeScheme::Tetmesh);
  const volmesh::Skin one = volmesh::skin(s.mesh, {a});
  EXPECT_EQ(one.quads.size(), 24u);
  EXPECT_TRUE(one.tris.empty());
  // the tet volume's skin: its 40 outer triangles, and the shared face's 4 quads (the tets split each in two: two
  // tris that make up a quad of the surface are that quad)
  const volmesh::Skin two = volmesh::skin(s.mesh, {b});
  EXPECT_EQ(two.tris.size(), 5u * 8);
  EXPECT_EQ(two.quads.size(), 4u);
  // together: the hexes' outer 20 quads and the tets' outer 40 triangles; the shared face is inside
  const volmesh::Skin both = volmesh::skin(s.mesh, {a, b});
  EXPECT_EQ(both.quads.size(), 20u);
  EXPECT_EQ(both.tris.size(), 40u);
  for (const Quad& q : both.quads) {
    double x = 0;
    for (NodeId n : q) x += s.mesh.position(n).x;
    EXPECT_GT(std::abs(x / 4 - 0.5), 1e-9) << "a quad of the shared face x = 0.5 is in the skin of both volumes";
  }
  EXPECT_THROW(volmesh::skin(s.mesh, {99}), MeshError);
}

}  // namespace

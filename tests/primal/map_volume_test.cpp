// Mapped volumes: the transfinite fill, and pillowing when the box's edges lie on one smooth surface.
#include <gtest/gtest.h>

#include "curved_shapes.hpp"
#include "hexloom/primal/map_volume.hpp"
#include "hexloom/primal/projector.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/validity.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
// The closed surface (nodes 0..k-1 and the boundary faces) of a boundary-first shape mesh.
QuadMesh surface_of(const shapes::ShapeMesh& s) {
  QuadMesh q;
  for (std::size_t i = 0; i < s.k; ++i) q.add_node(s.mesh.position(NodeId(i)), s.mesh.node_owner(NodeId(i)));
  for (const HexFace& f : s.mesh.boundary_faces()) q.add_quad(s.mesh.face_nodes(f.hex, f.face));
  return q;
}
}  // namespace

TEST(MapVolume, CubedSphereIsPillowedAtItsBoxEdges) {
  auto s = shapes::sphere(8);
  QuadMesh surface = surface_of(s);
  MapOptions no_pillow;
  no_pillow.pillow_doublets = false;
  MapResult plain = map_volume(surface, no_pillow);
  EXPECT_EQ(plain.hexes.num_hexes(), 512u);
  EXPECT_LT(plain.fill_min_sj, 0.1) << "the 8 corner hexes have three faces on the sphere";
  MapResult r = map_volume(surface);
  EXPECT_EQ(r.a, 8);
  EXPECT_EQ(r.doublet_hexes, 12u * 6u + 8u);
  EXPECT_EQ(find_doublets(plain.hexes).flat_boundary_hexes.size(), r.doublet_hexes);
  EXPECT_GT(r.pillow_hexes, 0u);
  EXPECT_EQ(r.hexes.num_hexes(), 512u + r.pillow_hexes);
  auto q = hex_quality(r.hexes, quality::Metric::ScaledJacobian);
  EXPECT_GT(q.min, 0.5);
  EXPECT_GT(q.average, 0.85);
  EXPECT_EQ(q.negative_jacobian, 0u);
  EXPECT_TRUE(find_doublets(r.hexes).empty());
  EXPECT_EQ(check_jacobians(r.hexes).invalid, 0u);
  EXPECT_TRUE(check_valid(r.hexes, &surface).empty()) << "the surface mesh is kept";
}

// map_volume finds the doublets of its grid from the grid's structure: the same hexes as find_doublets, here a
// 4 x 3 x 2 box whose whole boundary is one smooth surface (every hex on two sides of the box is a doublet).
TEST(MapVolume, GridDoubletsAreTheOnesFindDoubletsReports) {
  auto s = shapes::mapped_box(4, 3, 2, [](const Vec3& u) { return Vec3{2 * u.x, u.y, 0.5 * u.z}; });
  for (std::size_t i = 0; i < s.k; ++i) s.mesh.set_node_owner(NodeId(i), GeomRef::surface(1));
  QuadMesh surface = surface_of(s);
  MapOptions no_pillow;
  no_pillow.pillow_doublets = false;
  const MapResult plain = map_volume(surface, no_pillow);
  const DoubletReport d = find_doublets(plain.hexes);
  EXPECT_EQ(d.flat_boundary_hexes.size(), 24u - 4u);  // all but the 2 x 1 cells inside each of the 2 layers
  EXPECT_TRUE(d.face_pairs.empty());
  const MapResult r = map_volume(surface);
  EXPECT_EQ(r.doublet_hexes, d.flat_boundary_hexes.size());
  EXPECT_TRUE(check_valid(r.hexes, &surface).empty());
}

TEST(MapVolume, BrickIsNotPillowed) {
  // the box edges of a brick are on curves: no doublets, an exact lattice
  auto s = shapes::mapped_box(4, 3, 2, [](const Vec3& u) { return Vec3{2 * u.x, u.y, 0.5 * u.z}; });
  for (std::size_t i = 0; i < s.k; ++i) {
    Vec3 p = s.mesh.position(NodeId(i));
    int planes = (std::abs(std::abs(p.x) - 2) < 1e-12) + (std::abs(std::abs(p.y) - 1) < 1e-12) +
                 (std::abs(std::abs(p.z) - 0.5) < 1e-12);
    s.mesh.set_node_owner(NodeId(i), planes == 1 ? GeomRef::surface(1) : planes == 2 ? GeomRef::curve(1) : GeomRef::vertex(1));
  }
  QuadMesh surface = surface_of(s);
  MapResult r = map_volume(surface);
  EXPECT_EQ(r.doublet_hexes, 0u);
  EXPECT_EQ(r.pillow_hexes, 0u);
  EXPECT_EQ(r.hexes.num_hexes(), 24u);
  EXPECT_NEAR(count_inverted(r.hexes).min_sj, 1.0, 1e-12);
  EXPECT_TRUE(check_valid(r.hexes, &surface).empty());
}

// The pillow layer's smoothing can slide the surface nodes on the geometry (owners from the surface mesh).
TEST(MapVolume, PillowSmoothingCanSlideOnTheSphere) {
  geom::Model model;
  model.sphere(1.0);
  auto s = shapes::sphere(8);
  QuadMesh surface = surface_of(s);
  MapResult fixed = map_volume(surface);
  MapOptions o;
  o.pillow.smoothing.boundary.mode = BoundaryMode::Slide;
  o.pillow.smoothing.boundary.projector = geom_projector(model, surface);
  MapResult r = map_volume(surface, o);
  ASSERT_GT(r.pillow_hexes, 0u);
  const double q_fixed = count_inverted(fixed.hexes).min_sj, q = count_inverted(r.hexes).min_sj;
  EXPECT_GT(q, 0.5);
  EXPECT_GE(q, q_fixed - 0.02) << "sliding must not make the worst hex much worse";
  std::size_t moved = 0;
  for (NodeId n : id_range<NodeId>(surface.num_nodes())) {
    EXPECT_NEAR(norm(r.hexes.position(n)), 1.0, 1e-6) << "node " << n.v << " stays on the sphere";
    moved += distance(r.hexes.position(n), surface.position(n)) > 1e-9;
  }
  EXPECT_GT(moved, 0u) << "surface nodes slid";
  EXPECT_EQ(check_jacobians(r.hexes).invalid, 0u);
  EXPECT_TRUE(check_valid(r.hexes).empty());
}

#include "hexloom/primal/projector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "curved_shapes.hpp"
#include "fixtures/structured.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"

using namespace hexloom;
using namespace hexloom::primal;

// Smoothing with boundary nodes sliding on the OCCT faces of a brick (Model::brick: surface 1 is +z,
// 2 -z, 3 -y, 4 -x, 5 +y, 6 +x, matching the fixture's surface owners).
TEST(GeomProjector, SurfaceNodesSlideOnBrickFaces) {
  geom::Model model;
  model.brick(1, 1, 1);
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) m.set_position(n, m.position(n) - Vec3{0.5, 0.5, 0.5});
  // Distort the +z face inside its plane.
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    if (m.node_owner(n) == GeomRef::surface(1))
      m.set_position(n, {p.x + 0.12 * std::sin(M_PI * (p.x + 0.5)) * std::sin(M_PI * (p.y + 0.5)), p.y, p.z});
  }
  const double q0 = hex_quality(m, quality::Metric::ScaledJacobian).min;
  SmoothOptions o;
  o.boundary.mode = BoundaryMode::Slide;
  o.boundary.projector = geom_projector(model, m);
  // The fixture's curve ids are not OCCT's: keep curve and vertex nodes fixed here.
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (m.node_owner(n).dim == 0 || m.node_owner(n).dim == 1) o.boundary.fixed_nodes.push_back(n);
  HexMesh fixed = m;
  smooth_shape(fixed, SmoothOptions{});
  auto r = smooth_shape(m, o);
  EXPECT_TRUE(r.success);
  const double q = hex_quality(m, quality::Metric::ScaledJacobian).min;
  EXPECT_GT(q, q0);
  EXPECT_GT(q, hex_quality(fixed, quality::Metric::ScaledJacobian).min + 0.02);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    if (m.node_owner(n) == GeomRef::surface(1)) { EXPECT_NEAR(m.position(n).z, 0.5, 1e-9); }
  }
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(GeomProjector, VertexAndInteriorNodesAreNotProjected) {
  geom::Model model;
  model.brick(1, 1, 1);
  HexMesh m = fixtures::structured_grid(1, 1, 1);
  Projector p = geom_projector(model, m);
  EXPECT_FALSE(p(NodeId(0), {0, 0, 0}));  // a vertex node
  HexMesh g = fixtures::structured_grid(2, 2, 2);
  NodeId centre;
  for (NodeId n : id_range<NodeId>(g.num_nodes()))
    if (!g.node_owner(n).valid()) centre = n;
  Projector pg = geom_projector(model, g);
  EXPECT_FALSE(pg(centre, {0, 0, 0}));
  EXPECT_TRUE(check_valid(g).empty());
}

// Sliding on a curved surface: the pillowed cubed sphere of curved_shapes.hpp, boundary nodes sliding on the
// OCCT sphere (surface 1, the fixture's owner). The surface nodes stay on the sphere, no hex inverts, and the
// energy drops below the fixed-boundary optimum.
TEST(GeomProjector, SurfaceNodesSlideOnASphere) {
  geom::Model model;
  model.sphere(1.0);
  auto s = shapes::sphere(6);
  place_interior_nodes(s.mesh, s.k);
  ASSERT_TRUE(auto_pillow(s.mesh).status.is_ok());
  HexMesh& m = s.mesh;
  // distort the surface mesh within the sphere: rotate the nodes of the upper cap about z
  for (std::size_t i = 0; i < s.k; ++i) {
    Vec3 p = m.position(NodeId(i));
    if (p.z > 0.3) {
      const double a = 0.25 * (p.z - 0.3), c = std::cos(a), sn = std::sin(a);
      m.set_position(NodeId(i), {c * p.x - sn * p.y, sn * p.x + c * p.y, p.z});
    }
  }
  smooth_shape(m);  // the best the interior can do with the distorted surface fixed
  HexMesh fixed = m;
  const auto fixed_r = smooth_shape(fixed);
  SmoothOptions o;
  o.boundary.mode = BoundaryMode::Slide;
  o.boundary.projector = geom_projector(model, m);
  auto r = smooth_shape(m, o);
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.moved_nodes, 0u);
  EXPECT_LT(r.energy_after, fixed_r.energy_after * 0.99) << "sliding must find a lower energy";
  EXPECT_GT(count_inverted(m).min_sj, 0.3);
  for (std::size_t i = 0; i < s.k; ++i) EXPECT_NEAR(norm(m.position(NodeId(i))), 1.0, 1e-6) << "node " << i;
  EXPECT_TRUE(check_valid(m).empty());
}

// A node owned by a curve slides along it: the projector onto the z axis keeps one direction.
TEST(Slide, CurveNodesMoveAlongTheCurveOnly) {
  HexMesh m = fixtures::structured_grid(2, 2, 2);
  NodeId edge_mid;  // the middle node of the edge x = 0, y = 0
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    if (p.x == 0 && p.y == 0 && p.z == 0.5) edge_mid = n;
  }
  ASSERT_TRUE(edge_mid.valid());
  m.set_position(edge_mid, {0, 0, 0.8});  // off centre on its edge
  SmoothOptions o;
  o.boundary.mode = BoundaryMode::Slide;
  o.boundary.projector = [&](NodeId n, const Vec3& p) -> std::optional<Vec3> {
    if (n != edge_mid) return std::nullopt;  // everything else fixed
    return Vec3{0, 0, std::clamp(p.z, 0.0, 1.0)};
  };
  auto r = smooth_shape(m, o);
  EXPECT_TRUE(r.success);
  const Vec3 p = m.position(edge_mid);
  EXPECT_EQ(p.x, 0.0);
  EXPECT_EQ(p.y, 0.0);
  EXPECT_NEAR(p.z, 0.5, 0.05) << "back towards the middle of its edge";
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_GT(count_inverted(m).min_sj, 0.0);
}

#include "hexloom/primal/projector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/structured.hpp"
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

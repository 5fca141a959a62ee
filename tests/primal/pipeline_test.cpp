// The weave's primal pipeline (placement -> auto pillow) on weave-like connectivity of curved shapes.
#include <gtest/gtest.h>

#include "curved_shapes.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/validity.hpp"

using namespace hexloom;
using namespace hexloom::primal;

TEST(Pipeline, SpherePillowRemovesCubeEdgeDoublets) {
  auto s = shapes::sphere(6);
  auto pr = place_interior_nodes(s.mesh, s.k);
  EXPECT_TRUE(pr.smoothing.success);
  const double before = hex_quality(s.mesh, quality::Metric::ScaledJacobian).min;
  auto d = find_doublets(s.mesh);
  // every hex along the 12 cube edges has two faces on the one sphere: 12 x (6 - 2) + 8 corner hexes
  EXPECT_EQ(d.flat_boundary_hexes.size(), 12u * 4u + 8u);
  QuadMesh surface = boundary_quads(s.mesh);
  auto r = auto_pillow(s.mesh);
  EXPECT_TRUE(r.status.is_ok()) << r.status.message;
  EXPECT_TRUE(find_doublets(s.mesh).empty());
  auto q = hex_quality(s.mesh, quality::Metric::ScaledJacobian);
  EXPECT_GT(q.min, 0.5);
  EXPECT_GT(q.min, before + 0.3);
  EXPECT_GT(q.average, 0.85);
  EXPECT_EQ(q.negative_jacobian, 0u);
  auto v = check_jacobians(s.mesh);
  EXPECT_EQ(v.valid, s.mesh.num_hexes()) << "det J > 0 certified inside every hex";
  EXPECT_TRUE(check_valid(s.mesh, &surface).empty()) << "the surface mesh is unchanged";
}

TEST(Pipeline, QuarterTorusAndCylinderStayValid) {
  for (auto s : {shapes::quarter_torus(4, 8), shapes::cylinder(6, 6)}) {
    place_interior_nodes(s.mesh, s.k);
    auto r = auto_pillow(s.mesh);
    EXPECT_FALSE(r.status.failed()) << r.status.message;
    auto q = hex_quality(s.mesh, quality::Metric::ScaledJacobian);
    EXPECT_GT(q.min, 0.1);
    EXPECT_EQ(q.negative_jacobian, 0u);
    EXPECT_EQ(check_jacobians(s.mesh).invalid, 0u);
    EXPECT_TRUE(check_valid(s.mesh).empty());
  }
}

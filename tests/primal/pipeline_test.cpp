// The weave's primal pipeline (placement -> auto pillow) on weave-like connectivity of curved shapes.
#include <gtest/gtest.h>

#include <algorithm>

#include "curved_shapes.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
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

TEST(Pipeline, LocalAutoPillowTouchesOnlyTheDoubletRegion) {
  auto whole = shapes::sphere(6);
  place_interior_nodes(whole.mesh, whole.k);
  auto local = whole;
  auto d = find_doublets(local.mesh);
  ASSERT_FALSE(d.empty());
  QuadMesh surface = boundary_quads(local.mesh);
  const HexMesh before = local.mesh;
  const auto shrink = grow_hex_set(before, d.flat_boundary_hexes, 0);
  PillowOptions po;
  po.scope = PillowScope::Local;
  auto rl = auto_pillow(local.mesh, po);
  EXPECT_TRUE(rl.status.is_ok()) << rl.status.message;
  auto rw = auto_pillow(whole.mesh);
  ASSERT_TRUE(rw.status.is_ok()) << rw.status.message;
  // the shrink set is the 56 doublet hexes; the whole pillow copies every boundary node
  EXPECT_GT(rl.new_hexes, 0u);
  EXPECT_LT(rl.new_nodes, rw.new_nodes);
  EXPECT_TRUE(find_doublets(local.mesh).empty());
  // hexes outside the shrink set keep their nodes; hexes in it use the copies
  for (HexId h : id_range<HexId>(before.num_hexes())) {
    const bool in_s = std::binary_search(shrink.begin(), shrink.end(), h);
    EXPECT_EQ(local.mesh.hex(h) == before.hex(h), !in_s) << "hex " << h.v;
  }
  EXPECT_EQ(local.mesh.num_hexes(), before.num_hexes() + rl.new_hexes);
  auto q = hex_quality(local.mesh, quality::Metric::ScaledJacobian);
  EXPECT_GT(q.min, 0.2);
  EXPECT_EQ(q.negative_jacobian, 0u);
  EXPECT_EQ(check_jacobians(local.mesh).invalid, 0u);
  EXPECT_TRUE(check_valid(local.mesh, &surface).empty()) << "the surface mesh is unchanged";
}

TEST(Pipeline, LocalPillowShrinkSetIsTheDoubletHexes) {
  auto s = shapes::sphere(6);
  place_interior_nodes(s.mesh, s.k);
  auto d = find_doublets(s.mesh);
  auto set0 = grow_hex_set(s.mesh, d.flat_boundary_hexes, 0);
  EXPECT_EQ(set0.size(), d.flat_boundary_hexes.size());
  auto set1 = grow_hex_set(s.mesh, d.flat_boundary_hexes, 1);
  EXPECT_GT(set1.size(), set0.size());
  EXPECT_LT(set1.size(), s.mesh.num_hexes());
  for (HexId h : set0) EXPECT_TRUE(std::binary_search(set1.begin(), set1.end(), h));
  EXPECT_TRUE(check_valid(s.mesh).empty());
  EXPECT_GT(count_inverted(s.mesh).min_sj, 0.0);
}

#include "hexloom/primal/placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/primal/quality_report.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
std::size_t count_boundary(const HexMesh& m) {
  std::size_t k = 0;
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (m.node_owner(n).valid()) ++k;
  return k;
}
void scramble_interior(HexMesh& m, std::size_t k) {
  for (std::size_t i = k; i < m.num_nodes(); ++i) m.set_position(NodeId(i), {0.5, 0.5, 0.5});
}
// Spherified cube: boundary nodes of [-1,1]^3 blended towards the unit sphere.
void spherify_boundary(HexMesh& m, std::size_t k, double blend) {
  for (std::size_t i = 0; i < k; ++i) {
    Vec3 p = m.position(NodeId(i)) * 2.0 - Vec3{1, 1, 1};
    Vec3 s = normalized(p);
    m.set_position(NodeId(i), p * (1 - blend) + s * blend);
  }
}
Vec3 rot(const Vec3& p) {  // a fixed rotation, scale 3 and translation
  double a = 0.7, b = -1.1;
  Vec3 q{std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y, p.z};
  Vec3 r{q.x, std::cos(b) * q.y - std::sin(b) * q.z, std::sin(b) * q.y + std::cos(b) * q.z};
  return r * 3.0 + Vec3{10, -4, 2.5};
}
}  // namespace

TEST(Placement, MappedBrickIsReproducedExactly) {
  HexMesh ref = test::grid(4, 3, 5, 4, 3, 5, true);
  std::size_t k = count_boundary(ref);
  HexMesh m = ref;
  scramble_interior(m, k);
  auto r = place_interior_nodes(m, k);
  EXPECT_EQ(r.placed, m.num_nodes() - k);
  EXPECT_EQ(r.unreachable, 0u);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) EXPECT_LT(distance(m.position(n), ref.position(n)), 1e-8);
  EXPECT_NEAR(hex_quality(m, quality::Metric::ScaledJacobian).min, 1.0, 1e-8);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(Placement, LayersAreGraphDistances) {
  HexMesh m = test::grid(6, 6, 6, 1, 1, 1, true);
  auto layers = node_layers(m, count_boundary(m));
  int mx = 0;
  for (int l : layers) mx = std::max(mx, l);
  EXPECT_EQ(mx, 3);
}

TEST(Placement, CurvedBoundaryGivesValidMesh) {
  HexMesh m = test::grid(6, 6, 6, 1, 1, 1, true);
  std::size_t k = count_boundary(m);
  spherify_boundary(m, k, 0.8);
  scramble_interior(m, k);
  auto r = place_interior_nodes(m, k);
  EXPECT_TRUE(r.smoothing.success);
  auto s = hex_quality(m, quality::Metric::ScaledJacobian);
  EXPECT_GT(s.min, 0.3);
  EXPECT_EQ(s.negative_jacobian, 0u);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(Placement, FrameIndependentAndReproducible) {
  HexMesh a = test::grid(5, 4, 4, 1, 1, 1, true);
  std::size_t k = count_boundary(a);
  spherify_boundary(a, k, 0.5);
  scramble_interior(a, k);
  HexMesh b = a;
  for (std::size_t i = 0; i < k; ++i) b.set_position(NodeId(i), rot(a.position(NodeId(i))));
  HexMesh a2 = a;
  place_interior_nodes(a, k);
  place_interior_nodes(a2, k);
  place_interior_nodes(b, k);
  double err = 0, err2 = 0;
  for (NodeId n : id_range<NodeId>(a.num_nodes())) {
    err = std::max(err, distance(rot(a.position(n)), b.position(n)) / 3.0);
    err2 = std::max(err2, distance(a.position(n), a2.position(n)));
  }
  EXPECT_EQ(err2, 0.0);
  EXPECT_LT(err, 1e-6);
  EXPECT_TRUE(check_valid(b).empty());
}

TEST(Placement, RejectsBoundaryNodeOutsideTheFixedRange) {
  HexMesh m = test::grid(2, 2, 2, 1, 1, 1, true);
  EXPECT_THROW(place_interior_nodes(m, 3), MeshError);
  EXPECT_TRUE(check_valid(m).empty());
}

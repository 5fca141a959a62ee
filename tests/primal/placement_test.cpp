#include "hexloom/primal/placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/structured.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"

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
  HexMesh ref = fixtures::structured_grid(4, 3, 5, {4, 3, 5}, true);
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

// Interior nodes that already solve the harmonic system (the weave's positions on a mapped brick) stay where they
// are, bit for bit: no solve starts from another guess (which would end within the tolerance, not on the grid).
TEST(Placement, NodesThatAlreadySolveTheSystemStayBitForBit) {
  // equal spacing: the layer-1 offsets (one boundary edge length inward) are the grid points too
  HexMesh ref = fixtures::structured_grid(8, 6, 7, {4, 3, 3.5}, true);
  const std::size_t k = count_boundary(ref);
  HexMesh m = ref;
  auto r = place_interior_nodes(m, k);
  EXPECT_EQ(r.placed, m.num_nodes() - k);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) ASSERT_EQ(m.position(n), ref.position(n)) << "node " << n.v;
  EXPECT_TRUE(check_valid(m).empty());
  // one node of layer 3 off the grid: the system is solved again, and the grid comes back (to the tolerance)
  HexMesh moved = ref;
  NodeId mid;
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (distance(ref.position(n), Vec3{2, 1.5, 1.5}) < 1e-12) mid = n;
  ASSERT_TRUE(mid.valid());
  moved.set_position(mid, moved.position(mid) + Vec3{0.1, 0.05, -0.1});
  place_interior_nodes(moved, k);
  double worst = 0;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) worst = std::max(worst, distance(moved.position(n), ref.position(n)));
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(worst, 0.0);  // a CG solution, not the grid bit for bit
  EXPECT_TRUE(check_valid(moved).empty());
}

TEST(Placement, LayersAreGraphDistances) {
  HexMesh m = fixtures::structured_grid(6, 6, 6, {1, 1, 1}, true);
  auto layers = node_layers(m, count_boundary(m));
  int mx = 0;
  for (int l : layers) mx = std::max(mx, l);
  EXPECT_EQ(mx, 3);
}

TEST(Placement, CurvedBoundaryGivesValidMesh) {
  HexMesh m = fixtures::structured_grid(6, 6, 6, {1, 1, 1}, true);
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
  HexMesh a = fixtures::structured_grid(5, 4, 4, {1, 1, 1}, true);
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
  EXPECT_GT(count_inverted(b).min_sj, 0.0);
}

TEST(Placement, RejectsBoundaryNodeOutsideTheFixedRange) {
  HexMesh m = fixtures::structured_grid(2, 2, 2, {1, 1, 1}, true);
  EXPECT_THROW(place_interior_nodes(m, 3), MeshError);
  EXPECT_TRUE(check_valid(m).empty());
}

namespace {
// L-shaped block: the 4x4x2 grid of [0,4]x[0,4]x[0,2] without the 2x2 quadrant x,y > 2 (a concave edge),
// boundary nodes first, interior nodes unplaced.
HexMesh l_block(std::size_t& k, HexMesh& ref) {
  const int n = 4, nz = 2;
  auto inside = [&](int i, int j) { return i < 2 || j < 2; };  // cell (i,j) kept
  std::vector<int> id((n + 1) * (n + 1) * (nz + 1), -1);
  auto at = [&](int i, int j, int z) -> int& { return id[(z * (n + 1) + j) * (n + 1) + i]; };
  // node used by a kept cell; boundary if some adjacent cell is missing or outside
  auto used = [&](int i, int j) {
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) {
        int ci = i + di, cj = j + dj;
        if (ci >= 0 && cj >= 0 && ci < n && cj < n && inside(ci, cj)) return true;
      }
    return false;
  };
  auto boundary = [&](int i, int j, int z) {
    if (z == 0 || z == nz) return true;
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) {
        int ci = i + di, cj = j + dj;
        if (ci < 0 || cj < 0 || ci >= n || cj >= n || !inside(ci, cj)) return true;
      }
    return false;
  };
  HexMesh m;
  k = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int z = 0; z <= nz; ++z)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          if (!used(i, j) || boundary(i, j, z) != (pass == 0)) continue;
          Vec3 p{double(i), double(j), double(z)};
          at(i, j, z) = static_cast<int>(m.num_nodes());
          m.add_node(pass == 0 ? p : Vec3{}, pass == 0 ? GeomRef::surface(1) : GeomRef{});
          ref.add_node(p);
          if (pass == 0) ++k;
        }
  for (int z = 0; z < nz; ++z)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (!inside(i, j)) continue;
        Hex h{NodeId(at(i, j, z)), NodeId(at(i + 1, j, z)), NodeId(at(i + 1, j + 1, z)), NodeId(at(i, j + 1, z)),
              NodeId(at(i, j, z + 1)), NodeId(at(i + 1, j, z + 1)), NodeId(at(i + 1, j + 1, z + 1)),
              NodeId(at(i, j + 1, z + 1))};
        m.add_hex(h);
        ref.add_hex(h);
      }
  return m;
}
}  // namespace

TEST(Placement, LBlockWithConcaveEdgeIsReproduced) {
  std::size_t k = 0;
  HexMesh ref;
  HexMesh m = l_block(k, ref);
  ASSERT_EQ(m.num_hexes(), 24u);
  auto r = place_interior_nodes(m, k);
  EXPECT_TRUE(r.smoothing.success);
  double err = 0;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) err = std::max(err, distance(m.position(n), ref.position(n)));
  EXPECT_LT(err, 1e-6);
  EXPECT_NEAR(hex_quality(m, quality::Metric::ScaledJacobian).min, 1.0, 1e-6);
  EXPECT_TRUE(check_valid(m).empty());
}

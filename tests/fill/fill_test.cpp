/// Tests of the guaranteed fill: tet dicing known answers, Netgen keeping the triangles, the fill of closed
/// quad surfaces (spheres, a cavity, a ring), bad inputs, and a property test over random quad spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "hexloom/core/error.hpp"
#include "hexloom/fill/dice.hpp"
#include "hexloom/fill/fill.hpp"
#include "hexloom/fill/random_surfaces.hpp"
#include "hexloom/fill/tets.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/quality/metrics.hpp"

using namespace hexloom;
using namespace hexloom::fill;

namespace {

double tet_volume(const TetMesh& t) {
  double v = 0;
  for (const auto& k : t.tets) {
    const Vec3 &a = t.points[k[0]], &b = t.points[k[1]], &c = t.points[k[2]], &d = t.points[k[3]];
    v += dot(cross(b - a, c - a), d - a) / 6.0;
  }
  return v;
}

/// How many tets have each (sorted) triangle as a face.
std::map<std::array<std::uint32_t, 3>, int> tet_faces(const TetMesh& t) {
  std::map<std::array<std::uint32_t, 3>, int> faces;
  for (const auto& k : t.tets)
    for (int f = 0; f < 4; ++f) {
      std::array<std::uint32_t, 3> tri{k[(f + 1) % 4], k[(f + 2) % 4], k[(f + 3) % 4]};
      std::sort(tri.begin(), tri.end());
      ++faces[tri];
    }
  return faces;
}

double enclosed_volume(const QuadMesh& s) {
  double v = 0;
  for (const Quad& q : s.quads()) {
    const Vec3 &a = s.position(q[0]), &b = s.position(q[1]), &c = s.position(q[2]), &d = s.position(q[3]);
    v += dot(a, cross(b, c)) / 6.0 + dot(a, cross(c, d)) / 6.0;
  }
  return v;
}

double min_sj(const HexMesh& m) {
  double lo = 1e300;
  for (const Hex& h : m.hexes()) {
    quality::HexCoords c;
    for (int k = 0; k < 8; ++k) c[k] = m.position(h[k]);
    lo = std::min(lo, quality::hex_scaled_jacobian(c));
  }
  return lo;
}

/// Append the n x n x n cube surface origin + [0, n scale]^3 (fill::cube_surface) to `m`.
void add_cube(QuadMesh& m, int n, double scale, Vec3 off, bool reversed) {
  const QuadMesh c = cube_surface(n, scale, off, reversed);
  const std::uint32_t first = static_cast<std::uint32_t>(m.num_nodes());
  for (const Vec3& p : c.positions()) m.add_node(p);
  for (const Quad& q : c.quads())
    m.add_quad({NodeId{first + q[0].v}, NodeId{first + q[1].v}, NodeId{first + q[2].v}, NodeId{first + q[3].v}});
}

/// Everything a fill promises: a valid hex mesh whose boundary is exactly six diced quads per input quad, the
/// input nodes kept, the enclosed volume, positive scaled Jacobians.
void expect_valid_fill(const QuadMesh& in, const FillResult& r) {
  EXPECT_EQ(check_valid(r.hexes, &r.boundary), std::vector<std::string>{});
  ASSERT_EQ(r.boundary.num_quads(), 6 * in.num_quads());
  ASSERT_EQ(r.boundary_source.size(), r.boundary.num_quads());
  for (std::size_t n = 0; n < in.num_nodes(); ++n)
    ASSERT_EQ(norm(r.hexes.position(NodeId{n}) - in.position(NodeId{n})), 0.0);
  // each input quad's six quads cover it: their corner nodes include the quad's four nodes
  for (std::size_t i = 0; i < r.boundary.num_quads(); ++i) {
    const QuadId src = r.boundary_source[i];
    const Quad& q = r.boundary.quad(QuadId{i});
    const Quad& s = in.quad(src);
    EXPECT_TRUE(std::find(s.begin(), s.end(), q[0]) != s.end()) << "diced quad " << i << " does not start at a node of its input quad";
  }
  EXPECT_EQ(r.report.hexes, 4 * r.report.tets);
  EXPECT_EQ(r.report.inverted, 0u);
  EXPECT_GT(min_sj(r.hexes), 0.0);
}

}  // namespace

TEST(Dice, OneTetIsFourValidHexesWithTwelveBoundaryQuads) {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.tets = {{0, 1, 2, 3}};
  const HexMesh h = dice(t);
  EXPECT_EQ(h.num_hexes(), 4u);
  EXPECT_EQ(h.num_nodes(), 4u + 6u + 4u + 1u);
  EXPECT_EQ(h.boundary_faces().size(), 12u);
  EXPECT_EQ(check_valid(h), std::vector<std::string>{});
  EXPECT_GT(min_sj(h), 0.3);
}

TEST(Dice, NeighbouringTetsShareTheirFaceNodes) {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  t.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  // second tet positive?
  const Vec3 &a = t.points[1], &b = t.points[2], &c = t.points[3], &d = t.points[4];
  if (dot(cross(b - a, c - a), d - a) < 0) std::swap(t.tets[1][2], t.tets[1][3]);
  const HexMesh h = dice(t);
  EXPECT_EQ(h.num_hexes(), 8u);
  EXPECT_EQ(h.num_nodes(), 5u + 9u + 7u + 2u);
  EXPECT_EQ(h.boundary_faces().size(), 18u);  // 6 boundary triangles, diced
  EXPECT_EQ(check_valid(h), std::vector<std::string>{});
}

TEST(Tets, NetgenKeepsTheTrianglesOfACubeAndFillsItsVolume) {
  QuadMesh cube;
  add_cube(cube, 1, 1.0, {0, 0, 0}, false);
  TriSurface s;
  s.points.assign(cube.positions().begin(), cube.positions().end());
  for (const Quad& q : cube.quads()) {
    s.triangles.push_back({q[0].v, q[1].v, q[2].v});
    s.triangles.push_back({q[0].v, q[2].v, q[3].v});
  }
  const TetMesh t = tetrahedralize(s);
  ASSERT_GE(t.tets.size(), 5u);
  EXPECT_NEAR(tet_volume(t), 1.0, 1e-12);
  // the boundary faces of the tets are exactly the 12 triangles
  std::map<std::array<std::uint32_t, 3>, int> faces = tet_faces(t);
  std::size_t boundary = 0;
  for (const auto& [f, n] : faces)
    if (n == 1) ++boundary;
  EXPECT_EQ(boundary, 12u);
  for (auto tri : s.triangles) {
    std::sort(tri.begin(), tri.end());
    EXPECT_EQ(faces[tri], 1) << "a surface triangle is not a tet face";
  }
}

// A double cone: apex v (z = 1) over a ring of 3 (or 4) points at z = 0.5, apex w (z = -1) under it, one interior
// point p (z = 0.2) on the axis, every tet on an edge (v, p) or (w, p). The tets of v are remade as (v, fan) and
// (p, fan): v's tets then have only v and its ring; w's are kept (p is on w's side of the ring, the segment w-p
// does not cross it). The volume, the surface triangles as faces and the positivity are checked.
TEST(Tets, ASharpApexGetsTetsSpannedByItsSurfaceEdges) {
  for (const std::uint32_t k : {3u, 4u}) {
    TetMesh m;
    m.points.push_back({0, 0, 1});  // v = 0
    for (std::uint32_t i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      m.points.push_back({0.4 * std::cos(a), 0.4 * std::sin(a), 0.5});  // ring 1..k
    }
    m.points.push_back({0, 0, -1});   // w = k + 1
    m.points.push_back({0, 0, 0.2});  // p = k + 2, interior
    const std::uint32_t v = 0, w = k + 1, p = k + 2;
    std::vector<std::array<std::uint32_t, 3>> surface;
    auto positive = [&](std::array<std::uint32_t, 4> t) {
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]], &d = m.points[t[3]];
      if (dot(cross(b - a, c - a), d - a) < 0) std::swap(t[2], t[3]);
      return t;
    };
    for (std::uint32_t i = 0; i < k; ++i) {
      const std::uint32_t a = 1 + i, b = 1 + (i + 1) % k;
      m.tets.push_back(positive({v, p, a, b}));
      m.tets.push_back(positive({w, p, a, b}));
      surface.push_back({v, a, b});
      surface.push_back({w, a, b});
    }
    const double vol = tet_volume(m);
    const auto corner_at_v = [&] {
      double q = 1;
      for (const auto& t : m.tets) {
        const auto it = std::find(t.begin(), t.end(), v);
        if (it == t.end()) continue;
        std::vector<Vec3> e;
        for (std::uint32_t c : t)
          if (c != v) e.push_back(normalized(m.points[c] - m.points[v]));
        q = std::min(q, std::abs(dot(cross(e[0], e[1]), e[2])));
      }
      return q;
    };
    const double q0 = corner_at_v();
    ASSERT_EQ(open_sharp_vertices(m, k + 2), 1u) << k;
    EXPECT_EQ(m.tets.size(), k + 2 * (k - 2)) << k;  // w's k tets, v's star of k became 2 (k - 2)
    EXPECT_NEAR(tet_volume(m), vol, 1e-12);
    for (const auto& t : m.tets) {
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]], &d = m.points[t[3]];
      EXPECT_GT(dot(cross(b - a, c - a), d - a), 0);
      if (std::find(t.begin(), t.end(), v) != t.end()) {
        EXPECT_EQ(std::count(t.begin(), t.end(), p), 0);
      }
    }
    EXPECT_GT(corner_at_v(), q0 + 0.2) << k;
    std::map<std::array<std::uint32_t, 3>, int> faces = tet_faces(m);
    std::size_t boundary = 0;
    for (const auto& [f, n] : faces) {
      EXPECT_LE(n, 2);
      if (n == 1) ++boundary;
    }
    EXPECT_EQ(boundary, surface.size());
    for (auto tri : surface) {
      std::sort(tri.begin(), tri.end());
      EXPECT_EQ(faces[tri], 1);
    }
  }
}

TEST(Tets, OpenAndNonManifoldSurfacesAreRefusedWithTheEdge) {
  TriSurface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};  // a tet without one face
  try {
    tetrahedralize(s);
    FAIL() << "an open surface was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("in one triangle only"), std::string::npos) << e.what();
  }
}

TEST(Fill, TwoByTwoByTwoCubeSurfaceFillsWithItsVolume) {
  QuadMesh cube;
  add_cube(cube, 2, 0.5, {0, 0, 0}, false);
  const FillResult r = fill_by_tet_dicing(cube);
  expect_valid_fill(cube, r);
  EXPECT_EQ(r.boundary.num_quads(), 144u);
  std::printf("[fill] 2x2x2 cube: %zu quads -> %zu tets -> %zu hexes, min SJ %.3f, mean %.3f\n",
              cube.num_quads(), r.report.tets, r.report.hexes, r.report.min_scaled_jacobian, r.report.mean_scaled_jacobian);
}

// A hex's corner on a boundary quad has two edges in the quad, so its scaled Jacobian is at most the sine of the
// quad's angle there. With the triangles' nodes at their centroids, the diced cube's worst corner is at a centroid in
// the quad of its right angle: from (2/3, 1/3) to (1, 1/2) and to (1/2, 0) on a unit square, a sine of 3/5. Placed by
// place_face_nodes, the worst is the 45 degrees at a diagonal's end, which no node placement changes. No filled hex
// gets above the bound.
TEST(Fill, TheBoundaryQuadsBoundTheFillsMinimum) {
  QuadMesh rhombus;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1.5, std::sqrt(0.75), 0}, Vec3{0.5, std::sqrt(0.75), 0}})
    rhombus.add_node(p);
  rhombus.add_quad({NodeId{0}, NodeId{1}, NodeId{2}, NodeId{3}});
  EXPECT_NEAR(boundary_corner_bound(rhombus), std::sqrt(0.75), 1e-12);
  EXPECT_EQ(boundary_corner_bound(QuadMesh{}), 1.0);

  QuadMesh cube;
  add_cube(cube, 2, 0.5, {0, 0, 0}, false);
  EXPECT_NEAR(boundary_corner_bound(cube), 1.0, 1e-12);
  FillOptions centroids;
  centroids.place_face_nodes = false;
  const FillResult c = fill_by_tet_dicing(cube, centroids);
  expect_valid_fill(cube, c);
  EXPECT_NEAR(c.report.boundary_bound, 0.6, 1e-9);
  EXPECT_LE(c.report.min_scaled_jacobian, c.report.boundary_bound);
  EXPECT_EQ(c.report.face_nodes_moved, 0u);
  const FillResult r = fill_by_tet_dicing(cube);
  expect_valid_fill(cube, r);
  EXPECT_NEAR(r.report.boundary_bound, std::sqrt(0.5), 1e-9);
  EXPECT_LE(r.report.min_scaled_jacobian, r.report.boundary_bound);
  EXPECT_EQ(r.report.face_nodes_moved, 48u);  // every triangle of the 24 quads

  // finer tets are tried below the floor only while the minimum is clearly under the bound
  FillOptions o;
  FillReport rep = r.report;
  rep.min_scaled_jacobian = 0.1;
  rep.boundary_bound = 0.5;
  EXPECT_TRUE(finer_tets_may_help(rep, o));
  rep.boundary_bound = 0.12;  // 0.1 is more than 0.8 of it
  EXPECT_FALSE(finer_tets_may_help(rep, o));
  rep.boundary_bound = 0.5;
  rep.min_scaled_jacobian = 0.25;  // above retry_below
  EXPECT_FALSE(finer_tets_may_help(rep, o));
  rep.min_scaled_jacobian = 0.1;
  rep.tets = o.retry_max_tets + 1;
  EXPECT_FALSE(finer_tets_may_help(rep, o));

  // and a finer fill is kept when it reaches the floor (0.2) or half way to it from the first fill's minimum
  FillReport first, finer;
  first.min_scaled_jacobian = 0.1;
  for (const auto& [min, kept] : {std::pair{0.21, true}, {0.151, true}, {0.149, false}, {0.1, false}, {0.05, false}}) {
    finer.min_scaled_jacobian = min;
    EXPECT_EQ(finer_fill_is_kept(first, finer, o), kept) << min;
  }
  first.min_scaled_jacobian = 0.005;  // gmsh_simple4's volume 3
  finer.min_scaled_jacobian = 0.019;
  EXPECT_FALSE(finer_fill_is_kept(first, finer, o));
}

// A diced boundary node pushed through its hexes (as a projection onto a surface that curves against the facets
// can) is pulled back towards where the dicing put it until no hex is inverted; a node marked fixed is not moved.
TEST(Fill, NodesWhoseProjectionInvertsHexesArePulledBack) {
  QuadMesh cube;
  add_cube(cube, 2, 0.5, {0, 0, 0}, false);
  FillOptions o;
  o.smooth = false;
  FillResult r = fill_by_tet_dicing(cube, o);
  expect_valid_fill(cube, r);
  const std::size_t first = cube.num_nodes(), nb = r.hexes.num_nodes() - first;
  // the diced node closest to the middle of the face z = 1: push it 0.8 inwards, past its hexes' far nodes
  std::size_t pick = first;
  for (std::size_t n = first; n < r.hexes.num_nodes(); ++n) {
    const Vec3 p = r.hexes.position(NodeId{n}), c{0.5, 0.5, 1.0}, q = r.hexes.position(NodeId{pick});
    if (norm(p - c) < norm(q - c)) pick = n;
  }
  std::vector<Vec3> flat(nb);
  for (std::size_t i = 0; i < nb; ++i) flat[i] = r.hexes.position(NodeId{first + i});
  const Vec3 pushed = flat[pick - first] + Vec3{0, 0, -0.8};
  r.hexes.set_position(NodeId{pick}, pushed);
  ASSERT_GT(primal::count_inverted(r.hexes).inverted, 0u);

  std::vector<bool> movable(nb, true);
  movable[pick - first] = false;  // fixed: nothing else can mend it
  EXPECT_EQ(pull_back_inverting_projections(r.hexes, first, flat, movable), 0u);
  EXPECT_EQ(r.hexes.position(NodeId{pick}), pushed);

  movable[pick - first] = true;
  EXPECT_EQ(pull_back_inverting_projections(r.hexes, first, flat, movable), 1u);
  EXPECT_EQ(primal::count_inverted(r.hexes).inverted, 0u);
  const double left = norm(r.hexes.position(NodeId{pick}) - flat[pick - first]);
  EXPECT_LT(left, 0.4 + 1e-12);  // at least one halving of the 0.8
  EXPECT_EQ(check_valid(r.hexes, &r.boundary), std::vector<std::string>{});
}

TEST(Fill, AHollowCubeFillsAroundItsCavity) {
  QuadMesh m;
  add_cube(m, 4, 1.0, {0, 0, 0}, false);   // [0,4]^3
  add_cube(m, 2, 1.0, {1, 1, 1}, true);    // cavity [1,3]^3, quads facing into the cavity
  EXPECT_NEAR(enclosed_volume(m), 64.0 - 8.0, 1e-9);
  const FillResult r = fill_by_tet_dicing(m);
  expect_valid_fill(m, r);
}

TEST(Fill, AnOddQuadCountStillFills) {
  // parity does not matter to tet dicing: an odd random sphere fills too
  RandomSurfaceOptions o;
  o.cube_intervals = 3;
  o.collapses = 1;
  o.keep_even = false;
  o.seed = 7;
  const QuadMesh s = random_sphere_quads(o);
  ASSERT_EQ(s.num_quads() % 2, 1u);
  const FillResult r = fill_by_tet_dicing(s);
  expect_valid_fill(s, r);
}

TEST(Fill, OpenSurfaceIsRefusedNamingTheEdge) {
  QuadMesh m;
  add_cube(m, 1, 1.0, {0, 0, 0}, false);
  QuadMesh open;
  for (const Vec3& p : m.positions()) open.add_node(p);
  for (std::size_t i = 0; i + 1 < m.num_quads(); ++i) open.add_quad(m.quad(QuadId{i}));
  try {
    fill_by_tet_dicing(open);
    FAIL() << "an open surface was accepted";
  } catch (const MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("edge "), std::string::npos) << w;
    EXPECT_NE(w.find("open"), std::string::npos) << w;
  }
}

TEST(Fill, SelfIntersectingSurfaceIsRefused) {
  QuadMesh m;
  add_cube(m, 1, 1.0, {0, 0, 0}, false);
  add_cube(m, 1, 1.0, {0.45, 0.55, 0.6}, false);  // two overlapping cubes given as one surface
  try {
    fill_by_tet_dicing(m);
    FAIL() << "a self-intersecting surface was accepted";
  } catch (const MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("the surface mesh crosses itself: quad "), std::string::npos) << w;
    EXPECT_NE(w.find(" crosses quad "), std::string::npos) << w;
  }
}

TEST(RandomSurfaces, AreClosedEvenSimpleSpheres) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    RandomSurfaceOptions o;
    o.cube_intervals = 1 + static_cast<int>(seed % 5);
    o.flips = 20;
    o.collapses = 4;
    o.seed = seed;
    const QuadMesh s = random_sphere_quads(o);
    EXPECT_EQ(check_quad_sphere(s), "") << "seed " << seed;
    EXPECT_EQ(s.num_quads() % 2, 0u) << "seed " << seed;
  }
}

/// The property test of the fill: random even quad spheres from 6 to about 2,000 quads.
TEST(FillProperty, FiveHundredRandomQuadSpheresFillValidly) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t cases = 0, quads = 0, hexes = 0, smallest = 1u << 30, largest = 0;
  double worst = 1.0;
  bool large_cases_seen = false;
  for (std::uint32_t seed = 1; cases < 500; ++seed) {
    RandomSurfaceOptions o;
    // mostly small surfaces (6..96 quads), every 100th from 14^2 x 6 = 1176 up to 18^2 x 6 = 1944 quads
    o.cube_intervals = (seed % 100 == 0) ? 13 + static_cast<int>(seed / 100) : 1 + static_cast<int>(seed % 4);
    o.flips = static_cast<int>(seed % 7) * o.cube_intervals * o.cube_intervals;
    o.collapses = static_cast<int>(seed % 3) * o.cube_intervals;
    o.seed = seed;
    const QuadMesh s = random_sphere_quads(o);
    ASSERT_EQ(check_quad_sphere(s), "") << "seed " << seed;
    FillOptions fo;
    fo.smooth_sweeps = 5;  // the property is validity; bench/fill/fill_property measures more
    const FillResult r = fill_by_tet_dicing(s, fo);
    expect_valid_fill(s, r);
    if (HasFailure()) {
      ADD_FAILURE() << "seed " << seed << " (" << s.num_quads() << " quads)";
      return;
    }
    if (seed % 100 == 0) large_cases_seen = true;
    ++cases;
    quads += s.num_quads();
    hexes += r.report.hexes;
    smallest = std::min(smallest, s.num_quads());
    largest = std::max(largest, s.num_quads());
    worst = std::min(worst, r.report.min_scaled_jacobian);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[fill property] %zu random quad spheres, %zu..%zu quads (%zu in all) -> %zu hexes, worst min SJ %.3f, %.1f s\n",
              cases, smallest, largest, quads, hexes, worst, secs);
  EXPECT_LE(smallest, 6u);
  EXPECT_TRUE(large_cases_seen);
  EXPECT_GE(largest, 1500u);
}

TEST(Tets, CrossingTrianglesAreFoundAndACleanSurfaceHasNone) {
  QuadMesh m;
  add_cube(m, 2, 0.5, {0, 0, 0}, false);
  TriSurface s;
  s.points.assign(m.positions().begin(), m.positions().end());
  for (const Quad& q : m.quads()) {
    s.triangles.push_back({q[0].v, q[1].v, q[2].v});
    s.triangles.push_back({q[0].v, q[2].v, q[3].v});
  }
  EXPECT_TRUE(find_crossings(s).empty());
  // a triangle through the cube's top face
  const auto n = static_cast<std::uint32_t>(s.points.size());
  s.points.push_back({0.4, 0.4, 0.5});
  s.points.push_back({0.6, 0.45, 0.5});
  s.points.push_back({0.5, 0.5, 1.5});
  s.triangles.push_back({n, n + 1, n + 2});
  const auto c = find_crossings(s);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].b, static_cast<std::uint32_t>(s.triangles.size() - 1));
  EXPECT_NEAR(c[0].at.z, 1.0, 1e-9);
}

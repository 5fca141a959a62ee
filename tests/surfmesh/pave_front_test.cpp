// Advancing-front paving (detail/pave_front.hpp) on the issue's faces: a square plate with 3 holes, a
// disk, a hemisphere dome, a cylinder side and a torus. Each case asserts that the advancing-front
// paver produced the mesh (not the indirect fallback), that the mesh is valid, closed on the boundary
// and conforming, no quad is inverted, min scaled Jacobian >= 0.3 and mean >= 0.8. On the disk and the
// plate the irregular interior node fraction is measured for both methods and must be lower here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>

#include "detail/pave_front.hpp"
#include "detail/paver.hpp"
#include "fixtures/paving_faces.hpp"
#include "loop_fixtures.hpp"
#include "test_util.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace hexloom::surfmesh {
namespace {

using detail::BoundaryLoop;
using detail::PaveMethod;
using detail::SurfaceDomain;
using detail::Vec2;

using test::circle_loop;
using test::square_loop;

struct Figures {
  std::size_t quads = 0, interior = 0, irregular = 0;
  double min_sj = 1e9, mean_sj = 0;
  std::size_t inverted = 0;
  std::size_t boundary_edges = 0;  ///< surface-mesh edges in one quad only
  [[nodiscard]] double irregular_fraction() const { return interior ? double(irregular) / double(interior) : 0.0; }
};

/// Quality, validity and boundary conformity of surface `s` of a ModelMesh.
Figures check_surface(const ModelMesh& mm, int s, const std::function<Vec3(const Vec3&)>& normal_at,
                      std::size_t expected_boundary_edges) {
  Figures f;
  const auto& quads = mm.surface_quads.at(s);
  f.quads = quads.size();
  std::map<std::uint32_t, int> valence;
  for (const Quad& q : quads) {
    std::array<Vec3, 4> p{mm.position(q[0]), mm.position(q[1]), mm.position(q[2]), mm.position(q[3])};
    Vec3 c = (p[0] + p[1] + p[2] + p[3]) * 0.25;
    double sj = quad_scaled_jacobian_about(p, normal_at(c));
    f.min_sj = std::min(f.min_sj, sj);
    f.mean_sj += sj;
    if (sj <= 0) ++f.inverted;
    for (int k = 0; k < 4; ++k) ++valence[q[k].v];
  }
  f.mean_sj /= std::max<std::size_t>(1, f.quads);
  for (auto [n, v] : valence)
    if (mm.node_owner(NodeId(n)) == GeomRef::surface(s)) {
      ++f.interior;
      if (v != 4) ++f.irregular;
    }
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads({{s, false}}, l2g);
  auto problems = check_valid(qm, false);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  std::size_t boundary = 0;
  for (std::size_t e = 0; e < qm.num_edges(); ++e) {
    auto n = qm.edge_quads(EdgeId(e)).size();
    EXPECT_LE(n, 2u);
    if (n == 1) ++boundary;
  }
  if (expected_boundary_edges) {
    EXPECT_EQ(boundary, expected_boundary_edges);
  }
  f.boundary_edges = boundary;
  return f;
}

void expect_issue_quality(const char* name, const Figures& f) {
  std::cout << name << ": " << f.quads << " quads, min SJ " << f.min_sj << ", mean " << f.mean_sj << ", irregular "
            << f.irregular << "/" << f.interior << " (" << 100 * f.irregular_fraction() << "%)\n";
  EXPECT_EQ(f.inverted, 0u) << name;
  EXPECT_GE(f.min_sj, 0.3) << name;
  EXPECT_GE(f.mean_sj, 0.8) << name;
}

/// Pave synthetic loops laid in the plane of a brick face with the chosen method.
Figures pave_synthetic(const std::vector<std::function<BoundaryLoop(const SurfaceDomain&, ModelMesh&)>>& make,
                       bool advancing_front, PaveMethod& used) {
  geom::Model m;
  m.brick(100, 100, 1);
  SurfaceDomain dom(m, 1);
  ModelMesh mm;
  std::vector<BoundaryLoop> loops;
  std::size_t edges = 0;
  for (const auto& f : make) {
    loops.push_back(f(dom, mm));
    edges += loops.back().nodes.size();
  }
  detail::PaveOptions opt;
  opt.advancing_front = advancing_front;
  mm.surface_quads[1] = detail::pave_loops(dom, mm, loops, 1.0, opt, &used);
  Vec3 n = dom.normal({});
  return check_surface(mm, 1, [n](const Vec3&) { return n; }, edges);
}

TEST(PaveFront, SyntheticDiskBeatsIndirectOnIrregularNodes) {
  auto disk = [](const SurfaceDomain& d, ModelMesh& mm) { return circle_loop(d, mm, {0, 0}, 10, 64, false); };
  PaveMethod used = PaveMethod::None, used_old = PaveMethod::None;
  Figures af = pave_synthetic({disk}, true, used);
  Figures old = pave_synthetic({disk}, false, used_old);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  ASSERT_EQ(used_old, PaveMethod::Indirect);
  expect_issue_quality("synthetic disk (advancing front)", af);
  std::cout << "synthetic disk (indirect): " << old.quads << " quads, irregular " << 100 * old.irregular_fraction()
            << "%\n";
  EXPECT_LT(af.irregular_fraction(), old.irregular_fraction());
}

/// A loop of nodes on a circle at the given angles (degrees, increasing), run clockwise for a hole.
BoundaryLoop arc_nodes_loop(const SurfaceDomain& dom, ModelMesh& mm, double r, std::vector<double> deg, bool hole) {
  if (hole) std::reverse(deg.begin(), deg.end());
  BoundaryLoop L;
  for (double d : deg) {
    const double a = d * std::numbers::pi / 180;
    const Vec2 p{r * std::cos(a), r * std::sin(a)};
    L.uv.push_back(p);
    L.nodes.push_back(mm.add_node(dom.to3d(p), GeomRef::curve(1)));
    L.vertex.push_back(0);
    L.use.push_back(0);
  }
  return L;
}

TEST(PaveFront, CoarseAnnulusWhoseEveryOtherNodePolygonsTouchIsMeshedAsOneRingOfSpokes) {
  // doc_as1-tu-203's ring face 22 (radii 7.5 and 5) at twice the size (the fill's first surface mesh): each loop's
  // lower half has 4 intervals and its upper half 2, nodes at 0, 90, 180, 225, 270, 315 degrees. The paver finds no
  // row; the indirect method's coarse polygons of every other node were the triangles (0, 180, 270) of both loops,
  // whose hole vertices at 0 and 180 degrees lie on the outer triangle's edge: "the boundary could not be
  // triangulated" and the volume's fill stopped. The other choice of nodes on one loop triangulates but its quads
  // fold (the skipped nodes are far off the coarse edges' midpoints); one ring of 6 spokes meshes it.
  const std::vector<double> deg{0, 90, 180, 225, 270, 315};
  std::vector<std::function<BoundaryLoop(const SurfaceDomain&, ModelMesh&)>> make{
      [&](const SurfaceDomain& d, ModelMesh& mm) { return arc_nodes_loop(d, mm, 7.5, deg, false); },
      [&](const SurfaceDomain& d, ModelMesh& mm) { return arc_nodes_loop(d, mm, 5, deg, true); }};
  PaveMethod used = PaveMethod::None;
  Figures f;
  ASSERT_NO_THROW(f = pave_synthetic(make, true, used));
  EXPECT_EQ(f.quads, 6u) << "one ring of 6 spokes";
  EXPECT_EQ(f.inverted, 0u);
  EXPECT_EQ(f.boundary_edges, 12u);
  EXPECT_GE(f.min_sj, 0.7) << "the ring's quads span 45 to 90 degrees";
}

TEST(PaveFront, SyntheticPlateWithThreeHolesBeatsIndirectOnIrregularNodes) {
  std::vector<std::function<BoundaryLoop(const SurfaceDomain&, ModelMesh&)>> make{
      [](const SurfaceDomain& d, ModelMesh& mm) { return square_loop(d, mm, 10, 20); },
      [](const SurfaceDomain& d, ModelMesh& mm) { return circle_loop(d, mm, {-4, -4}, 2, 24, true); },
      [](const SurfaceDomain& d, ModelMesh& mm) { return circle_loop(d, mm, {4, -3}, 1.5, 18, true); },
      [](const SurfaceDomain& d, ModelMesh& mm) { return circle_loop(d, mm, {0, 5}, 2.5, 30, true); }};
  PaveMethod used = PaveMethod::None, used_old = PaveMethod::None;
  Figures af = pave_synthetic(make, true, used);
  Figures old = pave_synthetic(make, false, used_old);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  ASSERT_EQ(used_old, PaveMethod::Indirect);
  expect_issue_quality("synthetic plate with 3 holes (advancing front)", af);
  std::cout << "synthetic plate (indirect): " << old.quads << " quads, irregular " << 100 * old.irregular_fraction()
            << "%\n";
  EXPECT_LT(af.irregular_fraction(), old.irregular_fraction());
}

TEST(PaveFrontCleanup, EdgeSwapCancelsTwoValence3And5Pairs) {
  // a 4x4 grid of unit quads with one interior edge rotated: two valence-3 and two valence-5 nodes, one edge
  // apart; the cleanup's edge swap must rotate it back (irregular nodes 4 -> 0) and keep every quad valid
  using namespace hexloom::surfmesh::detail;
  PaveMesh m;
  auto id = [](int i, int j) { return j * 5 + i; };
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) m.add_node(Vec2{double(i), double(j)}, i == 0 || j == 0 || i == 4 || j == 4, 1.0, 0, -1);
  std::vector<int> below_above;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      int q = m.add_quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      if (i == 2 && (j == 1 || j == 2)) below_above.push_back(q);
    }
  for (int q : below_above) m.kill_quad(q);
  // the hexagon (2,1) (3,1) (3,2) (3,3) (2,3) (2,2) split along (3,1)-(2,3) instead of (2,2)-(3,2)
  m.add_quad(id(3, 1), id(3, 2), id(3, 3), id(2, 3));
  m.add_quad(id(2, 3), id(2, 2), id(2, 1), id(3, 1));
  auto irregular = [&] {
    int n = 0;
    for (int v = 0; v < m.num_nodes(); ++v)
      if (!m.fixed[v] && m.nq[v].size() != 4) ++n;
    return n;
  };
  ASSERT_EQ(irregular(), 4);
  EXPECT_GT(cleanup_mesh(m), 0);
  EXPECT_EQ(irregular(), 0);
  int alive = 0;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    if (!m.quad_alive[q]) continue;
    ++alive;
    const auto& Q = m.quads[q];
    EXPECT_GT(pf_quad_quality(m.p[Q[0]], m.p[Q[1]], m.p[Q[2]], m.p[Q[3]]), 0.99);
  }
  EXPECT_EQ(alive, 16);
}

TEST(PaveFrontCleanup, FlipParitySplitsANodeWhenNoCollapseIsPossible) {
  // a 2x2 grid: every quad has a boundary node on both diagonals, so no diagonal collapse can change the
  // quad count; the parity is flipped by splitting the centre node (4 -> 5 quads), conforming and valid
  using namespace hexloom::surfmesh::detail;
  PaveMesh m;
  auto id = [](int i, int j) { return j * 3 + i; };
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.add_node(Vec2{double(i), double(j)}, !(i == 1 && j == 1), 1.0, 0, -1);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) m.add_quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  ASSERT_TRUE(flip_parity(m));
  std::map<std::pair<int, int>, int> edges;
  int alive = 0;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    if (!m.quad_alive[q]) continue;
    ++alive;
    const auto& Q = m.quads[q];
    EXPECT_GT(pf_quad_quality(m.p[Q[0]], m.p[Q[1]], m.p[Q[2]], m.p[Q[3]]), 0.15);
    for (int c = 0; c < 4; ++c) ++edges[{Q[c], Q[(c + 1) % 4]}];
  }
  EXPECT_EQ(alive, 5);
  int boundary = 0;
  for (const auto& [e, k] : edges) {
    EXPECT_EQ(k, 1);
    if (!edges.count({e.second, e.first})) {
      ++boundary;
      EXPECT_TRUE(m.fixed[e.first] && m.fixed[e.second]);
    }
  }
  EXPECT_EQ(boundary, 8);
  int free_nodes = 0;
  for (int n = 0; n < m.num_nodes(); ++n)
    if (!m.fixed[n] && !m.nq[n].empty()) ++free_nodes;
  EXPECT_EQ(free_nodes, 2);
}

TEST(PaveFront, RejectsOddBoundary) {
  std::vector<std::vector<Vec2>> loops(1);
  for (int k = 0; k < 7; ++k) loops[0].push_back({std::cos(k * 0.9), std::sin(k * 0.9)});
  EXPECT_THROW(detail::pave_front(loops), detail::PaveFailure);
}

// Progress lines come from CPU time only: a disk of about 8,000 quads paved in well under 2 s says nothing at the
// default interval (it used to print a line every 1,000 quads), and at an interval of 0 it reports while it paves,
// with quad counts that grow.
TEST(PaveFront, ProgressIsReportedByTimeNotByQuadCount) {
  std::vector<std::vector<Vec2>> loops(1);
  const int n = 320;  // boundary edge 2 pi / 320: about 8,000 quads in the unit disk
  for (int k = 0; k < n; ++k) loops[0].push_back({std::cos(2 * std::numbers::pi * k / n), std::sin(2 * std::numbers::pi * k / n)});
  std::vector<std::size_t> calls;
  detail::PaveFrontOptions o;
  o.progress = [&](std::size_t quads, std::size_t) { calls.push_back(quads); };
  o.progress_seconds = 1e9;
  const auto quiet = detail::pave_front(loops, o);
  ASSERT_GT(quiet.quads.size(), 5000u);
  EXPECT_TRUE(calls.empty()) << calls.size() << " progress lines for a fast face";
  o.progress_seconds = 0;
  detail::pave_front(loops, o);
  ASSERT_GT(calls.size(), 10u);
  EXPECT_TRUE(std::is_sorted(calls.begin(), calls.end()));
}

/// Pave one face of a real model through `mesh surface` with scheme pave and the chosen method.
Figures pave_face(geom::Model& m, int surface, double size, bool advancing_front, PaveMethod& used) {
  auto& opt = detail::default_pave_options();
  const bool saved = opt.advancing_front;
  opt.advancing_front = advancing_front;
  ModelMesh mm;
  auto reports = fixtures::pave_one(m, mm, surface, size);
  opt.advancing_front = saved;
  EXPECT_EQ(reports.size(), 1u);
  used = detail::last_pave_method(surface);
  SurfaceDomain dom(m, surface);
  SurfaceQuality q = surface_quality(m, mm, surface);
  EXPECT_LT(q.max_distance_to_surface, 1e-6 * m.model_bbox().diagonal());
  Figures f = check_surface(
      mm, surface, [&](const Vec3& c) { return dom.planar() ? dom.normal({}) : dom.normal(dom.to2d(c)); }, 0);
  EXPECT_EQ(f.inverted, q.inverted);
  return f;
}

using fixtures::plate_with_three_holes;

TEST(PaveFront, PlateWithThreeHoles) {
  geom::Model m;
  const int v = plate_with_three_holes(m);
  PaveMethod used = PaveMethod::None, used_old = PaveMethod::None;
  Figures af = pave_face(m, fixtures::top_face(m, v), 0.5, true, used);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  expect_issue_quality("plate with 3 holes", af);
  geom::Model m2;
  const int v2 = plate_with_three_holes(m2);
  Figures old = pave_face(m2, fixtures::top_face(m2, v2), 0.5, false, used_old);
  ASSERT_EQ(used_old, PaveMethod::Indirect);
  std::cout << "plate with 3 holes (indirect): irregular " << 100 * old.irregular_fraction() << "%\n";
  EXPECT_LT(af.irregular_fraction(), old.irregular_fraction());
}

TEST(PaveFront, Disk) {
  PaveMethod used = PaveMethod::None, used_old = PaveMethod::None;
  geom::Model m;
  m.cylinder(2, 5);
  Figures af = pave_face(m, 1, 0.4, true, used);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  expect_issue_quality("disk", af);
  geom::Model m2;
  m2.cylinder(2, 5);
  Figures old = pave_face(m2, 1, 0.4, false, used_old);
  ASSERT_EQ(used_old, PaveMethod::Indirect);
  std::cout << "disk (indirect): irregular " << 100 * old.irregular_fraction() << "%\n";
  EXPECT_LT(af.irregular_fraction(), old.irregular_fraction());
}

TEST(PaveFront, CylinderSide) {
  PaveMethod used = PaveMethod::None;
  geom::Model m;
  m.cylinder(6, 2);
  Figures af = pave_face(m, 3, 0.4, true, used);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  expect_issue_quality("cylinder side", af);
}

TEST(PaveFront, HemisphereDome) {
  PaveMethod used = PaveMethod::None;
  geom::Model m;
  geom::SphereOptions o;
  o.z = 1;
  m.sphere(3, o);
  Figures af = pave_face(m, 1, 0.3, true, used);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  expect_issue_quality("sphere (hemisphere dome)", af);
}

TEST(PaveFront, Torus) {
  PaveMethod used = PaveMethod::None;
  geom::Model m;
  m.torus(5, 1.5);
  Figures af = pave_face(m, 1, 0.5, true, used);
  ASSERT_EQ(used, PaveMethod::AdvancingFront);
  expect_issue_quality("torus", af);
}

/// `scheme pave` on a face covering a whole sphere (two poles, a periodic seam): two domes paved by
/// advancing front on a shared equator. The mesh must be closed (every edge in two quads), even, valid,
/// outward, on the sphere, and meet the issue's quality figures.
void expect_whole_sphere_paved(const char* name, geom::Model& m, int volume, int surface, double size,
                               bool fine = true) {
  SCOPED_TRACE(name);
  ModelMesh mm;
  auto reports = fixtures::pave_one(m, mm, surface, size);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].scheme_used, Scheme::Pave);
  EXPECT_EQ(reports[0].method, "advancing front");
  EXPECT_NE(to_string(reports[0]).find("pave (advancing front)"), std::string::npos) << to_string(reports[0]);
  ASSERT_EQ(detail::last_pave_method(surface), PaveMethod::AdvancingFront);
  SurfaceDomain dom(m, surface);
  ASSERT_TRUE(dom.closed_sphere());
  SurfaceQuality q = surface_quality(m, mm, surface);
  EXPECT_LT(q.max_distance_to_surface, 1e-6 * m.model_bbox().diagonal());
  const Vec3 c = dom.sphere_center();
  const double sense = dom.sphere_sense();
  Figures f = check_surface(mm, surface, [&](const Vec3& p) { return normalized(p - c) * sense; }, 0);
  EXPECT_EQ(f.inverted, q.inverted);
  EXPECT_EQ(f.boundary_edges, 0u);
  EXPECT_EQ(f.quads % 2, 0u);
  expect_issue_quality(name, f);
  double worst = 0;
  for (const Quad& quad : mm.surface_quads.at(surface))
    for (NodeId n : quad) worst = std::max(worst, std::abs(distance(mm.position(n), c) - dom.sphere_radius()));
  EXPECT_LT(worst, 1e-6 * m.model_bbox().diagonal());
  if (volume > 0) {  // the volume's whole boundary is this face: watertight, even, outward, on the geometry
    ASSERT_EQ(m.volume_surfaces(volume).size(), 1u);
    if (fine) {
      test::expect_done_when(m, mm, volume);  // also: the enclosed volume within 5% of the ball's
      return;
    }
    std::vector<NodeId> l2g;
    QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
    auto problems = check_valid(qm, true);
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
    EXPECT_TRUE(qm.is_closed());
    EXPECT_EQ(qm.num_quads() % 2, 0u);
    EXPECT_GT(test::enclosed_volume(qm), 0);
    for (std::size_t e = 0; e < qm.num_edges(); ++e) EXPECT_EQ(qm.edge_quads(EdgeId(e)).size(), 2u);
    EXPECT_LT(test::max_node_distance_to_owner(m, mm, volume), 1e-6 * m.model_bbox().diagonal());
  }
}

TEST(PaveFront, WholeSphere) {
  geom::Model m;
  const int v = m.sphere(3);
  expect_whole_sphere_paved("whole sphere", m, v, 1, 0.3);
}

TEST(PaveFront, WholeSphereCoarseAndFine) {
  for (double size : {1.0, 0.6, 0.15}) {  // the two coarse ones have too few quads to enclose 95% of the ball
    geom::Model m;
    const int v = m.sphere(2);
    expect_whole_sphere_paved(("whole sphere, size " + std::to_string(size)).c_str(), m, v, 1, size, size < 0.5);
  }
}

TEST(PaveFront, HollowSphereBothFaces) {
  geom::Model m;
  geom::SphereOptions o;
  o.inner_radius = 1.5;
  m.sphere(3, o);
  for (int s : m.volume_surfaces(1)) expect_whole_sphere_paved("hollow sphere face", m, 0, s, 0.4);
}

TEST(PaveFront, MovedSphere) {  // centre away from the origin: the equator and the mirror follow it
  geom::Model m;
  const int v = m.sphere(1.5);
  m.move({v}, Vec3{4, -2, 7});
  expect_whole_sphere_paved("moved sphere", m, v, 1, 0.2);
}

TEST(PaveFront, MeshVolumeOfHollowSpherePavesBothFacesClosed) {
  // `mesh volume` (the volume parity constraint) with both whole-sphere faces paved
  geom::Model m;
  geom::SphereOptions o;
  o.inner_radius = 1.5;
  const int v = m.sphere(3, o);
  ModelMesh mm;
  MeshSpecs specs;
  specs.default_size = 0.3;
  for (int s : m.volume_surfaces(v)) specs.surfaces[s].scheme = Scheme::Pave;
  auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  ASSERT_EQ(reports.size(), 2u);
  for (const auto& r : reports) {
    EXPECT_EQ(r.scheme_used, Scheme::Pave);
    EXPECT_EQ(r.method, "advancing front");
    EXPECT_EQ(r.quads % 2, 0u);
    EXPECT_GE(r.min_scaled_jacobian, 0.3);
    EXPECT_GE(r.mean_scaled_jacobian, 0.8);
  }
  test::expect_done_when(m, mm, v);
}

TEST(PaveFront, CoarsePentagonsKeepTheBetterOfAdvancingFrontAndIndirect) {
  // the pentagons of a truncated pyramid at size 0.5 have 14 boundary nodes (2-3 per side): the
  // advancing front reaches only min 0.34 / mean 0.65 and 0.26 / 0.75 there (its parity needs a node
  // split); the indirect method's meshes are kept, which meet the issue's figures
  geom::Model m;
  const int v = m.pyramid(4, 5, 3, 1);
  ModelMesh mm;
  MeshSpecs specs;
  specs.volumes[v].size = 0.5;
  auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  int paved = 0;
  for (const auto& r : reports) {
    if (r.scheme_used != Scheme::Pave) continue;
    ++paved;
    EXPECT_GE(r.min_scaled_jacobian, 0.3) << to_string(r);
    EXPECT_GE(r.mean_scaled_jacobian, 0.8) << to_string(r);
  }
  EXPECT_EQ(paved, 2);
  test::expect_done_when(m, mm, v);
}

TEST(PaveFront, StuckLoopFoldedAtAHoleNodeIsSeamed) {
  // the holed top of SurfMeshIntervals.OddSoftLoopOnAPavedFaceIsMadeEven: 3-3-3-5 intervals on a 10x10
  // square (3.3 spacing) around a radius-2 hole with 10: the rows leave an 8-node loop folded at a hole
  // node (34 degrees) where no row, join or closure fits; only a seam at that fixed node closes it.
  // Without it the advancing front failed on every variant.
  geom::Model m;
  const int b = m.brick(10, 10, 4);
  const int c = m.cylinder(6, 2);
  const int v = m.subtract({c}, {b}).front();
  int face = 0;
  for (int s : m.volume_surfaces(v))
    if (m.surface_loops(s).size() == 2 && m.surface_kind(s) == geom::SurfaceKind::Plane) face = s;
  ASSERT_NE(face, 0);
  auto gl = m.surface_loops(face);
  if (gl[0].size() < gl[1].size()) std::swap(gl[0], gl[1]);
  ASSERT_EQ(gl[0].size(), 4u);
  MeshSpecs specs;
  const int soft[4] = {3, 3, 3, 4};
  for (int k = 0; k < 4; ++k) specs.curves[gl[0][k].curve].intervals = soft[k];
  specs.curves[gl[1][0].curve].intervals = 9;
  auto& opt = detail::default_pave_options();
  const double saved = opt.compare_below, saved_mean = opt.compare_mean_below;
  opt.compare_below = opt.compare_mean_below = 0;  // the advancing-front mesh, whatever its quality
  ModelMesh mm;
  mesh_surfaces(m, mm, specs, {face});
  opt.compare_below = saved, opt.compare_mean_below = saved_mean;
  ASSERT_EQ(detail::last_pave_method(face), PaveMethod::AdvancingFront);
  std::size_t boundary = 0;
  for (const auto& loop : gl)
    for (const auto& cu : loop) boundary += curve_intervals(mm, cu.curve);
  Figures f = check_surface(mm, face, [&](const Vec3&) { return m.surface_normal(face, 0, 0); }, boundary);
  EXPECT_EQ(f.inverted, 0u);
  EXPECT_GT(f.min_sj, 0.15);
  std::cout << "stuck holed top (advancing front): " << f.quads << " quads, min SJ " << f.min_sj << ", mean "
            << f.mean_sj << "\n";
}

TEST(PaveFront, WholeSphereWithSchemeAutoIsStillACubedSphere) {
  geom::Model m;
  m.sphere(3);
  ModelMesh mm;
  auto reports = test::mesh_alone(m, mm, 1, Scheme::Auto, 0.6);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].scheme_used, Scheme::Map);
  const std::size_t n = std::lround(std::numbers::pi / 2 * 3 / 0.6);
  EXPECT_EQ(reports[0].quads, 6 * n * n);
}

}  // namespace
}  // namespace hexloom::surfmesh

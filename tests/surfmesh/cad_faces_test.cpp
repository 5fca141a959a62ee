// Faces of real CAD parts (issue 13): each bad case of the corpus (bench/cad/corpus.sh) as a small model.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "detail/surface_crossings.hpp"
#include "detail/surface_domain.hpp"
#include "hexloom/geom/blends.hpp"
#include "hexloom/geom/composite.hpp"
#include "hexloom/surfmesh/composite_auto.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

/// The faces of volume v whose surface kind is k.
std::vector<int> faces_of_kind(const geom::Model& m, int v, geom::SurfaceKind k) {
  std::vector<int> out;
  for (int s : m.volume_surfaces(v))
    if (m.surface_kind(s) == k) out.push_back(s);
  return out;
}

/// Every surface meshed: no inverted quad and min scaled Jacobian at least `min`.
void expect_no_quad_below(const geom::Model& m, const ModelMesh& mm, const std::vector<SurfaceMeshReport>& reports,
                          double min) {
  for (const SurfaceMeshReport& rep : reports) {
    const SurfaceQuality q = surface_quality(m, mm, rep.surface);
    EXPECT_EQ(q.inverted, 0u) << to_string(rep);
    EXPECT_GE(q.min_scaled_jacobian, min) << to_string(rep);
  }
}

TEST(SurfMeshCadFaces, SphericalZoneBetweenTwoCirclesMeshesClosed) {
  // a sphere cut by two parallel planes: the zone's wire runs circle, seam, circle, seam back; the sphere
  // domain drops the seam, and the two circles are its loops (before: "surface 2: loop 1 does not close in the
  // parameter domain", on Gmsh's boolean and primitives demos)
  geom::Model m;
  const int b = m.sphere(1);
  const int box = m.brick(4, 4, 0.8);
  const std::vector<int> r = m.intersect({b, box});
  ASSERT_EQ(r.size(), 1u);
  const int v = r.front();
  const std::vector<int> zone = faces_of_kind(m, v, geom::SurfaceKind::Sphere);
  ASSERT_EQ(zone.size(), 1u);
  ASSERT_EQ(m.surface_loops(zone[0]).size(), 1u) << "one wire through the seam";
  MeshSpecs specs;
  specs.volumes[v].size = 0.25;
  ModelMesh mm;
  mesh_volume_surfaces(m, mm, specs, {v});
  test::expect_done_when(m, mm, v);
  const SurfaceQuality q = surface_quality(m, mm, zone[0]);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GT(q.min_scaled_jacobian, 0.3);
}

/// The curve whose midpoint is p (0 if none).
int curve_at(const geom::Model& m, const Vec3& p) {
  for (int c : m.ids(geom::EntityType::Curve))
    if (norm(m.curve_point_at_length(c, m.curve_length(c) / 2) - p) < 1e-9) return c;
  return 0;
}

/// Mesh the surfaces of volume v at `size auto factor f` (or the given size) and check what the issue asks of each
/// face of a real part: it meshes in under 2 s (the report's seconds), no quad is inverted, the worst scaled
/// Jacobian is at least `min_sj`, and the volume's mesh is closed, even and on the geometry.
void expect_every_face_meshes(const geom::Model& m, int v, std::optional<double> size, double factor, double min_sj,
                              double volume_tol = 0.05) {
  MeshSpecs specs;
  if (size) specs.volumes[v].size = *size;
  else specs.volumes[v].auto_factor = factor;
  ModelMesh mm;
  const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_EQ(reports.size(), m.volume_surfaces(v).size());


  for (const SurfaceMeshReport& r : reports) {
    EXPECT_LT(r.seconds, 2.0) << to_string(r);
    const SurfaceQuality q = surface_quality(m, mm, r.surface);
    EXPECT_EQ(q.inverted, 0u) << to_string(r);
    EXPECT_GE(q.min_scaled_jacobian, min_sj) << to_string(r);
  }
  test::expect_done_when(m, mm, v, volume_tol);
}

// A plate with a 5 x 5 grid of through holes: the top and bottom faces have 25 inner loops each (a bracket's or a
// flange's bolt pattern). Before: at factor 5 the bottom face's advancing front failed ("a 6-node loop cannot be
// closed") and the indirect fallback's quality pass pushed a node 70 units off the plate (three inverted quads, min
// scaled Jacobian -0.38, kept without a word); at factor 2 its first variant cycled to the quad budget (10,000 quads,
// the face 3.5-4.5 s).
TEST(SurfMeshCadFaces, PlateWithTwentyFiveHolesMeshesEveryFaceValid) {
  geom::Model m;
  const int plate = m.brick(20, 20, 1);
  std::vector<int> tools;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const int c = m.cylinder(2, 0.6);
      m.move({c}, {-8.0 + 4 * i, -8.0 + 4 * j, 0});
      tools.push_back(c);
    }
  const std::vector<int> r = m.subtract(tools, {plate});
  ASSERT_EQ(r.size(), 1u);
  for (int s : faces_of_kind(m, r[0], geom::SurfaceKind::Plane))
    if (m.surface_loops(s).size() > 1) EXPECT_EQ(m.surface_loops(s).size(), 26u);
  expect_every_face_meshes(m, r[0], std::nullopt, 5, 0.2);
  expect_every_face_meshes(m, r[0], std::nullopt, 2, 0.2);
}

// A sliver face between two fillets: a 4 x 2.02 x 2 brick whose two long top edges are rounded with radius 1
// leaves a planar top strip 0.02 wide between two quarter cylinders.
TEST(SurfMeshCadFaces, SliverFaceBetweenTwoFilletsMeshes) {
  geom::Model m;
  const int v = m.brick(4, 2.02, 2);
  geom::fillet_curves(m, {curve_at(m, {0, 1.01, 1}), curve_at(m, {0, -1.01, 1})}, 1);
  int sliver = 0;
  for (int s : faces_of_kind(m, v, geom::SurfaceKind::Plane))
    if (std::abs(m.surface_area(s) - 0.08) < 1e-9) sliver = s;
  ASSERT_GT(sliver, 0) << "the 4 x 0.02 strip";
  EXPECT_EQ(faces_of_kind(m, v, geom::SurfaceKind::Cylinder).size(), 2u);
  expect_every_face_meshes(m, v, std::nullopt, 5, 0.2);
  expect_every_face_meshes(m, v, 0.1, 0, 0.2);
}

// An edge much shorter than the size: a 1e-3 chamfer on an edge of a 10-cube meshed at size 1 and at size auto
// factor 5 (a chamfer face 1.4e-3 wide, its end faces with an edge of 1e-3 x sqrt(2)).
TEST(SurfMeshCadFaces, ChamferAThousandTimesNarrowerThanTheSizeMeshes) {
  geom::Model m;
  const int v = m.brick(10, 10, 10);
  geom::chamfer_curves(m, {curve_at(m, {5, 0, 5})}, 1e-3);
  int narrow = 0;
  for (int s : m.volume_surfaces(v))
    if (std::abs(m.surface_area(s) - 10 * 1e-3 * std::sqrt(2.0)) < 1e-9) narrow = s;
  ASSERT_GT(narrow, 0) << "the chamfer face";
  expect_every_face_meshes(m, v, 1.0, 0, 0.2);
  expect_every_face_meshes(m, v, std::nullopt, 5, 0.2);
}

// Periodic faces with a seam and holes: a cylinder (r 3, h 10) cross-drilled through (r 0.8, along y) has one lateral
// face with a seam and two inner loops; scaled by 1.5 along x first, that face is a periodic B-spline.
TEST(SurfMeshCadFaces, SeamFacesWithTwoHolesCylinderAndBSplineMesh) {
  for (const bool bspline : {false, true}) {
    SCOPED_TRACE(bspline ? "B-spline (elliptic) cylinder" : "circular cylinder");
    geom::Model m;
    const int v = m.cylinder(10, 3);
    if (bspline) m.scale({v}, Vec3{1.5, 1, 1}, Vec3{});
    const int bore = m.cylinder(10, 0.8);
    m.rotate({bore}, 90, geom::Axis::X);
    m.subtract({bore}, {v});
    int lateral = 0;
    for (int s : m.volume_surfaces(v))
      if (!m.surface_seams(s).empty() && m.surface_loops(s).size() == 3) lateral = s;
    ASSERT_GT(lateral, 0) << "the drilled lateral face: a seam and two holes";
    EXPECT_EQ(m.surface_kind(lateral), bspline ? geom::SurfaceKind::BSpline : geom::SurfaceKind::Cylinder);
    // at factor 5 the end ellipses (perimeter 23.8) get 8 intervals (2 per quarter turn): a prism on their 8-gons
    // holds 90 % of the volume, and the lateral face's paving follows them (48 quads, 92.4 % of the volume). Until the
    // B-spline face's domain followed its arc length the advancing front failed there and the indirect fallback's
    // 248 smaller quads bulged out to the wall (within 5 %); factor 5's curvature sizing, not the face, sets this.
    expect_every_face_meshes(m, v, std::nullopt, 5, 0.2, bspline ? 0.1 : 0.05);
    expect_every_face_meshes(m, v, std::nullopt, 2, 0.2);
  }
}

/// The curve through p (0 if none).
int curve_through(const geom::Model& m, const Vec3& p) {
  for (int c : m.ids(geom::EntityType::Curve))
    if (m.project_to_curve(c, p).distance < 1e-9) return c;
  return 0;
}

// A stepped shaft with a filleted shoulder, a keyway and chamfered ends (bench/cad/parts/shaft_fillet.jou). At factor
// 2 every face meshes; before, the keyway's opening (a hole of the periodic cylinder face) was placed one period away
// from the outer loop in the domain, so paving's fronts overlapped (413 %) and the indirect fallback meshed the slot
// (nodes 0.19 off the face, 16 edges oppositely oriented). At factor 5 the shoulder left by the fillet is a ring
// 0.25 wide (r 1.25 to 1.5) against a size of about 0.7: paving could not fit a row in it ("pave surface 4: the
// boundary could not be triangulated"); scheme auto now meshes such a thin ring of arcs with the hole scheme (one
// ring of spokes), and every face meshes.
TEST(SurfMeshCadFaces, FilletedShaftMeshesEveryFaceAtFactorsFiveAndTwo) {
  geom::Model m;
  const int v = m.cylinder(6, 1), shoulder = m.cylinder(1, 1.5);
  m.move({shoulder}, {0, 0, -2.5});
  const std::vector<int> u = m.unite({v, shoulder});
  ASSERT_EQ(u.size(), 1u);
  const int part = u[0];
  geom::fillet_curves(m, {curve_through(m, {1, 0, -2})}, 0.25);
  const int key = m.brick(0.4, 0.6, 2.4);
  m.move({key}, {0, 0.8, 1});
  m.subtract({key}, {part});
  geom::chamfer_curves(m, {curve_through(m, {1, 0, 3}), curve_through(m, {1.5, 0, -3})}, 0.1);
  EXPECT_EQ(faces_of_kind(m, part, geom::SurfaceKind::Torus).size(), 1u) << "the shoulder fillet";
  int ring = 0;
  for (int s : faces_of_kind(m, part, geom::SurfaceKind::Plane))
    if (std::abs(m.surface_area(s) - std::numbers::pi * (1.5 * 1.5 - 1.25 * 1.25)) < 1e-6) ring = s;
  ASSERT_GT(ring, 0) << "the shoulder ring r 1.25 .. 1.5";
  MeshSpecs specs;
  specs.volumes[part].auto_factor = 5;
  EXPECT_EQ(auto_scheme(m, specs, ring), Scheme::Hole);
  {
    // factor 5: every face valid, the volume closed and even (its enclosed volume is 8 % short of the part's at
    // 9 intervals around the shaft, so test::expect_done_when's 5 % check is for factor 2)
    ModelMesh mm;
    const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {part});
    EXPECT_EQ(reports.size(), m.volume_surfaces(part).size());
    for (const SurfaceMeshReport& r : reports) {
      const SurfaceQuality q = surface_quality(m, mm, r.surface);
      EXPECT_EQ(q.inverted, 0u) << to_string(r);
      EXPECT_GE(q.min_scaled_jacobian, r.surface == ring ? 0.8 : 0.2) << to_string(r);
      if (r.surface == ring) EXPECT_EQ(r.scheme_used, Scheme::Hole) << to_string(r);
    }
    std::vector<NodeId> l2g;
    const QuadMesh qm = volume_boundary_quads(m, mm, part, l2g);
    EXPECT_TRUE(check_valid(qm, true).empty());
    EXPECT_TRUE(qm.is_closed());
    EXPECT_EQ(qm.num_quads() % 2, 0u);
    EXPECT_LT(test::max_node_distance_to_owner(m, mm, part), 1e-6 * m.model_bbox().diagonal());
  }
  expect_every_face_meshes(m, part, std::nullopt, 2, 0.2);
}

// A thin ring needs smooth loops of arcs: the rim of a shelled box (two rectangles 0.1 apart) is no ring for the hole
// scheme (its spokes skew and fold at the corners where the two loops are divided differently); auto paves it.
TEST(SurfMeshCadFaces, RimOfRectanglesIsNotMeshedAsAThinRing) {
  geom::Model m;
  const int v = m.brick(4, 3, 2), inner = m.brick(3.8, 2.8, 2);
  m.move({inner}, {0, 0, 1});
  m.subtract({inner}, {v});
  int rim = 0;
  for (int s : faces_of_kind(m, v, geom::SurfaceKind::Plane))
    if (m.surface_loops(s).size() == 2) rim = s;
  ASSERT_GT(rim, 0);
  MeshSpecs specs;
  specs.volumes[v].auto_factor = 5;
  EXPECT_EQ(auto_scheme(m, specs, rim), Scheme::Pave);
}

// Gmsh's boolean demo (boolean.geo): a 2.8 cube cut by a sphere of radius 1.75 and drilled by three cylinders of
// radius 0.98 along the axes. Its six faces on the cube are rings 0.07 wide (r 0.98 to 1.05); at factor 5 GLPK's
// branch and bound searched 5 s without finding any interval assignment for the paved loops (though every count
// even is one) and the diagnosis another 5 s, then "interval matching: surface 7 cannot be satisfied". Now the
// search stops after 2 s and the free counts are restricted to even numbers, and the rings mesh with the hole scheme.
TEST(SurfMeshCadFaces, CubeCutBySphereAndThreeCylindersMatchesIntervals) {
  geom::Model m;
  const int cube = m.brick(2.8, 2.8, 2.8), ball = m.sphere(1.75);
  const std::vector<int> body = m.intersect({cube, ball});
  ASSERT_EQ(body.size(), 1u);
  std::vector<int> tools;
  for (int axis = 0; axis < 3; ++axis) {
    const int c = m.cylinder(5.6, 0.98);
    if (axis == 1) m.rotate({c}, 90, geom::Axis::X);
    if (axis == 2) m.rotate({c}, 90, geom::Axis::Y);
    tools.push_back(c);
  }
  const std::vector<int> r = m.subtract(tools, body);
  ASSERT_EQ(r.size(), 1u);
  const int v = r[0];
  MeshSpecs specs;
  specs.volumes[v].auto_factor = 5;
  // with thin-section sizing (the default): the sphere's strips between the holes (0.49 wide) give the rings' outer
  // circles 14 intervals, and the two circles' nodes were then up to half an interval out of line across the 0.07
  // gap (a cylinder's circle starts at 0 degrees, the sphere's at 90): the hole scheme's spokes crossed, paving failed,
  // "pave surface 32: the boundary could not be triangulated". A thin ring's counts are now a multiple of 4 when
  // that lines its circles' nodes up (ring_alignment_multiple)
  EXPECT_GT(specs.thin_section_refine, 1);
  int rings = 0;
  for (int s : faces_of_kind(m, v, geom::SurfaceKind::Plane)) {
    EXPECT_EQ(auto_scheme(m, specs, s), Scheme::Hole) << "surface " << s;
    ++rings;
  }
  EXPECT_EQ(rings, 6);
  ModelMesh mm;
  const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_EQ(reports.size(), m.volume_surfaces(v).size());
  int holes = 0;
  for (const SurfaceMeshReport& rep : reports)
    if (rep.scheme_used == Scheme::Hole) {
      EXPECT_GT(rep.min_scaled_jacobian, 0.9) << to_string(rep);  // spokes straight across the gap (0.975, 0.981)
      ++holes;
    }
  EXPECT_EQ(holes, 6) << "no ring paved instead";
  std::vector<NodeId> l2g;
  const QuadMesh qm = volume_boundary_quads(m, mm, v, l2g);
  EXPECT_TRUE(qm.is_closed());
  EXPECT_EQ(qm.num_quads() % 2, 0u);
  // the sphere face, the whole sphere less six caps, reaches 143 degrees from its axis: it was paved in the
  // azimuthal domain, whose circles of latitude shrink to a quarter there, and came out with inverted quads (min
  // scaled Jacobian -0.815 at factor 5, Gmsh's boolean demo); it is paved in the conformal stereographic domain
  // with a size field now (quads the size asked for on the sphere)
  test::expect_done_when(m, mm, v);
  const std::vector<int> ball_face = faces_of_kind(m, v, geom::SurfaceKind::Sphere);
  ASSERT_EQ(ball_face.size(), 1u);
  const SurfaceQuality q = surface_quality(m, mm, ball_face[0]);
  EXPECT_EQ(q.inverted, 0u);
  // 0.196 with its six loops of 14-16 intervals (0.257 without thin-section sizing, 8 intervals each; 0.501 for the
  // Gmsh-written STEP of the part in the corpus): below the 0.3, open
  EXPECT_GE(q.min_scaled_jacobian, 0.15);
}

// A flange with a bolt circle (bench/cad/parts/flange.jou): a disk r 3, h 0.5, a bore r 1 and four bolt holes r 0.3 on
// a circle of radius 2. At factor 5 the size (1.35) is twice the 0.7 between a hole and the rim or the bore, and the
// faces were paved from a rim of 14 intervals: the advancing front failed in all 5 variants and the indirect fallback
// left an inverted quad (min scaled Jacobian -0.098). Thin-section sizing gives the rim and the bore the gap as their
// size (curve_gap), and every face paves valid.
TEST(SurfMeshCadFaces, FlangeBoltHolesNearTheRimGetThinSectionSizes) {
  geom::Model m;
  const int disk = m.cylinder(0.5, 3);
  std::vector<int> tools{m.cylinder(1, 1)};
  for (const Vec3 at : {Vec3{2, 0, 0}, Vec3{-2, 0, 0}, Vec3{0, 2, 0}, Vec3{0, -2, 0}}) {
    tools.push_back(m.cylinder(1, 0.3));
    m.move({tools.back()}, at);
  }
  const std::vector<int> r = m.subtract(tools, {disk});
  ASSERT_EQ(r.size(), 1u);
  const int v = r[0];
  int rim = 0;
  for (int c : m.ids(geom::EntityType::Curve))
    if (std::abs(m.curve_length(c) - 6 * std::numbers::pi) < 1e-6) rim = c;
  ASSERT_GT(rim, 0);
  EXPECT_NEAR(curve_gap(m, rim), 0.7, 0.02) << "rim to the bolt holes";
  MeshSpecs specs;
  specs.volumes[v].auto_factor = 5;
  ModelMesh none;
  const CurveTarget t = curve_target(m, none, specs, rim);
  EXPECT_GE(t.target, 6 * std::numbers::pi / 0.72);
  EXPECT_GE(t.thin_min, 26);
  MeshSpecs off = specs;
  off.thin_section_refine = 1;
  off.volume_tolerance = 0;  // the chord sizing alone gives the rim 37 (ChordSizing tests)
  EXPECT_LT(curve_target(m, none, off, rim).target, 15) << "without thin sections: the size, 1.35";
  EXPECT_EQ(curve_target(m, none, off, rim).thin_min, 0);
  ModelMesh mm;
  const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_EQ(reports.size(), m.volume_surfaces(v).size());
  expect_no_quad_below(m, mm, reports, 0.3);
  EXPECT_GE(curve_intervals(mm, rim), 26);
  test::expect_done_when(m, mm, v);
}

// A neck between the loops of a wide face (bench/cad/parts/flange_chamfers.jou at factor 5: six bolt holes r 0.25 on a
// circle of radius 2.2 around a hub r 1.6, 0.35 apart, in a face 0.93 wide on average, size 1.54): the gap is under
// size / 4, which thin-section sizing left alone as a sliver's, so the hub circle kept 8 intervals (1.26 each) next to
// the holes' 0.2, paving failed in all five variants and the indirect fallback reached min SJ 0.099. In a face at
// least twice as wide as the gap the size goes down to size / 4: here a plate r 3 with a bore r 1.6 and the six holes
// at factor 9 (size 2.16, limit 0.54: the hub gets 19 intervals, not 8; before, both plate faces had inverted quads).
TEST(SurfMeshCadFaces, BoltHolesNearAHubInAWideFaceRefineTheHubToTheLimit) {
  geom::Model m;
  const int disk = m.cylinder(0.5, 3);
  std::vector<int> tools{m.cylinder(1, 1.6)};
  for (int k = 0; k < 6; ++k) {
    tools.push_back(m.cylinder(1, 0.25));
    m.move({tools.back()}, {2.2 * std::cos(k * std::numbers::pi / 3), 2.2 * std::sin(k * std::numbers::pi / 3), 0});
  }
  const std::vector<int> r = m.subtract(tools, {disk});
  ASSERT_EQ(r.size(), 1u);
  const int v = r[0];
  std::vector<int> hub;
  for (int c : m.ids(geom::EntityType::Curve))
    if (std::abs(m.curve_length(c) - 3.2 * std::numbers::pi) < 1e-6) hub.push_back(c);
  ASSERT_EQ(hub.size(), 2u);
  double width = 0;
  EXPECT_NEAR(curve_gap(m, hub[0], &width), 0.35, 0.02) << "hub to the bolt holes";
  EXPECT_NEAR(width, 2 * (std::numbers::pi * (9 - 2.56 - 6 * 0.0625)) / (2 * std::numbers::pi * (3 + 1.6 + 1.5)), 0.01);
  MeshSpecs specs;
  specs.volumes[v].auto_factor = 9;
  const double size = auto_size(m, 9);
  ASSERT_GT(size / 4, 0.36) << "the gap is under the refinement limit";
  ModelMesh none;
  const CurveTarget t = curve_target(m, none, specs, hub[0]);
  EXPECT_GE(t.target, 3.2 * std::numbers::pi / (size / 4) - 1e-9);
  EXPECT_EQ(t.thin_min, static_cast<int>(std::lround(3.2 * std::numbers::pi / (size / 4))));
  ModelMesh mm;
  const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_EQ(reports.size(), m.volume_surfaces(v).size());
  expect_no_quad_below(m, mm, reports, 0.3);
  EXPECT_GE(curve_intervals(mm, hub[0]), t.thin_min);
  EXPECT_GE(t.thin_min, 18) << "the hub's 10.05 at size " << size << " / 4";
  test::expect_done_when(m, mm, v);
}

// The scaled Jacobian of a coarse quad on a thin tube (Gmsh's pipe demo at factor 5: mapped quads 0.69 long on fillet
// strips of radius 0.02 bent along the pipe): the quad's centroid lies 0.04 off the surface, nearer the tube's axis
// than its radius, so the normal at the centroid's projection pointed anywhere round the tube (min SJ 0.27 and 0.17
// for quads whose corner angles quadcheck.py puts at 0.81 and 0.88). The measure takes the mean of the normals at the
// quad's corners now: one quad on a torus R 1.4, r 0.02, 0.5 rad along the ring and a quarter turn round the tube,
// measured as the independent checker does (about the normal of its diagonals), and the same quad flipped is inverted.
TEST(SurfMeshCadFaces, CoarseQuadOnAThinTubeIsMeasuredAboutTheNormalsAtItsCorners) {
  geom::Model m;
  const int v = m.torus(1.4, 0.02);
  ASSERT_EQ(m.volume_surfaces(v).size(), 1u);
  const int s = m.volume_surfaces(v)[0];
  const geom::UVBox b = m.surface_uv_bounds(s);
  // u along the ring, v round the tube (OCCT's torus), the quad across the outer equator
  const double u0 = b.u0 + 0.1, u1 = u0 + 0.5, dv = 0.25 * std::numbers::pi;
  std::array<Vec3, 4> p{m.surface_point(s, u0, -dv), m.surface_point(s, u1, -dv), m.surface_point(s, u1, dv),
                        m.surface_point(s, u0, dv)};
  const Vec3 diag = cross(p[2] - p[0], p[3] - p[1]);
  if (dot(diag, m.surface_normal(s, u0, 0)) < 0) std::swap(p[1], p[3]);  // counter-clockwise about the normal
  const Vec3 nd = normalized(cross(p[2] - p[0], p[3] - p[1]));
  const double expected = quad_scaled_jacobian_about(p, nd);
  ASSERT_GT(expected, 0.5);
  ModelMesh mm;
  Quad q;
  for (int k = 0; k < 4; ++k) q[k] = mm.add_node(p[k], GeomRef::surface(s));
  mm.surface_quads[s] = {q};
  const SurfaceQuality good = surface_quality(m, mm, s);
  EXPECT_NEAR(good.min_scaled_jacobian, expected, 0.05);
  EXPECT_EQ(good.inverted, 0u);
  mm.surface_quads[s] = {Quad{q[0], q[3], q[2], q[1]}};
  const SurfaceQuality flipped = surface_quality(m, mm, s);
  EXPECT_NEAR(flipped.min_scaled_jacobian, -expected, 0.05);
  EXPECT_EQ(flipped.inverted, 1u);
}

// The domain of a composite surface that is not flat (a plane and a fillet, projected to their mean plane): a 2-D
// point goes back to the point of the members that projects onto it. The lift was a plain fixed-point iteration whose
// error shrinks by sin^2 of the tilt per step, run to 1e-12 though the projection is good to 1e-7 (always 20
// projections onto every member: 5-7 s per face on Gmsh's pipe demo); it is a Broyden-corrected iteration stopping at
// 1e-9 of the extent now. Every lifted point is on a member and projects back onto the 2-D point.
TEST(SurfMeshCadFaces, CompositeOfAPlaneAndAFilletLiftsItsDomainPointsOntoTheMembers) {
  geom::Model m;
  const int v = m.brick(4, 3, 2);
  int edge = 0;  // the curve between the +z and +y faces
  for (int c : m.volume_curves(v)) {
    const Vec3 mid = m.curve_point_at_length(c, m.curve_length(c) / 2);
    if (std::abs(mid.z - 1) < 1e-9 && std::abs(mid.y - 1.5) < 1e-9) edge = c;
  }
  ASSERT_GT(edge, 0);
  geom::fillet_curves(m, {edge}, 0.8);
  std::vector<int> members;
  for (int s : m.volume_surfaces(v)) {
    const geom::SurfaceKind k = m.surface_kind(s);
    const Vec3 c = m.surface_interior_point(s).point;
    if (k == geom::SurfaceKind::Cylinder || (k == geom::SurfaceKind::Plane && std::abs(c.z - 1) < 1e-9)) members.push_back(s);
  }
  ASSERT_EQ(members.size(), 2u);
  const int cs = geom::composite_surfaces(m, members);
  ASSERT_FALSE(geom::composite_planar(m, cs));
  const detail::SurfaceDomain dom(m, cs);
  ASSERT_TRUE(dom.projected());
  int lifted = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const double a = 0.3 * i, b = 0.3 * j;
      const Vec3 guess = m.surface_interior_point(members[0]).point + Vec3{a, b, 0};
      const detail::Vec2 q = dom.to2d(m.project_to_surface(cs, guess).point);
      const Vec3 p = dom.to3d(q);
      EXPECT_LT(m.project_to_surface(cs, p).distance, 1e-7);
      EXPECT_LT(detail::norm(dom.to2d(p) - q), 1e-7) << a << " " << b;
      ++lifted;
    }
  EXPECT_EQ(lifted, 169);
}

// The chamfer of a hex nut (component8.step): a hexagonal prism cut by a cone through its inscribed circle leaves a
// cone face at each corner with three sides, the top arc and two hyperbolas that meet the arc tangentially at the
// middles of the flanks (corners of 0 degrees, where no quad is better than flat). Paving failed there and the
// indirect method's mesh had inverted quads (component8 at factor 2: -0.054; this nut at factor 5: -0.152 on the two
// halves the cone's seam cuts, at factor 3: -0.063). The automatic pass takes a face with a corner under 5 degrees
// for a sliver up to 3/4 of its size wide: no inverted quad at factors 5, 3 and 2.
TEST(SurfMeshCadFaces, ChamferedHexNutCornerFacesHaveNoInvertedQuads) {
  for (const double factor : {5.0, 3.0, 2.0}) {
    geom::Model m;
    const int hex = m.prism(2, 6, 1), cone = m.frustum(2, 1.5, std::sqrt(3.0) / 2);
    const std::vector<int> r = m.intersect({hex, cone});
    ASSERT_EQ(r.size(), 1u);
    const int v = r[0];
    const std::vector<int> corners = faces_of_kind(m, v, geom::SurfaceKind::Cone);
    ASSERT_EQ(corners.size(), 7u) << "six corners, one cut by the seam";
    for (int s : corners) ASSERT_EQ(m.surface_curves(s).size(), 3u) << "surface " << s;
    MeshSpecs specs;
    specs.volumes[v].auto_factor = factor;
    ModelMesh mm;
    const std::vector<AutoComposite> made = auto_composite(m, mm, specs, m.volume_surfaces(v));
    int cusps = 0;
    for (const AutoComposite& c : made) cusps += c.message.find("with a corner under 5 degrees") != std::string::npos;
    const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
    test::expect_done_when(m, mm, v);
    for (const SurfaceMeshReport& rep : reports) {
      const SurfaceQuality q = surface_quality(m, mm, rep.surface);
      EXPECT_EQ(q.inverted, 0u) << "factor " << factor << ": " << to_string(rep);
      EXPECT_GT(q.min_scaled_jacobian, 0.0) << "factor " << factor << ": " << to_string(rep);
    }
    if (factor > 2.5) EXPECT_GT(cusps, 0) << "factor " << factor;
  }
}

TEST(SurfMeshCadFaces, PyramidTipInsideACylinderIsMeshedWithoutCrossingFaces) {
  // Gmsh's boolean demo simple4: a cylinder of radius 0.2 through a pyramid's apex; the piece above the pyramid has
  // four plane faces rising 63 degrees to the apex, 27 degrees from the cylinder wall at the rim. Before: at sizes
  // 0.3 and 0.2 quads of the cylinder face closed three rim nodes each; the rim lies in a plane face's plane, so
  // such a quad's triangle of rim nodes lay on that face's quads (folded onto them about a rim edge, less than 1
  // degree apart; the demo's STEP file at factor 5 also had a rim node in two quads only), and the fill's tet mesher
  // refused the volume's surface ("too many attempts"; on the demo's file "the boundary mesh is overlapping"). The
  // faces that cross are meshed again with twice the intervals on the curves through the crossing quads.
  geom::Model m;
  const int pyr = m.pyramid(1, 4, std::sqrt(0.5), 0);
  m.rotate({pyr}, 45, geom::Axis::Z);
  const int cyl = m.cylinder(2, 0.2);
  const std::vector<int> pieces = m.subtract({pyr}, {cyl});
  int v = 0;
  for (int p : pieces)
    if (m.volume_surfaces(p).size() == 6) v = p;  // the tip piece: 4 plane faces, the top, the cylinder
  ASSERT_NE(v, 0);
  for (double size : {0.3, 0.2}) {
    MeshSpecs specs;
    specs.volumes[v].size = size;
    ModelMesh mm;
    const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
    test::expect_done_when(m, mm, v);
    EXPECT_TRUE(detail::volume_surface_crossings(m, mm, v).empty()) << "size " << size;
    expect_no_quad_below(m, mm, reports, 0.3);
  }
}

TEST(SurfMeshCadFaces, CrossingQuadsOfAVolumeAreFoundAndNeighboursAreNot) {
  // quads laid by hand on the faces of a brick's volume (the check reads only the volume's surfaces and the nodes)
  geom::Model m;
  const int v = m.brick(1, 1, 1);
  const std::vector<int> f = m.volume_surfaces(v);
  ASSERT_GE(f.size(), 3u);
  ModelMesh mm;
  const GeomRef on_face = GeomRef::surface(f[0]);
  auto node = [&](double x, double y, double z, GeomRef owner) { return mm.add_node({x, y, z}, owner); };
  const NodeId a = node(0, 0, 0, on_face), b = node(1, 0, 0, on_face), c = node(1, 1, 0, on_face),
               d = node(0, 1, 0, on_face);
  mm.surface_quads[f[0]] = {{a, b, c, d}};
  // a neighbour across edge b-c, at 90 degrees: no crossing
  const NodeId e = node(1, 0, 1, on_face), g = node(1, 1, 1, on_face);
  mm.surface_quads[f[1]] = {{b, e, g, c}};
  EXPECT_TRUE(detail::volume_surface_crossings(m, mm, v).empty());
  // a quad standing through the middle of the first one: one crossing, at its edge's point in the plane z = 0
  const NodeId p = node(0.4, 0.5, -0.5, on_face), q = node(0.6, 0.5, -0.5, on_face), r = node(0.6, 0.5, 0.5, on_face),
               t = node(0.4, 0.5, 0.5, on_face);
  mm.surface_quads[f[2]] = {{p, q, r, t}};
  std::vector<detail::QuadCrossing> x = detail::volume_surface_crossings(m, mm, v);
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(std::min(x[0].surface_a, x[0].surface_b), std::min(f[0], f[2]));
  EXPECT_NEAR(x[0].at.z, 0, 1e-12);
  EXPECT_NEAR(x[0].at.y, 0.5, 1e-12);
  // two quads sharing two edges a-b, b-c (b in these two only), folded onto each other: found when b is a curve's
  // node, not when b is a geometric vertex's (no refinement changes that)
  for (int dim : {1, 0}) {
    ModelMesh m2;
    const GeomRef mid = dim == 1 ? GeomRef::curve(1) : GeomRef::vertex(1);
    const NodeId a2 = m2.add_node({0, 0, 0}, GeomRef::curve(1)), b2 = m2.add_node({1, 0, 0}, mid),
                 c2 = m2.add_node({1, 1, 0}, GeomRef::curve(1)), d2 = m2.add_node({0, 1, 0.1}, on_face),
                 e2 = m2.add_node({0.2, 0.9, 0.5}, on_face);
    m2.surface_quads[f[0]] = {{a2, b2, c2, d2}};
    m2.surface_quads[f[1]] = {{c2, b2, a2, e2}};
    EXPECT_EQ(detail::volume_surface_crossings(m, m2, v).size(), dim == 1 ? 1u : 0u) << "middle node dim " << dim;
  }
}

// A large oblique quad among 400 small ones: its box would fill 80 x 80 x 40 grid cells of the mean edge (a coarse face
// beside fine fillets; a box ten times wider would fill 10^8); it is tested against every quad instead, and its
// crossing with the small quad standing through it is found.
TEST(SurfMeshCadFaces, AQuadFarLargerThanTheMeanEdgeIsTestedOutsideTheGrid) {
  // quads laid by hand on the faces of a brick's volume (the check reads only the volume's surfaces and the nodes)
  geom::Model m;
  const int v = m.brick(1, 1, 1);
  const std::vector<int> f = m.volume_surfaces(v);
  ASSERT_GE(f.size(), 3u);
  ModelMesh mm;
  const GeomRef on_face = GeomRef::surface(f[0]);
  auto node = [&](double x, double y, double z) { return mm.add_node({x, y, z}, on_face); };
  // 400 small quads of edge 0.01 in a row far from the big one (they set the mean edge, hence the grid's cell)
  std::vector<Quad> small;
  for (int i = 0; i < 400; ++i) {
    const double x0 = 10 + 0.02 * i;
    small.push_back({node(x0, 0, 0), node(x0 + 0.01, 0, 0), node(x0 + 0.01, 0.01, 0), node(x0, 0.01, 0)});
  }
  // one standing through the big quad's middle
  small.push_back({node(0.45, 0.5, -0.005), node(0.46, 0.5, -0.005), node(0.46, 0.5, 0.005), node(0.45, 0.5, 0.005)});
  mm.surface_quads[f[1]] = small;
  // the big quad: the unit square tilted out of every axis plane (z = 0.3 x - 0.2 y)
  mm.surface_quads[f[0]] = {{node(0, 0, 0), node(1, 0, 0.3), node(1, 1, 0.1), node(0, 1, -0.2)}};
  // move the standing quad onto the big quad's plane at (0.455, 0.5): z = 0.3 * 0.455 - 0.2 * 0.5 = 0.0365
  for (NodeId n : small.back()) {
    Vec3 p = mm.position(n);
    p.z += 0.0365;
    mm.set_position(n, p);
  }
  std::size_t outside = 0;
  const std::vector<detail::QuadCrossing> x = detail::volume_surface_crossings(m, mm, v, 16, &outside);
  EXPECT_EQ(outside, 1u);  // the big quad (80 x 80 x 40 cells of the mean edge)
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(std::min(x[0].surface_a, x[0].surface_b), std::min(f[0], f[1]));
  EXPECT_NEAR(x[0].at.y, 0.5, 1e-9);
  EXPECT_NEAR(x[0].at.z, 0.3 * x[0].at.x - 0.2 * x[0].at.y, 1e-9);
}

/// Over the quads of surface s: the largest ratio of a quad's longest edge to its shortest (in 3-D).
double max_edge_ratio(const ModelMesh& mm, int s) {
  double worst = 1;
  for (const Quad& q : mm.surface_quads.at(s)) {
    double lo = 1e300, hi = 0;
    for (int k = 0; k < 4; ++k) {
      const double l = norm(mm.position(q[(k + 1) % 4]) - mm.position(q[k]));
      lo = std::min(lo, l), hi = std::max(hi, l);
    }
    worst = std::max(worst, hi / std::max(lo, 1e-300));
  }
  return worst;
}

TEST(SurfMeshCadFaces, PavedStretchedCylinderFollowsTheArcLengthOfItsParameters) {
  // a cylinder of radius 1 scaled 6 times along x: its side is a periodic B-spline whose u is still the angle, so
  // the parameter speed runs from 1 (at the ends of the long axis) to 6 (along the flat sides). Paved in (u, v)
  // scaled at the face's centre (speed 1 there), the boundary's 2-D edges were 6 times shorter on the flat sides than
  // at the ends; at size 0.5 the advancing front failed in all variants ("no progress") and the indirect method made
  // 1574 quads, min SJ 0.158, edge ratio 14.2. In the domain whose u is the arc length averaged over the face: 400
  // quads, min SJ 0.97, edge ratio 1.06.
  geom::Model m;
  const int v = m.cylinder(4, 1);
  m.scale({v}, Vec3{6, 1, 1}, Vec3{});
  std::vector<int> side;  // the caps are B-splines too
  for (int s : faces_of_kind(m, v, geom::SurfaceKind::BSpline))
    if (m.surface_u_periodic(s)) side.push_back(s);
  ASSERT_EQ(side.size(), 1u);
  const detail::SurfaceDomain dom(m, side[0]);
  EXPECT_TRUE(dom.u_metric());
  EXPECT_FALSE(dom.v_metric()) << "v (along the axis) is uniform";
  EXPECT_NEAR(dom.u_period_2d(), 4 * std::comp_ellint_2(std::sqrt(1 - 1.0 / 36)) * 6, 0.01 * dom.u_period_2d())
      << "the period is the ellipse's perimeter";
  MeshSpecs specs;
  specs.volumes[v].size = 0.5;
  specs.surfaces[side[0]].scheme = Scheme::Pave;
  ModelMesh mm;
  const std::vector<SurfaceMeshReport> reports = mesh_volume_surfaces(m, mm, specs, {v});
  test::expect_done_when(m, mm, v);
  expect_no_quad_below(m, mm, reports, 0.3);
  const double ratio = max_edge_ratio(mm, side[0]);
  const SurfaceQuality q = surface_quality(m, mm, side[0]);
  std::cout << "stretched cylinder side: " << q.quads << " quads, min SJ " << q.min_scaled_jacobian << ", mean "
            << q.mean_scaled_jacobian << ", max edge ratio " << ratio << "\n";
  EXPECT_LT(ratio, 2.5);
  EXPECT_GE(q.min_scaled_jacobian, 0.5);
}

}  // namespace
}  // namespace hexloom::surfmesh

// Webcut, imprint, merge, unmerge.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

static std::vector<int> shared_surfaces(const Model& m) {
  std::vector<int> out;
  for (int s : m.ids(EntityType::Surface))
    if (m.surface_volumes(s).size() > 1) out.push_back(s);
  return out;
}

TEST(GeomWebcut, BrickXplaneImprintMergeSharesOneSurface) {
  Model m;
  m.brick(10, 10, 10);
  auto r = m.webcut({1}, Plane::axis_plane(Axis::X, 1), {.imprint = true, .merge = true});
  ASSERT_EQ(r, (std::vector<int>{1, 2}));
  EXPECT_TRUE(rel_near(m.volume_measure(1), 400));  // positive side keeps the id
  EXPECT_TRUE(rel_near(m.volume_measure(2), 600));
  EXPECT_NE(m.volume_body(1), m.volume_body(2));
  auto sh = shared_surfaces(m);
  ASSERT_EQ(sh.size(), 1u);
  int s = sh[0];
  EXPECT_EQ(m.surface_volumes(s), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.surface_sense(s, 1) * m.surface_sense(s, 2), -1);
  EXPECT_NEAR(m.bbox(EntityType::Surface, s).center().x, 1, 1e-9);
  // shared curves and vertices too: the cut face's 4 curves and 4 vertices are single ids
  // (each is on the cut face and on the two halves of a split side face)
  for (int c : m.surface_curves(s)) EXPECT_EQ(m.curve_surfaces(c).size(), 3u) << "curve " << c;
  EXPECT_EQ(m.count(EntityType::Surface), 11);
  EXPECT_EQ(m.count(EntityType::Curve), 20);
  EXPECT_EQ(m.count(EntityType::Vertex), 12);
  // the sense-corrected normals point out of each volume
  Projection ip = m.surface_interior_point(s);
  EXPECT_LT(m.surface_normal_out_of(s, 1, ip.u, ip.v).x, -0.99);
  EXPECT_GT(m.surface_normal_out_of(s, 2, ip.u, ip.v).x, 0.99);
  m.compress_ids();
  expect_valid(m);
}

TEST(GeomWebcut, NoMergeKeepsTwoSurfaces) {
  Model m;
  m.brick(10, 10, 10);
  m.webcut({1}, Plane::axis_plane(Axis::X, 1));
  EXPECT_TRUE(shared_surfaces(m).empty());
  EXPECT_EQ(m.count(EntityType::Surface), 12);
  EXPECT_EQ(m.merge_all(), 1);
  EXPECT_EQ(shared_surfaces(m).size(), 1u);
  m.unmerge_all();
  EXPECT_TRUE(shared_surfaces(m).empty());
  expect_valid(m);
}

TEST(GeomWebcut, RotatedAndGeneralPlanes) {
  Model m;
  m.brick(2, 2, 2);
  // yplane rotated 45 about z: the diagonal plane x = y
  auto r = m.webcut({1}, Plane::axis_plane(Axis::Y, 0).rotated(45, Axis::Z), {.merge = true});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(rel_near(m.volume_measure(1), 4));
  EXPECT_TRUE(rel_near(m.volume_measure(2), 4));
  int c = m.cylinder(4, 1);
  auto g = m.webcut({c}, Plane::general({0, 0, 1}, 1));
  ASSERT_EQ(g.size(), 2u);
  EXPECT_TRUE(rel_near(m.volume_measure(c), M_PI));       // z in [1,2]: positive side
  EXPECT_TRUE(rel_near(m.volume_measure(g[1]), 3 * M_PI));
  auto miss = m.webcut({c}, Plane::through({0, 0, 50}, {0, 0, 1}));
  EXPECT_EQ(miss, std::vector<int>{c});
  expect_valid(m);
}

TEST(GeomImprint, TouchingBricksImprintThenMerge) {
  Model m;
  int a = m.brick(4, 4, 4), b = m.brick(2, 2, 2);
  m.move({b}, {3, 0, 0});  // b's -x face lies inside a's +x face
  EXPECT_EQ(m.merge_all(), 0);  // not imprinted: faces differ, nothing merges (as CUBIT)
  m.imprint_all();
  EXPECT_EQ(m.volume_surfaces(a).size(), 7u);  // +x face split in two
  EXPECT_EQ(m.merge({a, b}), 1);
  auto sh = shared_surfaces(m);
  ASSERT_EQ(sh.size(), 1u);
  EXPECT_TRUE(rel_near(m.surface_area(sh[0]), 4));
  // imprint again keeps the merge
  m.imprint({a, b});
  EXPECT_EQ(shared_surfaces(m).size(), 1u);
  EXPECT_THROW(m.set_merge_tolerance(-1), GeometryError);
  m.set_merge_tolerance(1e-9);
  EXPECT_DOUBLE_EQ(m.merge_tolerance(), 1e-6);
  expect_valid(m);
}

TEST(GeomImprint, OverlappingVolumesAreAnError) {
  Model m;
  m.brick(2, 2, 2);
  m.brick(2, 2, 2);
  m.move({2}, {1, 0, 0});
  EXPECT_THROW(m.imprint_all(), GeometryError);
  expect_valid(m);
}

TEST(GeomImprint, CylinderInBrickHoleMerges) {
  Model m;
  int b = m.brick(10, 10, 10);
  int c = m.cylinder(10, 2);
  m.subtract({c}, {b}, {.keep_tool = true});
  m.imprint({b, c});
  EXPECT_EQ(m.merge({b, c}), 1);
  auto sh = shared_surfaces(m);
  ASSERT_EQ(sh.size(), 1u);
  EXPECT_EQ(m.surface_kind(sh[0]), SurfaceKind::Cylinder);
  EXPECT_EQ(m.surface_sense(sh[0], b) * m.surface_sense(sh[0], c), -1);
  // the two circles are shared as well: hole face, brick cap (annulus), cylinder cap
  int shared_curves = 0;
  for (int cv : m.ids(EntityType::Curve)) shared_curves += m.curve_surfaces(cv).size() == 3;
  EXPECT_EQ(shared_curves, 2);
  expect_valid(m);
}

TEST(GeomWebcut, CylinderToolAndPlaneOfSurfaceAndThreePoints) {
  Model m;
  m.brick(10, 10, 10);
  auto r = m.webcut_cylinder({1}, 2, {0, 0, 1}, {}, {.imprint = false, .merge = true});
  ASSERT_EQ(r, (std::vector<int>{1, 2}));
  EXPECT_TRUE(rel_near(m.volume_measure(1), 1000 - M_PI * 40));  // outside keeps the id
  EXPECT_TRUE(rel_near(m.volume_measure(2), M_PI * 40));
  int shared = 0;
  for (int s : m.ids(EntityType::Surface)) shared += m.surface_volumes(s).size() == 2;
  EXPECT_EQ(shared, 1);
  // plane of surface 8 (the +z piece of volume 1 at z = 5: the cut face is 7, the split caps 8 and 9, R8/R10)
  EXPECT_FALSE(m.exists(EntityType::Surface, 1));
  auto pl = m.surface_plane(8);
  ASSERT_TRUE(pl.has_value());
  EXPECT_NEAR(pl->normal.z, 1, 1e-12);
  EXPECT_NEAR(pl->point.z, 5, 1e-12);
  int cyl_face = 0;
  for (int s : m.volume_surfaces(2))
    if (m.surface_kind(s) == SurfaceKind::Cylinder) cyl_face = s;
  EXPECT_FALSE(m.surface_plane(cyl_face).has_value());
  Plane p3 = Plane::from_points({0, 0, 1}, {1, 0, 1}, {0, 1, 1});
  EXPECT_NEAR(p3.normal.z, 1, 1e-12);
  auto w = m.webcut({2}, p3);
  EXPECT_EQ(w.size(), 2u);
  EXPECT_TRUE(rel_near(m.volume_measure(2), M_PI * 4 * 4));  // z in [1,5]
  expect_valid(m);
}

TEST(GeomPrimitivesExtra, SphereDeleteRemovesThePortion) {
  Model m;
  int v = m.sphere(1, {.x = 1, .y = 1, .z = 1, .delete_portion = true});
  EXPECT_TRUE(rel_near(m.volume_measure(v), 4.0 / 3 * M_PI * 7 / 8));
  expect_valid(m);
}

TEST(GeomMerge, GridOfBricksSharesEveryInteriorFace) {
  Model m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        int v = m.brick(1, 1, 1);
        m.move({v}, {double(i), double(j), double(k)});
      }
  m.imprint_all();
  EXPECT_EQ(m.merge_all(), 54);
  EXPECT_EQ(shared_surfaces(m).size(), 54u);
  EXPECT_EQ(m.count(EntityType::Surface), 27 * 6 - 54);
  EXPECT_EQ(m.count(EntityType::Vertex), 64);  // a 4x4x4 lattice of points
  EXPECT_EQ(m.count(EntityType::Curve), 3 * 4 * 4 * 3);
  // the centre brick (volume 14) shares all six faces
  for (int s : m.volume_surfaces(14)) EXPECT_EQ(m.surface_volumes(s).size(), 2u);
  m.compress_ids();
  expect_valid(m);
}

TEST(GeomWebcut, CutThroughTheSeamMakesItAVisibleCurve) {
  Model m;
  int c = m.cylinder(10, 2);
  auto r = m.webcut({c}, Plane::axis_plane(Axis::Y, 0), {.imprint = false, .merge = true});
  ASSERT_EQ(r.size(), 2u);
  for (int v : r) {
    EXPECT_TRUE(rel_near(m.volume_measure(v), M_PI * 4 * 10 / 2));
    EXPECT_EQ(m.volume_surfaces(v).size(), 4u);
    EXPECT_EQ(m.volume_curves(v).size(), 6u);
    EXPECT_EQ(m.volume_vertices(v).size(), 4u);
    for (int s : m.volume_surfaces(v)) EXPECT_TRUE(m.surface_seams(s).empty()) << "surface " << s;
  }
  EXPECT_EQ(shared_surfaces(m).size(), 1u);
  // the old seam line x = 2, y = 0 is now an ordinary (positive id) curve shared by both halves
  int seam_line = 0;
  for (int cv : m.ids(EntityType::Curve)) {
    BBox b = m.bbox(EntityType::Curve, cv);
    if (m.curve_kind(cv) == CurveKind::Line && std::abs(b.lo.x - 2) < 1e-9 && std::abs(b.hi.x - 2) < 1e-9) seam_line = cv;
  }
  ASSERT_GT(seam_line, 0);
  EXPECT_EQ(m.curve_surfaces(seam_line).size(), 3u);
  expect_valid(m);
}

TEST(GeomMerge, OperationsOnMergedVolumes) {
  {  // unite the two merged halves back into one brick
    Model m;
    m.brick(10, 10, 10);
    m.webcut({1}, Plane::axis_plane(Axis::X, 1), {.imprint = true, .merge = true});
    auto u = m.unite({1, 2});
    ASSERT_EQ(u.size(), 1u);
    EXPECT_TRUE(rel_near(m.volume_measure(u[0]), 1000));
    EXPECT_EQ(m.volume_surfaces(u[0]).size(), 6u);
    EXPECT_EQ(m.count(EntityType::Surface), 6);
    expect_valid(m);
  }
  {  // deleting one of two merged volumes leaves the other with the shared ids
    Model m;
    m.brick(10, 10, 10);
    m.webcut({1}, Plane::axis_plane(Axis::X, 1), {.imprint = true, .merge = true});
    int shared = shared_surfaces(m).at(0);
    m.delete_volumes({2});
    EXPECT_TRUE(m.exists(EntityType::Surface, shared));
    EXPECT_EQ(m.surface_volumes(shared), std::vector<int>{1});
    EXPECT_EQ(m.surface_sense(shared, 1), 1);  // representative is now volume 1's face
    EXPECT_EQ(m.count(EntityType::Surface), 6);
    EXPECT_EQ(m.count(EntityType::Curve), 12);
    expect_valid(m);
  }
  {  // subtracting a hole from one merged half keeps the merge with the untouched interface
    Model m;
    m.brick(10, 10, 10);
    m.webcut({1}, Plane::axis_plane(Axis::X, 0), {.imprint = true, .merge = true});
    int shared = shared_surfaces(m).at(0);
    int c = m.cylinder(20, 1);
    m.move({c}, {3, 0, 0});
    m.subtract({c}, {1});  // hole in the x > 0 half only
    EXPECT_EQ(m.surface_volumes(shared), (std::vector<int>{1, 2}));
    EXPECT_TRUE(rel_near(m.volume_measure(1), 500 - M_PI * 10));
    expect_valid(m);
  }
}

TEST(GeomMerge, MergeListedSurfacesAndMergeOff) {
  Model m;
  for (int i = 0; i < 3; ++i) {
    int v = m.brick(1, 1, 1);
    m.move({v}, {double(i), 0, 0});
  }
  // interfaces: volume 1 +x (surface 6) with volume 2 -x (10); volume 2 +x (12) with volume 3 -x (16)
  EXPECT_EQ(m.merge_entities(EntityType::Surface, {6}), 1);
  EXPECT_EQ(m.surface_volumes(6), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.surface_volumes(12).size(), 1u);  // not listed: not merged
  for (int c : m.surface_curves(6)) EXPECT_EQ(m.curve_surfaces(c).size(), 3u);  // children merged too (6 + a side of each)
  m.set_mergeable(EntityType::Surface, {12}, false);
  EXPECT_EQ(m.merge_all(), 0);
  EXPECT_EQ(m.surface_volumes(12).size(), 1u);
  m.set_mergeable(EntityType::Surface, {12}, true);
  EXPECT_EQ(m.merge_all(), 1);
  EXPECT_EQ(m.surface_volumes(12), (std::vector<int>{2, 3}));
  EXPECT_THROW(m.merge_entities(EntityType::Surface, {99}), GeometryError);
  expect_valid(m);
}

TEST(GeomWebcut, SmallModelsLikePeridigm) {
  Model m;
  m.brick(0.036, 0.01, 0.01);  // create brick x 0.036 y 0.01 z 0.01
  m.webcut({1}, Plane::axis_plane(Axis::X, 0.003), {.imprint = true, .merge = true});
  m.webcut({1, 2}, Plane::axis_plane(Axis::X, -0.003), {.imprint = true, .merge = true});
  EXPECT_EQ(m.count(EntityType::Volume), 3);
  EXPECT_EQ(shared_surfaces(m).size(), 2u);
  double total = 0;
  for (int v : m.ids(EntityType::Volume)) total += m.volume_measure(v);
  EXPECT_TRUE(rel_near(total, 0.036 * 0.01 * 0.01, 1e-9));
  m.move({2}, {0, 0, 0.02}, {.copy = false, .include_merged = true});
  EXPECT_EQ(shared_surfaces(m).size(), 2u);
  m.compress_ids();
  expect_valid(m);
}

TEST(GeomWebcut, DiagonalSliverFacesStillHaveInteriorPointsAndMerge) {
  Model m;
  m.brick(10, 10, 10);
  m.webcut({1}, Plane::through({0, 0, 0}, {1, -1, 0}), {.imprint = false, .merge = true});
  m.webcut({1, 2}, Plane::through({0.001, 0, 0}, {1, -1, 0}), {.imprint = true, .merge = true});
  ASSERT_EQ(m.count(EntityType::Volume), 3);
  int sliver = 0;
  for (int v : m.ids(EntityType::Volume))
    if (m.volume_measure(v) < 1) sliver = v;
  ASSERT_NE(sliver, 0);
  EXPECT_TRUE(rel_near(m.volume_measure(sliver), 0.001 / std::sqrt(2.0) * std::sqrt(200.0) * 10, 1e-3));
  for (int s : m.volume_surfaces(sliver)) {
    Projection ip = m.surface_interior_point(s);
    EXPECT_EQ(m.classify_uv(s, ip.u, ip.v), PointClass::In) << "surface " << s;
  }
  EXPECT_EQ(shared_surfaces(m).size(), 2u);
  expect_valid(m);
}

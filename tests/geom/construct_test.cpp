// Bottom-up geometry (hexloom/geom/construct.hpp): free vertices and curves, sheet surfaces, volumes from
// surfaces, deletion of free entities. Lengths, areas and volumes against analytic values; ids and counts.
#include <gtest/gtest.h>

#include <cmath>

#include "geom_test_util.hpp"
#include "hexloom/geom/construct.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

/// The unit square in z = 0 from four vertices and four lines: vertices 1-4, curves 1-4.
void unit_square(Model& m) {
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {1, 1, 0});
  create_vertex(m, {0, 1, 0});
  for (int i = 1; i <= 4; ++i) create_line(m, i, i % 4 + 1);
}

}  // namespace

TEST(GeomConstruct, FreeVerticesGetConsecutiveIds) {
  Model m;
  EXPECT_EQ(create_vertex(m, {1, 2, 3}), 1);
  EXPECT_EQ(create_vertex(m, {-1, 0, 0}), 2);
  EXPECT_EQ(m.count(EntityType::Vertex), 2);
  EXPECT_EQ(m.count(EntityType::Volume), 0);
  EXPECT_EQ(m.count(EntityType::Body), 0);
  EXPECT_NEAR(distance(m.vertex_position(1), {1, 2, 3}), 0, 1e-12);
  EXPECT_TRUE(is_free(m, EntityType::Vertex, 1));
  EXPECT_EQ(m.last_id(EntityType::Vertex), 2);
  expect_valid(m);
}

TEST(GeomConstruct, LinesShareTheFreeVerticesTheyJoin) {
  Model m;
  unit_square(m);
  EXPECT_EQ(m.count(EntityType::Vertex), 4);  // consumed, not copied
  EXPECT_EQ(m.count(EntityType::Curve), 4);
  for (int c = 1; c <= 4; ++c) {
    EXPECT_TRUE(rel_near(m.curve_length(c), 1.0)) << "curve " << c;
    auto v = m.curve_vertices(c);
    EXPECT_EQ(v[0], c);
    EXPECT_EQ(v[1], c % 4 + 1);
    EXPECT_TRUE(is_free(m, EntityType::Curve, c));
  }
  EXPECT_EQ(m.vertex_curves(2), (std::vector<int>{1, 2}));
  expect_valid(m);
}

TEST(GeomConstruct, LineErrors) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {0, 0, 0});
  EXPECT_NE(error_of([&] { create_line(m, 1, 2); }).find("coincide"), std::string::npos);
  EXPECT_NE(error_of([&] { create_line(m, 1, 7); }).find("vertex 7 does not exist"), std::string::npos);
  EXPECT_EQ(m.count(EntityType::Curve), 0);
  expect_valid(m);
}

TEST(GeomConstruct, ArcThroughThreeVertices) {
  Model m;
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {0, 1, 0});
  create_vertex(m, {-1, 0, 0});
  EXPECT_EQ(create_arc_three(m, 1, 2, 3, false), 1);
  EXPECT_TRUE(rel_near(m.curve_length(1), M_PI));
  EXPECT_EQ(m.curve_vertices(1), (std::array<int, 2>{1, 3}));
  EXPECT_EQ(m.curve_kind(1), CurveKind::Circle);
  EXPECT_TRUE(is_free(m, EntityType::Vertex, 2));  // the middle vertex stays a free vertex
  // the full circle through the same points starts and ends at vertex 1... made from new points
  create_vertex(m, {2, 0, 5});
  create_vertex(m, {0, 2, 5});
  create_vertex(m, {-2, 0, 5});
  EXPECT_EQ(create_arc_three(m, 4, 5, 6, true), 2);
  EXPECT_TRUE(rel_near(m.curve_length(2), 4 * M_PI));
  EXPECT_EQ(m.curve_vertices(2), (std::array<int, 2>{4, 4}));
  EXPECT_TRUE(m.curve_is_closed(2));
  EXPECT_EQ(m.count(EntityType::Vertex), 6);
  expect_valid(m);
}

TEST(GeomConstruct, ArcThreeCollinearIsAnError) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {2, 0, 0});
  std::string e = error_of([&] { create_arc_three(m, 1, 2, 3, false); });
  EXPECT_NE(e.find("collinear"), std::string::npos) << e;
  EXPECT_NE(e.find("arc three vertex 1 2 3"), std::string::npos) << e;
  EXPECT_EQ(m.count(EntityType::Curve), 0);
}

TEST(GeomConstruct, ArcAboutACentreVertex) {
  Model m;
  create_vertex(m, {0, 0, 0});   // 1 centre
  create_vertex(m, {1, 0, 0});   // 2
  create_vertex(m, {0, 1, 0});   // 3
  create_vertex(m, {-1, 0, 0});  // 4
  EXPECT_EQ(create_arc_center(m, 1, 2, 3, std::nullopt, std::nullopt, false), 1);
  EXPECT_TRUE(rel_near(m.curve_length(1), M_PI / 2));
  EXPECT_EQ(m.curve_vertices(1), (std::array<int, 2>{2, 3}));
  // start and end opposite each other: the normal decides; -z gives the lower half (through (0,-1,0))
  std::string e = error_of([&] { create_arc_center(m, 1, 2, 4, std::nullopt, std::nullopt, false); });
  EXPECT_NE(e.find("collinear"), std::string::npos) << e;
  EXPECT_NE(e.find("normal"), std::string::npos) << e;
  int c = create_arc_center(m, 1, 2, 4, std::nullopt, Vec3{0, 0, -1}, false);
  EXPECT_TRUE(rel_near(m.curve_length(c), M_PI));
  Vec3 mid = m.curve_point_at_length(c, M_PI / 2);
  EXPECT_NEAR(distance(mid, {0, -1, 0}), 0, 1e-9);
  // a radius other than |a - c| makes the arc through new end points
  int r = create_arc_center(m, 1, 2, 3, 2.0, std::nullopt, false);
  EXPECT_TRUE(rel_near(m.curve_length(r), M_PI));
  EXPECT_EQ(m.count(EntityType::Vertex), 6);
  expect_valid(m);
}

TEST(GeomConstruct, SplineAndCircle) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {3, 0, 0});
  int s = create_spline(m, {1, 2, 3});
  EXPECT_TRUE(rel_near(m.curve_length(s), 3.0));
  EXPECT_EQ(m.curve_vertices(s), (std::array<int, 2>{1, 3}));
  int c = create_circle(m, 1.5, {0, 0, 2}, {0, 0, 1});
  EXPECT_TRUE(rel_near(m.curve_length(c), 3 * M_PI));
  EXPECT_TRUE(m.curve_is_closed(c));
  int a = create_arc_radius(m, 2, {0, 0, 0}, {0, 0, 1}, 0, 90);
  EXPECT_TRUE(rel_near(m.curve_length(a), M_PI));
  EXPECT_NE(error_of([&] { create_spline(m, {1}); }).find("at least two"), std::string::npos);
  EXPECT_NE(error_of([&] { create_arc_radius(m, 1, {}, {0, 0, 1}, 90, 0); }).find("stop angle"), std::string::npos);
  expect_valid(m);
}

TEST(GeomConstruct, SurfaceFromCurvesIsASheetBody) {
  Model m;
  unit_square(m);
  auto s = create_surfaces_from_curves(m, {1, 2, 3, 4});
  ASSERT_EQ(s, (std::vector<int>{1}));
  EXPECT_TRUE(rel_near(m.surface_area(1), 1.0));
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1}));
  EXPECT_EQ(m.ids(EntityType::Body), (std::vector<int>{1}));
  EXPECT_TRUE(is_sheet_volume(m, 1));
  EXPECT_EQ(m.volume_measure(1), 0);
  // the curves and vertices are consumed: same ids, now the surface's
  EXPECT_EQ(m.surface_curves(1), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.surface_vertices(1), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.count(EntityType::Curve), 4);
  EXPECT_EQ(m.count(EntityType::Vertex), 4);
  EXPECT_FALSE(is_free(m, EntityType::Curve, 1) && !is_sheet_volume(m, 1));
  Projection ip = m.surface_interior_point(1);
  EXPECT_GT(m.surface_normal(1, ip.u, ip.v).z, 0.999);  // a z-plane sheet faces +z
  EXPECT_EQ(m.surface_kind(1), SurfaceKind::Plane);
  expect_valid(m);
}

TEST(GeomConstruct, SurfaceWithAHoleFromTwoCircles) {
  Model m;
  create_circle(m, 2, {}, {0, 0, 1});
  create_circle(m, 1, {}, {0, 0, 1});
  auto s = create_surfaces_from_curves(m, m.ids(EntityType::Curve));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(rel_near(m.surface_area(s[0]), 3 * M_PI));
  EXPECT_EQ(m.surface_loops(s[0]).size(), 2u);
  EXPECT_EQ(m.surface_curves(s[0]), (std::vector<int>{1, 2}));
  expect_valid(m);
}

TEST(GeomConstruct, DiskFromAFullArc) {
  Model m;
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {0, 1, 0});
  create_vertex(m, {-1, 0, 0});
  create_arc_three(m, 1, 2, 3, true);
  auto s = create_surfaces_from_curves(m, {1});
  ASSERT_EQ(s, (std::vector<int>{1}));
  EXPECT_TRUE(rel_near(m.surface_area(1), M_PI));
  EXPECT_EQ(m.surface_vertices(1), (std::vector<int>{1}));
  expect_valid(m);
}

TEST(GeomConstruct, SeparateLoopsMakeSeparateSurfaces) {
  Model m;
  create_circle(m, 1, {0, 0, 0}, {0, 0, 1});
  create_circle(m, 1, {5, 0, 0}, {0, 0, 1});
  auto s = create_surfaces_from_curves(m, {1, 2});
  EXPECT_EQ(s, (std::vector<int>{1, 2}));
  EXPECT_EQ(m.count(EntityType::Volume), 2);
  EXPECT_EQ(m.surface_curves(1), (std::vector<int>{1}));  // both circles keep their ids
  EXPECT_EQ(m.surface_curves(2), (std::vector<int>{2}));
  EXPECT_EQ(m.count(EntityType::Vertex), 2);
  EXPECT_TRUE(rel_near(m.surface_area(1) + m.surface_area(2), 2 * M_PI));
  expect_valid(m);
}

TEST(GeomConstruct, NonPlanarLoopIsFilled) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {1, 1, 1});
  create_vertex(m, {0, 1, 0});
  for (int i = 1; i <= 4; ++i) create_line(m, i, i % 4 + 1);
  auto s = create_surfaces_from_curves(m, {1, 2, 3, 4});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NE(m.surface_kind(s[0]), SurfaceKind::Plane);
  EXPECT_EQ(m.surface_curves(s[0]).size(), 4u);
  // a bent quad spanning the unit square: more area than 1, less than the two flat triangles' sqrt(2)/2+1/2 bound
  EXPECT_GT(m.surface_area(s[0]), 1.0);
  EXPECT_LT(m.surface_area(s[0]), 1.3);
  expect_valid(m);
}

TEST(GeomConstruct, OpenCurvesAreAnError) {
  Model m;
  unit_square(m);
  std::string e = error_of([&] { create_surfaces_from_curves(m, {1, 2, 3}); });
  EXPECT_NE(e.find("do not form closed loops"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex"), std::string::npos) << e;
  EXPECT_EQ(m.count(EntityType::Surface), 0);
  EXPECT_EQ(m.count(EntityType::Curve), 4);
  expect_valid(m);
}

TEST(GeomConstruct, SurfaceFromVertexList) {
  Model m;
  for (int k = 0; k < 6; ++k) create_vertex(m, {std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0});
  int s = create_surface_from_vertices(m, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(s, 1);
  EXPECT_TRUE(rel_near(m.surface_area(1), 3 * std::sqrt(3.0) / 2));
  EXPECT_EQ(m.count(EntityType::Curve), 6);
  EXPECT_EQ(m.count(EntityType::Vertex), 6);
  EXPECT_EQ(m.surface_vertices(1), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  // curves numbered around the loop: curve 1 joins vertices 1 and 2
  auto v = m.curve_vertices(1);
  EXPECT_TRUE((v == std::array<int, 2>{1, 2}) || (v == std::array<int, 2>{2, 1}));
  expect_valid(m);
}

TEST(GeomConstruct, SurfaceFromNonCoplanarVerticesIsAnError) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {1, 1, 1});
  create_vertex(m, {0, 1, 0});
  create_vertex(m, {-1, 0.5, 0});
  std::string e = error_of([&] { create_surface_from_vertices(m, {1, 2, 3, 4, 5}); });
  EXPECT_NE(e.find("not coplanar"), std::string::npos) << e;
  EXPECT_EQ(m.count(EntityType::Surface), 0);
  EXPECT_EQ(m.count(EntityType::Vertex), 5);
  EXPECT_NE(error_of([&] { create_surface_from_vertices(m, {1, 2}); }).find("at least three"), std::string::npos);
  expect_valid(m);
}

TEST(GeomConstruct, PlanarSurfaceCoversTheModel) {
  Model m;
  m.brick(2, 2, 2);
  int s = create_planar_surface(m, Plane::axis_plane(Axis::Z, 0.5));
  EXPECT_EQ(s, 7);
  EXPECT_EQ(m.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel_near(m.surface_area(s), 2.4 * 2.4));
  Projection ip = m.surface_interior_point(s);
  EXPECT_NEAR(ip.point.z, 0.5, 1e-12);
  EXPECT_GT(m.surface_normal(s, ip.u, ip.v).z, 0.999);
  auto pl = m.surface_plane(s);
  ASSERT_TRUE(pl.has_value());
  EXPECT_NEAR(dot(pl->normal, {0, 0, 1}), 1, 1e-12);
  // an empty model: a 2 x 2 square about the plane's point
  Model e;
  int t = create_planar_surface(e, Plane::axis_plane(Axis::X, 3));
  EXPECT_TRUE(rel_near(e.surface_area(t), 4));
  expect_valid(m);
  expect_valid(e);
}

TEST(GeomConstruct, VolumeFromSixSheets) {
  Model m;
  for (int k = 0; k < 8; ++k) create_vertex(m, {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  // vertex k+1 at (k&1, k>>1&1, k>>2&1): faces of the unit cube
  const std::vector<std::vector<int>> faces = {{1, 2, 4, 3}, {5, 6, 8, 7}, {1, 2, 6, 5},
                                               {3, 4, 8, 7}, {1, 3, 7, 5}, {2, 4, 8, 6}};
  for (auto& f : faces) create_surface_from_vertices(m, f);
  EXPECT_EQ(m.count(EntityType::Volume), 6);
  EXPECT_EQ(m.count(EntityType::Vertex), 8);  // shared by the sheets
  int v = create_volume_from_surfaces(m, {1, 2, 3, 4, 5, 6}, false);
  EXPECT_EQ(v, 7);
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{7}));
  EXPECT_TRUE(rel_near(m.volume_measure(v), 1.0));
  EXPECT_EQ(m.volume_surfaces(v), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.volume_vertices(v), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(m.volume_curves(v).size(), 12u);
  EXPECT_FALSE(is_sheet_volume(m, v));
  expect_valid(m);
}

TEST(GeomConstruct, VolumeFromOpenSurfacesIsAnError) {
  Model m;
  for (int k = 0; k < 8; ++k) create_vertex(m, {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  create_surface_from_vertices(m, {1, 2, 4, 3});
  create_surface_from_vertices(m, {5, 6, 8, 7});
  std::string e = error_of([&] { create_volume_from_surfaces(m, {1, 2}, false); });
  EXPECT_NE(e.find("do not close a volume"), std::string::npos) << e;
  EXPECT_EQ(m.count(EntityType::Volume), 2);
  expect_valid(m);
}

TEST(GeomConstruct, DeleteFreeEntities) {
  Model m;
  unit_square(m);
  create_vertex(m, {5, 5, 5});  // 5
  delete_free(m, EntityType::Vertex, {5});
  EXPECT_FALSE(m.exists(EntityType::Vertex, 5));
  std::string e = error_of([&] { delete_free(m, EntityType::Vertex, {2}); });
  EXPECT_NE(e.find("vertex 2 is used by curve"), std::string::npos) << e;
  delete_free(m, EntityType::Curve, {1});  // its vertices stay with curves 2 and 4
  EXPECT_EQ(m.count(EntityType::Curve), 3);
  EXPECT_EQ(m.count(EntityType::Vertex), 4);
  delete_free(m, EntityType::Curve, {2});  // vertex 2 goes with it (no other user)
  EXPECT_EQ(m.count(EntityType::Vertex), 3);
  EXPECT_FALSE(m.exists(EntityType::Vertex, 2));
  int s = create_planar_surface(m, Plane::axis_plane(Axis::Z, 0));
  delete_free(m, EntityType::Surface, {s});
  EXPECT_EQ(m.count(EntityType::Volume), 0);
  Model b;
  b.brick(1, 1, 1);
  e = error_of([&] { delete_free(b, EntityType::Curve, {3}); });
  EXPECT_NE(e.find("curve 3 belongs to volume 1"), std::string::npos) << e;
  EXPECT_EQ(b.count(EntityType::Curve), 12);
  expect_valid(m);
  expect_valid(b);
}

TEST(GeomConstruct, IdsAreNotReusedAndCompressCloses) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {2, 0, 0});
  delete_free(m, EntityType::Vertex, {2});
  EXPECT_EQ(create_vertex(m, {3, 0, 0}), 4);
  m.compress_ids();
  EXPECT_EQ(m.ids(EntityType::Vertex), (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(m.vertex_position(3).x, 3, 1e-12);
  EXPECT_EQ(create_line(m, 1, 3), 1);
  expect_valid(m);
}

TEST(GeomConstruct, CurvesOfASolidAreCopied) {
  Model m;
  m.brick(1, 1, 1);  // surface 1 is +z, bounded by 4 curves
  auto s = create_surfaces_from_curves(m, m.surface_curves(1));
  ASSERT_EQ(s, (std::vector<int>{7}));
  EXPECT_TRUE(rel_near(m.surface_area(7), 1.0));
  EXPECT_EQ(m.count(EntityType::Curve), 16);   // 12 + 4 copies
  EXPECT_EQ(m.count(EntityType::Vertex), 12);  // 8 + 4 copies
  EXPECT_TRUE(rel_near(m.volume_measure(1), 1.0));
  expect_valid(m);
}

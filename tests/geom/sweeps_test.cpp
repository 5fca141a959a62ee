// Sweeps of geometry (hexloom/geom/construct.hpp): surfaces into volumes, curves into surfaces. Volumes and
// areas against analytic values; which ids are kept and which are new.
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

/// A w x h rectangle sheet in z = 0 with a corner at the origin: surface 1, curves 1-4, vertices 1-4.
int rectangle_sheet(Model& m, double w, double h) {
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {w, 0, 0});
  create_vertex(m, {w, h, 0});
  create_vertex(m, {0, h, 0});
  return create_surface_from_vertices(m, {1, 2, 3, 4});
}

SweepPath vector(Vec3 v, std::optional<double> d = std::nullopt) {
  SweepPath p;
  p.kind = SweepPath::Kind::Vector;
  p.vector = v;
  p.distance = d;
  return p;
}

}  // namespace

TEST(GeomSweep, PerpendicularSweepOfASheetKeepsItsIds) {
  Model m;
  rectangle_sheet(m, 2, 3);
  SweepPath p;
  p.kind = SweepPath::Kind::Perpendicular;
  p.distance = 1.5;
  auto v = sweep_surfaces(m, {1}, p);
  ASSERT_EQ(v, (std::vector<int>{1}));  // the sheet body's volume becomes the solid
  EXPECT_EQ(m.ids(EntityType::Body), (std::vector<int>{1}));
  EXPECT_FALSE(is_sheet_volume(m, 1));
  EXPECT_TRUE(rel_near(m.volume_measure(1), 9));
  EXPECT_EQ(m.volume_surfaces(1), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.volume_curves(1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(m.volume_vertices(1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  // surface 1 stays the bottom (z = 0), the cap is the last new surface (z = 1.5, the sheet's +z normal)
  EXPECT_NEAR(m.bbox(EntityType::Surface, 1).hi.z, 0, 1e-12);
  EXPECT_NEAR(m.bbox(EntityType::Surface, 6).lo.z, 1.5, 1e-12);
  EXPECT_TRUE(rel_near(total_area(m, 1), 2 * (6 + 3 + 4.5)));
  for (int s : m.volume_surfaces(1)) {  // outward normals
    Projection ip = m.surface_interior_point(s);
    Vec3 n = m.surface_normal_out_of(s, 1, ip.u, ip.v);
    EXPECT_EQ(m.classify_point(1, ip.point + n * 0.01), PointClass::Out) << "surface " << s;
  }
  expect_valid(m);
}

TEST(GeomSweep, VectorSweepWithAndWithoutDistance) {
  Model m;
  rectangle_sheet(m, 1, 1);
  auto v = sweep_surfaces(m, {1}, vector({0, 0, -2}));
  EXPECT_TRUE(rel_near(m.volume_measure(v[0]), 2));
  EXPECT_NEAR(m.bbox(EntityType::Volume, v[0]).lo.z, -2, 1e-12);
  Model n;
  rectangle_sheet(n, 1, 1);
  auto w = sweep_surfaces(n, {1}, vector({1, 0, 1}, 3.0));  // slanted: volume = area x height
  EXPECT_TRUE(rel_near(n.volume_measure(w[0]), 3 / std::sqrt(2.0)));
  expect_valid(m);
  expect_valid(n);
}

TEST(GeomSweep, RevolveAboutAnAxis) {
  Model m;
  // rectangle x in [1, 2], z in [0, 1] in the y = 0 plane
  create_vertex(m, {1, 0, 0});
  create_vertex(m, {2, 0, 0});
  create_vertex(m, {2, 0, 1});
  create_vertex(m, {1, 0, 1});
  create_surface_from_vertices(m, {1, 2, 3, 4});
  SweepPath p;
  p.kind = SweepPath::Kind::Axis;
  p.point = {0, 0, 0};
  p.axis = {0, 0, 1};
  p.angle_deg = 90;
  auto v = sweep_surfaces(m, {1}, p);
  EXPECT_TRUE(rel_near(m.volume_measure(v[0]), 3 * M_PI / 4));
  EXPECT_EQ(m.count(EntityType::Surface), 6);
  expect_valid(m);
  Model full;
  full.impl();
  create_vertex(full, {1, 0, 0});
  create_vertex(full, {2, 0, 0});
  create_vertex(full, {2, 0, 1});
  create_vertex(full, {1, 0, 1});
  create_surface_from_vertices(full, {1, 2, 3, 4});
  p.angle_deg = 360;
  auto w = sweep_surfaces(full, {1}, p);
  EXPECT_TRUE(rel_near(full.volume_measure(w[0]), 3 * M_PI));
  EXPECT_EQ(full.count(EntityType::Surface), 4);  // two planes, two cylinders; no caps
  expect_valid(full);
}

TEST(GeomSweep, AlongACurve) {
  Model m;
  rectangle_sheet(m, 1, 1);
  create_vertex(m, {0.5, 0.5, 0});  // 5
  create_vertex(m, {0.5, 0.5, 4});  // 6
  int c = create_line(m, 5, 6);
  SweepPath p;
  p.kind = SweepPath::Kind::Curve;
  p.curve = c;
  auto v = sweep_surfaces(m, {1}, p);
  EXPECT_TRUE(rel_near(m.volume_measure(v[0]), 4));
  EXPECT_TRUE(m.exists(EntityType::Curve, c));  // the path stays
  expect_valid(m);
}

TEST(GeomSweep, SurfaceOfASolidIsCopiedIntoANewBody) {
  Model m;
  m.brick(1, 1, 1);
  auto v = sweep_surfaces(m, {1}, vector({0, 0, 1}, 2.0));
  ASSERT_EQ(v, (std::vector<int>{2}));
  EXPECT_EQ(m.volume_body(2), 2);
  EXPECT_TRUE(rel_near(m.volume_measure(1), 1));
  EXPECT_TRUE(rel_near(m.volume_measure(2), 2));
  EXPECT_EQ(m.volume_surfaces(1), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.volume_surfaces(2), (std::vector<int>{7, 8, 9, 10, 11, 12}));
  expect_valid(m);
}

TEST(GeomSweep, AnnulusSweptIsATube) {
  Model m;
  create_circle(m, 2, {}, {0, 0, 1});
  create_circle(m, 0.5, {}, {0, 0, 1});
  auto s = create_surfaces_from_curves(m, {1, 2});
  SweepPath p;
  p.kind = SweepPath::Kind::Perpendicular;
  p.distance = 3;
  auto v = sweep_surfaces(m, s, p);
  EXPECT_TRUE(rel_near(m.volume_measure(v[0]), 3 * M_PI * (4 - 0.25)));
  EXPECT_EQ(m.count(EntityType::Surface), 4);
  EXPECT_EQ(m.count(EntityType::Curve), 4);
  expect_valid(m);
}

TEST(GeomSweep, CurvesBecomeSheetSurfaces) {
  Model m;
  create_vertex(m, {0, 0, 0});
  create_vertex(m, {2, 0, 0});
  int c = create_line(m, 1, 2);
  auto s = sweep_curves(m, {c}, vector({0, 3, 0}));
  ASSERT_EQ(s, (std::vector<int>{1}));
  EXPECT_TRUE(rel_near(m.surface_area(1), 6));
  EXPECT_TRUE(is_sheet_volume(m, m.surface_volumes(1)[0]));
  auto cs = m.surface_curves(1);
  EXPECT_EQ(cs.size(), 4u);
  EXPECT_EQ(cs.front(), c);  // the profile keeps its id
  // revolve a line about z: a cylinder wall
  create_vertex(m, {1, 0, 5});
  create_vertex(m, {1, 0, 6});
  int d = create_line(m, 5, 6);
  SweepPath p;
  p.kind = SweepPath::Kind::Axis;
  p.axis = {0, 0, 1};
  p.angle_deg = 360;
  auto t = sweep_curves(m, {d}, p);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(rel_near(m.surface_area(t[0]), 2 * M_PI));
  expect_valid(m);
}

TEST(GeomSweep, Errors) {
  Model m;
  rectangle_sheet(m, 1, 1);
  EXPECT_NE(error_of([&] { sweep_surfaces(m, {1}, vector({0, 0, 0})); }).find("vector is zero"), std::string::npos);
  SweepPath p;
  p.kind = SweepPath::Kind::Perpendicular;
  EXPECT_NE(error_of([&] { sweep_surfaces(m, {1}, p); }).find("distance"), std::string::npos);
  EXPECT_NE(error_of([&] { sweep_surfaces(m, {9}, vector({0, 0, 1})); }).find("surface 9 does not exist"),
            std::string::npos);
  p.distance = 1;
  EXPECT_NE(error_of([&] { sweep_curves(m, {1}, p); }).find("no normal"), std::string::npos);
  SweepPath q;
  q.kind = SweepPath::Kind::Curve;
  q.curve = 77;
  EXPECT_NE(error_of([&] { sweep_surfaces(m, {1}, q); }).find("path curve 77"), std::string::npos);
  // nothing changed
  EXPECT_TRUE(is_sheet_volume(m, 1));
  EXPECT_EQ(m.count(EntityType::Surface), 1);
  expect_valid(m);
}

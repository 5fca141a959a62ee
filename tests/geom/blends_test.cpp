// Fillets and chamfers of solid edges (hexloom/geom/blends.hpp): volumes against the analytic values, the faces
// they make (found by geometry, not by id), which ids stay, several curves and volumes at once, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "geom_test_util.hpp"
#include "hexloom/geom/blends.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

namespace {

constexpr double kPi = std::numbers::pi;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

/// The curve of a volume whose midpoint is p (0 if none).
int curve_at(const Model& m, const Vec3& p) {
  for (int c : m.ids(EntityType::Curve))
    if (norm(m.curve_point_at_length(c, m.curve_length(c) / 2) - p) < 1e-9) return c;
  return 0;
}

/// The surface that p lies on, inside its trimmed domain (0 if none).
int surface_at(const Model& m, const Vec3& p) {
  for (int s : m.ids(EntityType::Surface))
    if (m.project_to_surface(s, p).distance < 1e-9 && m.classify_uv(s, m.surface_uv(s, p)[0], m.surface_uv(s, p)[1]) ==
                                                          PointClass::In)
      return s;
  return 0;
}

std::string fmt_curves(int a, int b) { return "curves " + std::to_string(a) + " " + std::to_string(b); }

std::vector<int> surfaces_of_kind(const Model& m, SurfaceKind k) {
  std::vector<int> out;
  for (int s : m.ids(EntityType::Surface))
    if (m.surface_kind(s) == k) out.push_back(s);
  return out;
}

}  // namespace

// A 4 x 3 x 2 brick centred at the origin with its +x+y vertical edge (length 2) rounded to r = 0.5: the removed
// prism has the section r^2 (1 - pi/4); seven faces, the new one a quarter cylinder of area (pi r / 2) * 2.
TEST(GeomBlends, FilletOfOneEdgeOfABrick) {
  Model m;
  m.brick(4, 3, 2);
  const int c = curve_at(m, {2, 1.5, 0});
  ASSERT_GT(c, 0);
  const int minus_x = surface_at(m, {-2, 0, 0}), top = surface_at(m, {0, 0, 1});
  ASSERT_GT(minus_x, 0);
  const std::vector<int> minus_x_curves = m.surface_curves(minus_x);
  const int top_x = curve_at(m, {2, 0, 1});  // trimmed at its +y end by the fillet
  ASSERT_GT(top_x, 0);
  EXPECT_EQ(fillet_curves(m, {c}, 0.5), (std::vector<int>{1}));
  expect_valid(m);
  const double r = 0.5;
  EXPECT_TRUE(rel_near(m.volume_measure(1), 24 - r * r * (1 - kPi / 4) * 2));
  EXPECT_EQ(m.count(EntityType::Surface), 7);
  EXPECT_EQ(m.count(EntityType::Curve), 15);
  EXPECT_EQ(m.count(EntityType::Vertex), 10);
  EXPECT_FALSE(m.exists(EntityType::Curve, c));
  auto cyl = surfaces_of_kind(m, SurfaceKind::Cylinder);
  ASSERT_EQ(cyl.size(), 1u);
  EXPECT_TRUE(rel_near(m.surface_area(cyl[0]), kPi * r / 2 * 2));
  BBox b = m.bbox(EntityType::Surface, cyl[0]);
  EXPECT_NEAR(b.lo.x, 1.5, 1e-6);
  EXPECT_NEAR(b.hi.x, 2, 1e-6);
  EXPECT_NEAR(b.lo.y, 1.0, 1e-6);
  EXPECT_NEAR(b.hi.y, 1.5, 1e-6);
  // the face the fillet does not touch keeps its id; the trimmed top face too, now with the rounded corner
  EXPECT_EQ(surface_at(m, {-2, 0, 0}), minus_x);
  EXPECT_EQ(m.surface_curves(minus_x), minus_x_curves);
  ASSERT_TRUE(m.exists(EntityType::Curve, top_x));
  EXPECT_TRUE(rel_near(m.curve_length(top_x), 2.5));
  EXPECT_EQ(curve_at(m, {2, -0.25, 1}), top_x);
  EXPECT_EQ(surface_at(m, {0, 0, 1}), top);
  EXPECT_TRUE(rel_near(m.surface_area(top), 12 - r * r * (1 - kPi / 4)));
  // the new face is a surface of the volume, between its two neighbours
  EXPECT_EQ(m.surface_volumes(cyl[0]), (std::vector<int>{1}));
  EXPECT_EQ(m.surface_curves(cyl[0]).size(), 4u);
}

// The same edge chamfered at d = 0.5: the removed prism has the section d^2 / 2; the new face is a plane of
// width d sqrt(2) and length 2.
TEST(GeomBlends, ChamferOfOneEdgeOfABrick) {
  Model m;
  m.brick(4, 3, 2);
  const int c = curve_at(m, {2, 1.5, 0});
  ASSERT_GT(c, 0);
  EXPECT_EQ(chamfer_curves(m, {c}, 0.5), (std::vector<int>{1}));
  expect_valid(m);
  EXPECT_TRUE(rel_near(m.volume_measure(1), 24 - 0.125 * 2));
  EXPECT_EQ(m.count(EntityType::Surface), 7);
  EXPECT_TRUE(surfaces_of_kind(m, SurfaceKind::Cylinder).empty());
  const int cut = surface_at(m, {1.75, 1.25, 0});
  ASSERT_GT(cut, 0);
  EXPECT_EQ(m.surface_kind(cut), SurfaceKind::Plane);
  EXPECT_TRUE(rel_near(m.surface_area(cut), 0.5 * std::sqrt(2.0) * 2));
  auto pl = m.surface_plane(cut);
  ASSERT_TRUE(pl.has_value());
  EXPECT_NEAR(std::abs(dot(normalized(pl->normal), normalized(Vec3{1, 1, 0}))), 1, 1e-9);
}

// Several curves at once: the four vertical edges rounded (a rounded-rectangle prism, ten faces, four quarter
// cylinders), and the four top edges chamfered (the top becomes a prismatoid from 4 x 3 to 3 x 2 over d:
// V = d/6 (A0 + A1 + 4 Am)).
TEST(GeomBlends, SeveralCurvesAtOnce) {
  Model m;
  m.brick(4, 3, 2);
  std::vector<int> vertical;
  for (double x : {-2.0, 2.0})
    for (double y : {-1.5, 1.5}) vertical.push_back(curve_at(m, {x, y, 0}));
  for (int c : vertical) ASSERT_GT(c, 0);
  fillet_curves(m, vertical, 0.5);
  expect_valid(m);
  EXPECT_TRUE(rel_near(m.volume_measure(1), 2 * (12 - 4 * 0.25 * (1 - kPi / 4))));
  EXPECT_EQ(m.count(EntityType::Surface), 10);
  auto cyl = surfaces_of_kind(m, SurfaceKind::Cylinder);
  EXPECT_EQ(cyl.size(), 4u);
  for (int s : cyl) EXPECT_TRUE(rel_near(m.surface_area(s), kPi * 0.5 / 2 * 2));

  Model n;
  n.brick(4, 3, 2);
  std::vector<int> top = {curve_at(n, {2, 0, 1}), curve_at(n, {-2, 0, 1}), curve_at(n, {0, 1.5, 1}),
                          curve_at(n, {0, -1.5, 1})};
  for (int c : top) ASSERT_GT(c, 0);
  chamfer_curves(n, top, 0.5);
  expect_valid(n);
  const double d = 0.5;
  EXPECT_TRUE(rel_near(n.volume_measure(1), 12 * (2 - d) + d / 6 * (12 + 3 * 2 + 4 * 3.5 * 2.5)));
  EXPECT_EQ(n.count(EntityType::Surface), 10);
  // the top face shrank to 3 x 2
  const int t = surface_at(n, {0, 0, 1});
  ASSERT_GT(t, 0);
  EXPECT_TRUE(rel_near(n.surface_area(t), 6));
}

// Curves of two volumes in one call: each volume gets its blend and keeps its id.
TEST(GeomBlends, CurvesOfTwoVolumes) {
  Model m;
  m.brick(2, 2, 2);
  m.move({m.brick(2, 2, 2)}, {5, 0, 0});
  const int a = curve_at(m, {1, 1, 0}), b = curve_at(m, {6, 1, 0});
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_EQ(fillet_curves(m, {a, b}, 0.25), (std::vector<int>{1, 2}));
  expect_valid(m);
  for (int v : {1, 2}) EXPECT_TRUE(rel_near(m.volume_measure(v), 8 - 0.0625 * (1 - kPi / 4) * 2));
  EXPECT_EQ(surfaces_of_kind(m, SurfaceKind::Cylinder).size(), 2u);
}

// A radius larger than the faces allow, a free curve, a merged curve, a bad radius: one-line errors naming the
// curves and the volume, and the model left as it was.
TEST(GeomBlends, ErrorsNameTheCurvesAndLeaveTheModelAlone) {
  Model m;
  m.brick(4, 3, 2);
  const int c = curve_at(m, {2, 1.5, 0}), d = curve_at(m, {-2, 1.5, 0});
  std::string e = error_of([&] { fillet_curves(m, {c, d}, 5); });
  EXPECT_NE(e.find("fillet"), std::string::npos) << e;
  EXPECT_NE(e.find(fmt_curves(c, d)), std::string::npos) << e;
  EXPECT_NE(e.find("volume 1"), std::string::npos) << e;
  EXPECT_NE(e.find("radius 5"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  e = error_of([&] { chamfer_curves(m, {c}, 3.5); });
  EXPECT_NE(e.find("chamfer of curve " + std::to_string(c) + " of volume 1"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { fillet_curves(m, {c}, 0); }).find("must be positive"), std::string::npos);
  EXPECT_NE(error_of([&] { fillet_curves(m, {999}, 0.1); }).find("curve 999"), std::string::npos);
  EXPECT_EQ(m.count(EntityType::Surface), 6);
  EXPECT_TRUE(rel_near(m.volume_measure(1), 24));
  expect_valid(m);

  Model k;  // two bricks side by side, merged: their shared curves belong to both
  k.brick(2, 2, 2);
  k.move({k.brick(2, 2, 2)}, {2, 0, 0});
  k.merge_all();
  const int shared = curve_at(k, {1, 1, 0});
  ASSERT_GT(shared, 0);
  e = error_of([&] { fillet_curves(k, {shared}, 0.2); });
  EXPECT_NE(e.find("merged between volumes 1 2"), std::string::npos) << e;
  expect_valid(k);
}

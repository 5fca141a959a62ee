// Primitives: CUBIT-like centring and surface ids, analytic volume/area, entity counts.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

struct Counts { size_t faces, curves, vertices; };
static Counts counts(const Model& m, int v) {
  return {m.volume_surfaces(v).size(), m.volume_curves(v).size(), m.volume_vertices(v).size()};
}

TEST(GeomPrimitives, BrickSurfaceIdsFollowCubitByCentroid) {
  Model m;
  int v = m.brick(2, 4, 6);
  ASSERT_EQ(v, 1);
  const Vec3 want[6] = {{0, 0, 3}, {0, 0, -3}, {0, -2, 0}, {-1, 0, 0}, {0, 2, 0}, {1, 0, 0}};
  for (int s = 1; s <= 6; ++s) {
    Vec3 c = m.bbox(EntityType::Surface, s).center();
    EXPECT_NEAR(distance(c, want[s - 1]), 0, 1e-9) << "surface " << s << " centroid " << c;
    // outward normal agrees with the centroid direction
    Projection ip = m.surface_interior_point(s);
    EXPECT_GT(dot(m.surface_normal(s, ip.u, ip.v), normalized(want[s - 1])), 0.999) << "surface " << s;
    EXPECT_EQ(m.surface_sense(s, v), 1);
  }
  EXPECT_TRUE(rel_near(m.volume_measure(v), 48));
  EXPECT_TRUE(rel_near(total_area(m, v), 2 * (8 + 12 + 24)));
  Counts c = counts(m, v);
  EXPECT_EQ(c.faces, 6u);
  EXPECT_EQ(c.curves, 12u);
  EXPECT_EQ(c.vertices, 8u);
  BBox b = m.bbox(EntityType::Volume, v);
  EXPECT_NEAR(distance(b.center(), {0, 0, 0}), 0, 1e-12);
  expect_valid(m);
}

TEST(GeomPrimitives, CylinderIsCentredWithCubitCounts) {
  Model m;
  const double h = 10, r = 2;
  int v = m.cylinder(h, r);
  EXPECT_TRUE(rel_near(m.volume_measure(v), M_PI * r * r * h));
  EXPECT_TRUE(rel_near(total_area(m, v), 2 * M_PI * r * r + 2 * M_PI * r * h));
  Counts c = counts(m, v);
  EXPECT_EQ(c.faces, 3u);
  EXPECT_EQ(c.curves, 2u);  // CUBIT: no seam curve (ours is hidden, id < 0)
  EXPECT_EQ(c.vertices, 2u);
  EXPECT_EQ(m.surface_kind(1), SurfaceKind::Plane);
  EXPECT_NEAR(m.bbox(EntityType::Surface, 1).center().z, h / 2, 1e-9);
  EXPECT_NEAR(m.bbox(EntityType::Surface, 2).center().z, -h / 2, 1e-9);
  EXPECT_EQ(m.surface_kind(3), SurfaceKind::Cylinder);
  ASSERT_EQ(m.surface_seams(3).size(), 1u);
  EXPECT_LT(m.surface_seams(3)[0], 0);
  EXPECT_TRUE(m.curve_is_seam(m.surface_seams(3)[0]));
  EXPECT_NEAR(m.curve_length(m.surface_seams(3)[0]), h, 1e-9);
  BBox b = m.bbox(EntityType::Volume, v);
  EXPECT_NEAR(b.lo.z, -5, 1e-9);
  EXPECT_NEAR(b.hi.x, 2, 1e-9);
  expect_valid(m);
}

TEST(GeomPrimitives, EllipticCylinder) {
  Model m;
  int v = m.cylinder(4, 3, 1.5);
  EXPECT_TRUE(rel_near(m.volume_measure(v), M_PI * 3 * 1.5 * 4));
  EXPECT_TRUE(rel_near(total_area(m, v), 2 * M_PI * 3 * 1.5 + ellipse_perimeter(3, 1.5) * 4));
  Counts c = counts(m, v);
  EXPECT_EQ(c.faces, 3u);
  EXPECT_EQ(c.curves, 2u);
  BBox b = m.bbox(EntityType::Volume, v);
  EXPECT_NEAR(b.hi.x, 3, 1e-7);
  EXPECT_NEAR(b.hi.y, 1.5, 1e-7);
  // minor > major: the long axis follows y
  int w = m.cylinder(4, 1, 2);
  EXPECT_NEAR(m.bbox(EntityType::Volume, w).hi.y, 2, 1e-7);
  expect_valid(m);
}

TEST(GeomPrimitives, SphereCountsAndPortions) {
  Model m;
  int v = m.sphere(2);
  EXPECT_TRUE(rel_near(m.volume_measure(v), 4.0 / 3 * M_PI * 8));
  EXPECT_TRUE(rel_near(total_area(m, v), 4 * M_PI * 4));
  Counts c = counts(m, v);
  EXPECT_EQ(c.faces, 1u);
  EXPECT_EQ(c.curves, 0u);
  EXPECT_EQ(c.vertices, 0u);
  EXPECT_EQ(m.surface_singularities(1).size(), 2u);  // the poles
  // hollow octant: (4/3 pi (R^3 - r^3)) / 8, area = spherical parts / 8 + 3 quarter annuli
  const double R = 2, r = 1;
  int o = m.sphere(R, {.inner_radius = r, .x = 1, .y = 1, .z = 1});
  EXPECT_TRUE(rel_near(m.volume_measure(o), 4.0 / 3 * M_PI * (R * R * R - r * r * r) / 8));
  EXPECT_TRUE(rel_near(total_area(m, o), 4 * M_PI * (R * R + r * r) / 8 + 3 * M_PI * (R * R - r * r) / 4));
  BBox b = m.bbox(EntityType::Volume, o);
  EXPECT_NEAR(b.lo.x, 0, 1e-7);
  EXPECT_NEAR(b.hi.z, 2, 1e-7);
  // a half: znegative
  int hz = m.sphere(1, {.z = -1});
  EXPECT_TRUE(rel_near(m.volume_measure(hz), 2.0 / 3 * M_PI));
  EXPECT_NEAR(m.bbox(EntityType::Volume, hz).hi.z, 0, 1e-7);
  EXPECT_THROW(m.sphere(1, {.inner_radius = 1}), GeometryError);
  expect_valid(m);
}

TEST(GeomPrimitives, TorusIsOneFaceWithHiddenSeams) {
  Model m;
  const double R = 5, r = 1;
  int v = m.torus(R, r);
  EXPECT_TRUE(rel_near(m.volume_measure(v), 2 * M_PI * M_PI * R * r * r));
  EXPECT_TRUE(rel_near(total_area(m, v), 4 * M_PI * M_PI * R * r));
  Counts c = counts(m, v);
  EXPECT_EQ(c.faces, 1u);
  EXPECT_EQ(c.curves, 0u);
  EXPECT_EQ(c.vertices, 0u);
  EXPECT_EQ(m.surface_seams(1).size(), 2u);
  EXPECT_THROW(m.torus(1, 2), GeometryError);
  expect_valid(m);
}

TEST(GeomPrimitives, FrustumAndCone) {
  Model m;
  const double h = 4, r1 = 2, r2 = 1;
  int f = m.frustum(h, r1, r2);
  EXPECT_TRUE(rel_near(m.volume_measure(f), M_PI * h / 3 * (r1 * r1 + r1 * r2 + r2 * r2)));
  EXPECT_TRUE(rel_near(total_area(m, f),
                       M_PI * (r1 * r1 + r2 * r2) + M_PI * (r1 + r2) * std::hypot(r1 - r2, h)));
  EXPECT_EQ(counts(m, f).faces, 3u);
  EXPECT_EQ(counts(m, f).curves, 2u);
  EXPECT_NEAR(m.bbox(EntityType::Surface, m.volume_surfaces(f)[0]).center().z, h / 2, 1e-9);  // top first
  int c = m.frustum(h, r1, 0);
  EXPECT_TRUE(rel_near(m.volume_measure(c), M_PI * h / 3 * r1 * r1));
  EXPECT_TRUE(rel_near(total_area(m, c), M_PI * r1 * r1 + M_PI * r1 * std::hypot(r1, h)));
  Counts cc = counts(m, c);
  EXPECT_EQ(cc.faces, 2u);
  EXPECT_EQ(cc.curves, 1u);
  EXPECT_EQ(cc.vertices, 1u);
  int lateral = m.volume_surfaces(c)[1];
  auto sing = m.surface_singularities(lateral);
  ASSERT_EQ(sing.size(), 1u);  // apex
  EXPECT_NEAR(distance(sing[0].point, {0, 0, h / 2}), 0, 1e-9);
  // elliptic frustum, top scaled by t/a
  int e = m.frustum(h, 3, 2, 1.5);
  const double A1 = M_PI * 6, A2 = M_PI * 1.5;
  EXPECT_TRUE(rel_near(m.volume_measure(e), h / 3 * (A1 + A2 + std::sqrt(A1 * A2)), 1e-5));
  EXPECT_THROW(m.frustum(0, 1, 1), GeometryError);
  expect_valid(m);
}

TEST(GeomPrimitives, PrismAndPyramid) {
  Model m;
  const int n = 5;
  const double h = 3, r = 1;
  const double A = 0.5 * n * r * r * std::sin(2 * M_PI / n), side = 2 * r * std::sin(M_PI / n);
  int p = m.prism(h, n, r);
  EXPECT_TRUE(rel_near(m.volume_measure(p), A * h));
  EXPECT_TRUE(rel_near(total_area(m, p), 2 * A + n * side * h));
  Counts c = counts(m, p);
  EXPECT_EQ(c.faces, size_t(n + 2));
  EXPECT_EQ(c.curves, size_t(3 * n));
  EXPECT_EQ(c.vertices, size_t(2 * n));
  EXPECT_NEAR(m.bbox(EntityType::Volume, p).hi.x, r, 1e-9);  // a vertex on +x
  int pe = m.prism(h, 4, 2, 1);                                // scaled square: rhombus 2*a*b
  EXPECT_TRUE(rel_near(m.volume_measure(pe), 2 * 2 * 1 * h));

  const int k = 4;
  const double R = 1, t = 0.5;
  const double A1 = 0.5 * k * R * R * std::sin(2 * M_PI / k), A2 = 0.5 * k * t * t * std::sin(2 * M_PI / k);
  int q = m.pyramid(h, k, R, t);
  EXPECT_TRUE(rel_near(m.volume_measure(q), h / 3 * (A1 + A2 + std::sqrt(A1 * A2))));
  const double s1 = 2 * R * std::sin(M_PI / k), s2 = 2 * t * std::sin(M_PI / k);
  const double ap1 = R * std::cos(M_PI / k), ap2 = t * std::cos(M_PI / k);
  EXPECT_TRUE(rel_near(total_area(m, q), A1 + A2 + k * 0.5 * (s1 + s2) * std::hypot(h, ap1 - ap2)));
  Counts cq = counts(m, q);
  EXPECT_EQ(cq.faces, size_t(k + 2));
  EXPECT_EQ(cq.curves, size_t(3 * k));
  for (int s : m.volume_surfaces(q)) EXPECT_EQ(m.surface_kind(s), SurfaceKind::Plane);
  int apex = m.pyramid(h, k, R, 0);
  EXPECT_TRUE(rel_near(m.volume_measure(apex), h / 3 * A1));
  Counts ca = counts(m, apex);
  EXPECT_EQ(ca.faces, size_t(k + 1));
  EXPECT_EQ(ca.vertices, size_t(k + 1));
  EXPECT_THROW(m.prism(1, 2, 1), GeometryError);
  expect_valid(m);
}

TEST(GeomPrimitives, IdsAreSequentialAcrossPrimitives) {
  Model m;
  EXPECT_EQ(m.brick(1, 1, 1), 1);
  EXPECT_EQ(m.cylinder(1, 1), 2);
  EXPECT_EQ(m.volume_body(2), 2);
  EXPECT_EQ(m.volume_surfaces(2), (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(m.volume_curves(2), (std::vector<int>{13, 14}));
  EXPECT_EQ(m.last_id(EntityType::Volume), 2);
  EXPECT_EQ(m.last_id(EntityType::Surface), 9);
  EXPECT_EQ(m.count(EntityType::Volume), 2);
  EXPECT_EQ(m.count(EntityType::Curve), 14);
  expect_valid(m);
}

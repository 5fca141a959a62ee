// Transforms: move, move_to, rotate, reflect, scale, copy, include_merged.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

TEST(GeomTransforms, MoveKeepsIds) {
  Model m;
  int v = m.brick(2, 4, 6);
  auto before = m.volume_surfaces(v);
  auto moved = m.move({v}, {3, 0, -1});
  EXPECT_EQ(moved, std::vector<int>{v});
  EXPECT_NEAR(distance(m.bbox(EntityType::Volume, v).center(), {3, 0, -1}), 0, 1e-9);
  EXPECT_EQ(m.volume_surfaces(v), before);
  EXPECT_NEAR(distance(m.bbox(EntityType::Surface, 6).center(), {4, 0, -1}), 0, 1e-9);  // still +x
  EXPECT_EQ(m.count(EntityType::Curve), 12);
  m.move_to({v}, {0, 0, 10});
  EXPECT_NEAR(distance(m.bbox(EntityType::Volume, v).center(), {0, 0, 10}), 0, 1e-9);
  expect_valid(m);
}

TEST(GeomTransforms, RotateAboutAxisAndArbitraryAxis) {
  Model m;
  int v = m.brick(2, 4, 6);
  m.rotate({v}, 90, Axis::Z);
  Vec3 s = m.bbox(EntityType::Volume, v).size();
  EXPECT_NEAR(s.x, 4, 1e-9);
  EXPECT_NEAR(s.y, 2, 1e-9);
  EXPECT_NEAR(distance(m.bbox(EntityType::Surface, 6).center(), {0, 1, 0}), 0, 1e-9);  // +x face now at +y
  // about z through (1,0,0) by 180: centre goes to (2,0,0)
  m.rotate({v}, 180, Vec3{0, 0, 1}, Vec3{1, 0, 0});
  EXPECT_NEAR(distance(m.bbox(EntityType::Volume, v).center(), {2, 0, 0}), 0, 1e-9);
  EXPECT_TRUE(rel_near(m.volume_measure(v), 48));
  EXPECT_THROW(m.rotate({v}, 10, Vec3{0, 0, 0}), GeometryError);
  expect_valid(m);
}

TEST(GeomTransforms, ReflectKeepsAValidOutwardSolid) {
  Model m;
  int v = m.cylinder(2, 1);
  m.move({v}, {5, 0, 0});
  m.reflect({v}, {1, 0, 0});
  EXPECT_NEAR(m.bbox(EntityType::Volume, v).center().x, -5, 1e-9);
  EXPECT_TRUE(rel_near(m.volume_measure(v), M_PI * 2));
  for (int s : m.volume_surfaces(v)) {
    Projection ip = m.surface_interior_point(s);
    Vec3 n = m.surface_normal(s, ip.u, ip.v);
    EXPECT_EQ(m.classify_point(v, ip.point + n * 1e-3), PointClass::Out) << "surface " << s;
    EXPECT_EQ(m.classify_point(v, ip.point - n * 1e-3), PointClass::In) << "surface " << s;
  }
  expect_valid(m);
}

TEST(GeomTransforms, ScaleUniformAndPerAxis) {
  Model m;
  int v = m.brick(1, 1, 1);
  m.scale({v}, 2.0, {0.5, 0.5, 0.5});
  EXPECT_TRUE(rel_near(m.volume_measure(v), 8));
  EXPECT_NEAR(distance(m.bbox(EntityType::Volume, v).lo, {-1.5, -1.5, -1.5}), 0, 1e-9);  // 0.5 + 2 * (-1)
  int c = m.cylinder(1, 1);
  m.scale({c}, Vec3{2, 1, 3}, Vec3{});
  EXPECT_TRUE(rel_near(m.volume_measure(c), M_PI * 6, 1e-5));
  Vec3 s = m.bbox(EntityType::Volume, c).size();
  EXPECT_NEAR(s.x, 4, 1e-6);
  EXPECT_NEAR(s.z, 3, 1e-6);
  EXPECT_THROW(m.scale({v}, -1.0), GeometryError);
  expect_valid(m);
}

TEST(GeomTransforms, CopyVariantsGetNewIds) {
  Model m;
  int v = m.brick(1, 1, 1);
  auto c = m.copy({v});
  ASSERT_EQ(c, std::vector<int>{2});
  EXPECT_EQ(m.volume_body(2), 2);
  EXPECT_EQ(m.volume_surfaces(2), (std::vector<int>{7, 8, 9, 10, 11, 12}));
  EXPECT_NEAR(distance(m.bbox(EntityType::Surface, 12).center(), {0.5, 0, 0}), 0, 1e-9);  // same order
  auto cm = m.move({v}, {2, 0, 0}, {.copy = true});
  ASSERT_EQ(cm, std::vector<int>{3});
  EXPECT_NEAR(m.bbox(EntityType::Volume, 3).center().x, 2, 1e-9);
  EXPECT_NEAR(m.bbox(EntityType::Volume, 1).center().x, 0, 1e-9);
  auto cr = m.reflect({3}, {1, 0, 0}, {}, {.copy = true});
  EXPECT_NEAR(m.bbox(EntityType::Volume, cr[0]).center().x, -2, 1e-9);
  EXPECT_EQ(m.count(EntityType::Volume), 4);
  expect_valid(m);
}

TEST(GeomTransforms, IncludeMergedMovesPartnersAndKeepsTheMerge) {
  Model m;
  int a = m.brick(1, 1, 1), b = m.brick(1, 1, 1);
  m.move({b}, {1, 0, 0});
  m.imprint({a, b});
  ASSERT_EQ(m.merge({a, b}), 1);
  int shared = 6;  // +x of volume 1 keeps its id
  ASSERT_EQ(m.surface_volumes(shared), (std::vector<int>{a, b}));
  auto moved = m.move({a}, {0, 0, 5}, {.include_merged = true});
  EXPECT_EQ(moved, (std::vector<int>{a, b}));
  EXPECT_EQ(m.surface_volumes(shared), (std::vector<int>{a, b}));
  EXPECT_NEAR(m.bbox(EntityType::Volume, b).center().z, 5, 1e-9);
  // without include_merged the moved volume leaves the merge
  m.move({a}, {0, 0, 1});
  EXPECT_EQ(m.surface_volumes(shared).size(), 1u);
  for (int s : m.volume_surfaces(b)) EXPECT_EQ(m.surface_volumes(s).size(), 1u);
  expect_valid(m);
}

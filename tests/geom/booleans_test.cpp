// Booleans and their id rules; compress_ids.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

static void expect_dense(const Model& m) {
  for (EntityType t : {EntityType::Body, EntityType::Volume, EntityType::Surface, EntityType::Curve, EntityType::Vertex}) {
    auto ids = m.ids(t);
    for (size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], int(i + 1)) << to_string(t);
  }
}

TEST(GeomBooleans, SubtractCylinderFromBrickKeepsBlankId) {
  Model m;
  int b = m.brick(10, 10, 10);
  int c = m.cylinder(10, 2);
  auto r = m.subtract({c}, {b});
  ASSERT_EQ(r, std::vector<int>{b});
  EXPECT_FALSE(m.exists(EntityType::Volume, c));
  EXPECT_TRUE(rel_near(m.volume_measure(b), 1000 - M_PI * 4 * 10));
  EXPECT_EQ(m.volume_surfaces(b).size(), 7u);
  // R11: the untouched side faces keep their ids 3..6; the caps (trimmed by the hole) and the hole face (from
  // the tool) are new: the hole 10, then the caps 11 (+z) and 12 (-z) (docs/ids.md)
  EXPECT_EQ(m.volume_surfaces(b), (std::vector<int>{3, 4, 5, 6, 10, 11, 12}));
  EXPECT_EQ(m.surface_kind(10), SurfaceKind::Cylinder);
  EXPECT_NEAR(m.bbox(EntityType::Surface, 11).center().z, 5, 1e-9);
  EXPECT_NEAR(m.bbox(EntityType::Surface, 12).center().z, -5, 1e-9);
  EXPECT_NEAR(distance(m.bbox(EntityType::Surface, 6).center(), {5, 0, 0}), 0, 1e-9);
  EXPECT_EQ(m.volume_body(b), 1);
  m.compress_ids();
  expect_dense(m);
  expect_valid(m);
}

TEST(GeomBooleans, SubtractKeepGivesNewIdsAndKeepsBoth) {
  Model m;
  int b = m.brick(10, 10, 10);
  int c = m.cylinder(20, 2);
  auto r = m.subtract({c}, {b}, {.keep = true});
  ASSERT_EQ(r, std::vector<int>{3});
  EXPECT_TRUE(m.exists(EntityType::Volume, b));
  EXPECT_TRUE(m.exists(EntityType::Volume, c));
  EXPECT_TRUE(rel_near(m.volume_measure(3), 1000 - M_PI * 4 * 10));
  for (int s : m.volume_surfaces(3)) EXPECT_GT(s, 9);
  auto k = m.subtract({c}, {b}, {.keep_tool = true});
  EXPECT_EQ(k, std::vector<int>{b});
  EXPECT_TRUE(m.exists(EntityType::Volume, c));
  expect_valid(m);
}

TEST(GeomBooleans, SubtractSplittingGivesExtraVolumesNextIds) {
  Model m;
  int b = m.brick(10, 2, 2);
  int t = m.brick(2, 4, 4);  // slab through the middle
  auto r = m.subtract({t}, {b});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], b);
  EXPECT_EQ(r[1], 3);
  EXPECT_TRUE(rel_near(m.volume_measure(1) + m.volume_measure(3), 40 - 8));
  EXPECT_NE(m.volume_body(3), m.volume_body(1));
  m.compress_ids();
  expect_dense(m);
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  expect_valid(m);
}

TEST(GeomBooleans, UniteOverlappingBricks) {
  Model m;
  int a = m.brick(10, 10, 10), b = m.brick(10, 10, 10);
  m.move({b}, {5, 0, 0});
  auto r = m.unite({a, b});
  ASSERT_EQ(r, std::vector<int>{a});  // the first body's id (R11 of cubit-ids.md, read in CGM)
  EXPECT_FALSE(m.exists(EntityType::Volume, b));
  EXPECT_TRUE(rel_near(m.volume_measure(a), 1500));
  EXPECT_EQ(m.volume_surfaces(a).size(), 6u);  // coplanar faces unified
  EXPECT_EQ(m.volume_curves(a).size(), 12u);
  m.compress_ids();
  expect_dense(m);
  EXPECT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  expect_valid(m);
}

TEST(GeomBooleans, UniteKeepAndLowestIdOption) {
  Model m;
  int a = m.brick(2, 2, 2), b = m.brick(2, 2, 2);
  m.move({b}, {1, 0, 0});
  auto k = m.unite({a, b}, {.keep = true});
  EXPECT_EQ(k, std::vector<int>{3});
  EXPECT_EQ(m.count(EntityType::Volume), 3);
  auto l = m.unite({a, b}, {.unite_keeps_lowest_id = true});
  EXPECT_EQ(l, std::vector<int>{a});
  EXPECT_TRUE(rel_near(m.volume_measure(a), 12));
  expect_valid(m);
}

TEST(GeomBooleans, IntersectKeepsFirstId) {
  Model m;
  int a = m.brick(2, 2, 2), b = m.sphere(1.2);
  auto r = m.intersect({a, b});
  ASSERT_EQ(r, std::vector<int>{a});
  EXPECT_FALSE(m.exists(EntityType::Volume, b));
  EXPECT_LT(m.volume_measure(a), 8);
  EXPECT_LT(m.volume_measure(a), 4.0 / 3 * M_PI * 1.2 * 1.2 * 1.2);
  int c = m.brick(1, 1, 1);
  m.move({c}, {10, 0, 0});
  EXPECT_THROW(m.intersect({a, c}), GeometryError);
  EXPECT_TRUE(m.exists(EntityType::Volume, c));  // unchanged on failure
  expect_valid(m);
}

TEST(GeomBooleans, ErrorsNameTheVolume) {
  Model m;
  m.brick(1, 1, 1);
  try {
    m.subtract({7}, {1});
    FAIL();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("volume 7"), std::string::npos);
  }
  EXPECT_THROW(m.unite({1}), GeometryError);
}

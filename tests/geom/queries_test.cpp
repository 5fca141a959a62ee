// Listing, names, deletion, counts and last ids, compress.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

TEST(GeomQueries, DescribeVolumeShowsMeasuresAndChildren) {
  Model m;
  m.brick(10, 10, 10);
  m.set_name(EntityType::Volume, 1, "core");
  std::string d = m.describe(EntityType::Volume, 1);
  EXPECT_NE(d.find("volume 1 'core'"), std::string::npos) << d;
  EXPECT_NE(d.find("volume: 1000"), std::string::npos) << d;
  EXPECT_NE(d.find("surface area: 600"), std::string::npos) << d;
  EXPECT_NE(d.find("surfaces: 1 2 3 4 5 6"), std::string::npos) << d;
  EXPECT_NE(d.find("bounding box (-5, -5, -5) to (5, 5, 5)"), std::string::npos) << d;
  std::string s = m.describe(EntityType::Surface, 6);
  EXPECT_NE(s.find("type: plane"), std::string::npos) << s;
  EXPECT_NE(s.find("area: 100"), std::string::npos) << s;
  EXPECT_NE(s.find("volumes: 1"), std::string::npos) << s;
  std::string c = m.describe(EntityType::Curve, 1);
  EXPECT_NE(c.find("type: line"), std::string::npos) << c;
  EXPECT_NE(c.find("length: 10"), std::string::npos) << c;
  std::string v = m.describe(EntityType::Vertex, 1);
  EXPECT_NE(v.find("position: ("), std::string::npos) << v;
  std::string md = m.describe_model();
  EXPECT_NE(md.find("1 bodies, 1 volumes, 6 surfaces, 12 curves, 8 vertices"), std::string::npos) << md;
  EXPECT_NE(md.find("volume 1 'core'"), std::string::npos) << md;
  EXPECT_THROW(m.describe(EntityType::Surface, 99), GeometryError);
}

TEST(GeomQueries, NamesAreCaseInsensitiveValidatedAndSuffixed) {
  Model m;
  m.brick(1, 1, 1);
  m.brick(1, 1, 1);
  EXPECT_EQ(m.set_name(EntityType::Volume, 1, "Core"), "Core");
  EXPECT_EQ(m.find_by_name(EntityType::Volume, "CORE"), 1);
  EXPECT_EQ(m.find_by_name(EntityType::Surface, "core"), std::nullopt);
  EXPECT_EQ(m.set_name(EntityType::Volume, 2, "core"), "core@A");
  EXPECT_EQ(m.find_by_name(EntityType::Volume, "core@a"), 2);
  EXPECT_EQ(m.set_name(EntityType::Surface, 3, "fault_surface.1"), "fault_surface.1");
  EXPECT_THROW(m.set_name(EntityType::Surface, 3, "1abc"), GeometryError);
  EXPECT_THROW(m.set_name(EntityType::Surface, 3, "a b"), GeometryError);
  EXPECT_THROW(m.set_name(EntityType::Surface, 99, "x"), GeometryError);
  EXPECT_TRUE(Model::valid_name("_x@B"));
  EXPECT_FALSE(Model::valid_name(""));
  m.set_name(EntityType::Volume, 1, "default");
  EXPECT_EQ(m.name(EntityType::Volume, 1), "");
  // names follow compress and vanish on delete
  m.delete_volumes({1});
  EXPECT_EQ(m.find_by_name(EntityType::Surface, "fault_surface.1"), std::nullopt);
  m.compress_ids();
  EXPECT_EQ(m.find_by_name(EntityType::Volume, "core@A"), 1);
  expect_valid(m);
}

TEST(GeomQueries, DeleteAndCountsAndLastIds) {
  Model m;
  m.brick(1, 1, 1);
  m.cylinder(1, 1);
  m.sphere(1);
  EXPECT_EQ(m.count(EntityType::Volume), 3);
  EXPECT_EQ(m.last_id(EntityType::Volume), 3);
  EXPECT_EQ(m.last_id(EntityType::Body), 3);
  m.delete_volumes({2});
  EXPECT_EQ(m.count(EntityType::Volume), 2);
  EXPECT_EQ(m.count(EntityType::Surface), 7);
  EXPECT_EQ(m.count(EntityType::Curve), 12);
  EXPECT_FALSE(m.exists(EntityType::Body, 2));
  EXPECT_EQ(m.brick(1, 1, 1), 4);  // deleted ids are not reused before compress
  m.delete_bodies({1});
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{3, 4}));
  EXPECT_THROW(m.delete_volumes({1}), GeometryError);
  m.compress_ids();
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.ids(EntityType::Surface), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.last_id(EntityType::Volume), 2);
  EXPECT_EQ(m.brick(1, 1, 1), 3);
  EXPECT_EQ(m.volume_surfaces(3), (std::vector<int>{8, 9, 10, 11, 12, 13}));
  expect_valid(m);
}

TEST(GeomQueries, BodiesAndResetAndTopologyQueries) {
  Model m;
  m.brick(2, 2, 2);
  EXPECT_EQ(m.body_volumes(1), std::vector<int>{1});
  EXPECT_EQ(m.bodies_volumes({1}), std::vector<int>{1});
  EXPECT_THROW(m.body_volumes(5), GeometryError);
  // every brick curve bounds two surfaces, every vertex three curves
  for (int c : m.ids(EntityType::Curve)) EXPECT_EQ(m.curve_surfaces(c).size(), 2u);
  for (int v : m.ids(EntityType::Vertex)) EXPECT_EQ(m.vertex_curves(v).size(), 3u);
  for (int s : m.ids(EntityType::Surface)) {
    EXPECT_EQ(m.surface_curves(s).size(), 4u);
    EXPECT_EQ(m.surface_vertices(s).size(), 4u);
  }
  auto cv = m.curve_vertices(1);
  EXPECT_NEAR(distance(m.vertex_position(cv[0]), m.vertex_position(cv[1])), 2, 1e-12);
  m.reset();
  EXPECT_EQ(m.count(EntityType::Volume), 0);
  EXPECT_EQ(m.brick(1, 1, 1), 1);
  expect_valid(m);
}

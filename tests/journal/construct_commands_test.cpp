// The journal side of bottom-up geometry and sweeps (journal/src/commands_construct.cpp): every form parses,
// gives the analytic answer and the ids, and every bad form is a one-line error naming the command.
#include <gtest/gtest.h>

#include <cmath>

#include "hexloom/geom/construct.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;

namespace {

void run(Session& s, const std::string& text) {
  std::size_t b = 0;
  while (b < text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    s.execute_line(text.substr(b, e - b));
    b = e + 1;
  }
}

void expect_error(Session& s, const std::string& line, std::initializer_list<const char*> words) {
  std::string e = error_of(s, line);
  ASSERT_FALSE(e.empty()) << "'" << line << "' should fail";
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  for (const char* w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << line << "' -> " << e;
}

bool rel(double got, double want, double tol = 1e-6) { return std::abs(got - want) <= tol * std::abs(want); }

}  // namespace

TEST(ConstructCommands, VertexForms) {
  Quiet q;
  Session s;
  run(s, "create vertex 1 2 3\ncreate vertex 1. 0\ncreate vertex x 0.037 y 0.0 z 0.0\ncreate vertex z 4\ncre vert 5");
  ASSERT_EQ(s.model.count(EntityType::Vertex), 5);
  EXPECT_NEAR(distance(s.model.vertex_position(1), {1, 2, 3}), 0, 1e-12);
  EXPECT_NEAR(distance(s.model.vertex_position(2), {1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(distance(s.model.vertex_position(3), {0.037, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(distance(s.model.vertex_position(4), {0, 0, 4}), 0, 1e-12);
  EXPECT_NEAR(distance(s.model.vertex_position(5), {5, 0, 0}), 0, 1e-12);
  expect_error(s, "create vertex 1 2 3 4", {"create vertex", "4"});
  expect_error(s, "create vertex x", {"create vertex", "coordinate"});
  EXPECT_EQ(s.model.count(EntityType::Vertex), 5);
}

TEST(ConstructCommands, CurveForms) {
  Quiet q;
  Session s;
  run(s, "create vertex 0 0 0\ncreate vertex 1 0 0\ncreate vertex 0 1 0\ncreate vertex -1 0 0\ncreate vertex 0 0 5");
  run(s, "create curve vertex 1 5");                          // 1: line, length 5
  run(s, "create curve arc center vertex 1 2 3");             // 2: quarter circle
  run(s, "create curve arc center vertex 1 2 3 radius 2");    // 3: quarter circle of radius 2
  run(s, "create curve arc three vertex 2 3 4");              // 4: half circle
  run(s, "create curve arc three vertex 2,3,4 full");         // 5: full circle (commas)
  run(s, "create curve spline vertex 2 5 4");                 // 6
  run(s, "create curve circle radius 3 center 0 0 1 zplane"); // 7
  run(s, "create curve arc radius 1 center location 0 0 0 normal 0 0 1 start angle 0 stop angle 180");  // 8
  ASSERT_EQ(s.model.count(EntityType::Curve), 8);
  EXPECT_TRUE(rel(s.model.curve_length(1), 5));
  EXPECT_TRUE(rel(s.model.curve_length(2), M_PI / 2));
  EXPECT_TRUE(rel(s.model.curve_length(3), M_PI));
  EXPECT_TRUE(rel(s.model.curve_length(4), M_PI));
  EXPECT_TRUE(rel(s.model.curve_length(5), 2 * M_PI));
  EXPECT_GT(s.model.curve_length(6), 2.0);
  EXPECT_TRUE(rel(s.model.curve_length(7), 6 * M_PI));
  EXPECT_TRUE(rel(s.model.curve_length(8), M_PI));
  EXPECT_EQ(s.model.curve_vertices(1), (std::array<int, 2>{1, 5}));
  expect_error(s, "create curve vertex 1 2 3", {"create curve vertex", "two vertices"});
  expect_error(s, "create curve vertex 1 1", {"create curve vertex", "coincide"});
  expect_error(s, "create curve arc three vertex 1 2", {"create curve arc three", "three vertices"});
  expect_error(s, "create curve arc center vertex 1 2 4", {"collinear", "normal"});
  expect_error(s, "create curve circle center 0 0 0", {"create curve circle", "radius"});
  expect_error(s, "create curve vertex 1 99", {"vertex 99 does not exist"});
  EXPECT_EQ(s.model.count(EntityType::Curve), 8);
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(ConstructCommands, SurfaceForms) {
  Quiet q;
  Session s;
  run(s, "create vertex 0 0 0\ncreate vertex 2 0 0\ncreate vertex 2 1 0\ncreate vertex 0 1 0");
  run(s, "create surface vertex 1,2,3,4");
  EXPECT_TRUE(rel(s.model.surface_area(1), 2));
  EXPECT_EQ(s.model.count(EntityType::Curve), 4);
  run(s, "create curve circle radius 1 center 5 0 0\ncreate curve circle radius 0.5 center 5 0 0");
  run(s, "create surface curve 5 6");
  EXPECT_TRUE(rel(s.model.surface_area(2), 0.75 * M_PI));
  run(s, "create planar surface with plane yplane offset 0.5");
  EXPECT_EQ(s.model.count(EntityType::Surface), 3);
  run(s, "create planar surface plane normal 0 0 1 point 0 0 7");
  auto p = s.model.surface_plane(4);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->point.z, 7, 1e-12);
  run(s, "create planar surface with plane vertex 1 2 3");
  run(s, "create planar surface with plane surface 1");
  EXPECT_EQ(s.model.count(EntityType::Surface), 6);
  expect_error(s, "create surface vertex 1 2", {"create surface vertex", "at least three"});
  expect_error(s, "create surface curve 1 2 3", {"create surface curve", "closed loops"});
  expect_error(s, "create planar surface with plane wplane", {"create planar", "xplane"});
  expect_error(s, "create midsurface volume 1 surface 1 2", {"create midsurface", "volume 1 is a sheet body"});
  EXPECT_EQ(s.model.count(EntityType::Surface), 6);
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(ConstructCommands, VolumeFromSurfacesAndHeal) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  // six sheets copied from the brick's faces, then closed into a volume
  for (int f = 1; f <= 6; ++f) {
    auto cs = s.model.surface_curves(f);
    std::string line = "create surface curve";
    for (int c : cs) line += " " + std::to_string(c);
    s.execute_line(line);
  }
  s.execute_line("delete volume 1");
  EXPECT_EQ(s.model.count(EntityType::Volume), 6);
  s.execute_line("create volume surface 7 to 12 heal");
  ASSERT_EQ(s.model.ids(EntityType::Volume), (std::vector<int>{8}));
  EXPECT_TRUE(rel(s.model.volume_measure(8), 1));
  EXPECT_EQ(s.model.volume_surfaces(8), (std::vector<int>{7, 8, 9, 10, 11, 12}));
  expect_error(s, "create volume surface 7", {"create volume surface", "at least two"});
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(ConstructCommands, SweepForms) {
  Quiet q;
  Session s;
  run(s, "create vertex 0 0 0\ncreate vertex 1 0 0\ncreate vertex 1 1 0\ncreate vertex 0 1 0\ncreate surface vertex 1 2 3 4");
  s.execute_line("sweep surface 1 perpendicular distance 2");
  EXPECT_TRUE(rel(s.model.volume_measure(1), 2));
  run(s, "create vertex 5 0 0\ncreate vertex 6 0 0\ncreate vertex 6 1 0\ncreate vertex 5 1 0\ncreate surface vertex 9 10 11 12");
  s.execute_line("sweep surface 7 vector 0 0 -1 distance 3");
  EXPECT_TRUE(rel(s.model.volume_measure(2), 3));
  run(s, "create vertex 1 0 10\ncreate vertex 2 0 10\ncreate vertex 2 0 11\ncreate vertex 1 0 11\ncreate surface vertex 17 18 19 20");
  s.execute_line("sweep surface 13 axis 0 0 0 0 0 1 angle 180");
  EXPECT_TRUE(rel(s.model.volume_measure(3), 1.5 * M_PI));
  run(s, "create vertex 10 0 0\ncreate vertex 11 0 0\ncreate vertex 11 1 0\ncreate vertex 10 1 0\ncreate surface vertex 25 26 27 28");
  run(s, "create vertex 10.5 0.5 0\ncreate vertex 10.5 0.5 2\ncreate curve vertex 29 30");
  const int path = s.model.last_id(EntityType::Curve);
  s.execute_line("sweep surface " + std::to_string(s.model.last_id(EntityType::Surface)) + " along curve " + std::to_string(path));
  EXPECT_TRUE(rel(s.model.volume_measure(4), 2));
  run(s, "create vertex 20 0 0\ncreate vertex 21 0 0\ncreate curve vertex 31 32");
  const int c = s.model.last_id(EntityType::Curve);
  s.execute_line("sweep curve " + std::to_string(c) + " vector 0 1 0 distance 4");
  EXPECT_TRUE(rel(s.model.surface_area(s.model.last_id(EntityType::Surface)), 4));
  s.execute_line("sweep curve " + std::to_string(c) + " zaxis angle 90");
  EXPECT_EQ(s.model.count(EntityType::Volume), 6);
  expect_error(s, "sweep surface 1", {"sweep surface", "vector, perpendicular"});
  expect_error(s, "sweep surface 1 perpendicular", {"sweep surface 1", "distance"});
  expect_error(s, "sweep volume 1 vector 0 0 1", {"only surfaces and curves"});
  expect_error(s, "sweep surface 1 along curve 999", {"path curve 999"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 6);
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(ConstructCommands, DeleteFreeEntities) {
  Quiet q;
  Session s;
  run(s, "create vertex 0 0 0\ncreate vertex 1 0 0\ncreate vertex 2 0 0\ncreate curve vertex 1 2");
  s.execute_line("delete vertex 3");
  EXPECT_FALSE(s.model.exists(EntityType::Vertex, 3));
  expect_error(s, "delete vertex 1", {"delete vertex 1", "used by curve 1"});
  s.execute_line("delete curve 1");
  EXPECT_EQ(s.model.count(EntityType::Vertex), 0);
  run(s, "create planar surface with plane zplane");
  s.execute_line("delete surface 1");
  EXPECT_EQ(s.model.count(EntityType::Volume), 0);
  s.execute_line("brick x 1");
  expect_error(s, "delete surface 2", {"delete surface 2", "belongs to volume"});
  EXPECT_EQ(s.model.count(EntityType::Surface), 6);
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(ConstructCommands, MidsurfaceOfAPlate) {
  Quiet q;
  Session s;
  s.execute_line("brick x 4 y 2 z 0.5");
  s.execute_line("create midsurface volume 1 surface 1 2");  // +z and -z faces
  ASSERT_EQ(s.model.count(EntityType::Surface), 7);
  EXPECT_TRUE(rel(s.model.surface_area(7), 8));
  EXPECT_NEAR(s.model.bbox(EntityType::Surface, 7).center().z, 0, 1e-12);
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
  expect_error(s, "create midsurface volume 1 surface 1 3", {"create midsurface", "not parallel"});
  s.execute_line("cylinder height 2 radius 1");
  expect_error(s, "create midsurface volume 3 surface 8 10", {"create midsurface", "surface 10 is not planar"});
  expect_error(s, "create midsurface volume 3 surface 1 8", {"surface 1 is not a surface of volume 3"});
  expect_error(s, "create midsurface volume 1 surface 1", {"create midsurface", "two surfaces"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 3);
  EXPECT_TRUE(check_valid(s.model).empty());
}

// Shapes carrying a TopLoc_Location (assemblies in STEP/BREP files, P16): evaluation must apply it once.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

TEST(GeomLocated, ImportedLocatedBrickEvaluatesInTheMovedFrame) {
  Model src;
  src.brick(2, 2, 2);
  std::string path = tmp_path("located_src.brep");
  src.export_file(path, {}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // one location: translation by (10, 0, 0), applied to the root shape reference "+N 0" at the end
  const std::string loc = "Locations 1\n1\n  1 0 0 10\n  0 1 0 0\n  0 0 1 0\n";
  ASSERT_NE(text.find("Locations 0\n"), std::string::npos);
  text.replace(text.find("Locations 0\n"), 12, loc);
  const size_t plus = text.rfind('+');  // the root reference "+<shape> <location>" ends the file
  ASSERT_NE(plus, std::string::npos);
  std::istringstream ref(text.substr(plus + 1));
  int shape = 0, location = -1;
  ref >> shape >> location;
  ASSERT_GT(shape, 0);
  ASSERT_EQ(location, 0);
  text = text.substr(0, plus) + "+" + std::to_string(shape) + " 1 \n";
  std::string moved = tmp_path("located.brep");
  std::ofstream(moved) << text;
  Model m;
  auto res = m.import_file(moved);
  ASSERT_EQ(res.volumes.size(), 1u);
  int v = res.volumes[0];
  EXPECT_NEAR(distance(m.bbox(EntityType::Volume, v).center(), {10, 0, 0}), 0, 1e-9);
  // every curve: arc length round trip and projection in the moved frame
  for (int c : m.volume_curves(v)) {
    Vec3 mid = m.curve_point_at_length(c, 1.0);
    EXPECT_GT(mid.x, 8.9);
    EXPECT_NEAR(m.curve_length_at_point(c, mid), 1.0, 1e-9) << "curve " << c;
    EXPECT_NEAR(m.project_to_curve(c, mid).distance, 0, 1e-9);
  }
  for (int s : m.volume_surfaces(v)) {
    Projection ip = m.surface_interior_point(s);
    EXPECT_GT(ip.point.x, 8.9);
    Vec3 n = m.surface_normal(s, ip.u, ip.v);
    EXPECT_EQ(m.classify_point(v, ip.point + n * 1e-3), PointClass::Out);
    Projection pr = m.project_to_surface(s, ip.point + n * 0.5);
    EXPECT_NEAR(pr.distance, 0.5, 1e-9);
    for (int c : m.surface_curves(s)) {
      auto r = m.curve_parameter_range(c);
      auto uv = m.curve_uv_on_surface(c, s, r[0]);
      EXPECT_NEAR(distance(m.surface_point(s, uv[0], uv[1]), m.curve_point(c, r[0])), 0, 1e-9);
    }
  }
  expect_valid(m);
}

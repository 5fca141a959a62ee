// CAD exchange: STEP / IGES / BREP round trips, units, overwrite, healing, bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

namespace {
/// brick 10 minus cylinder r2: 7 faces
int holed_brick(Model& m) {
  int b = m.brick(10, 10, 10), c = m.cylinder(10, 2);
  m.subtract({c}, {b});
  return b;
}
void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace

class GeomExchangeRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(GeomExchangeRoundTrip, KeepsVolumeAndFaceCount) {
  Model m;
  int v = holed_brick(m);
  const double vol = m.volume_measure(v);
  std::string path = tmp_path(std::string("roundtrip.") + GetParam());
  std::filesystem::remove(path);
  m.export_file(path, {}, {});
  ASSERT_TRUE(std::filesystem::exists(path));
  Model r;
  ImportResult res = r.import_file(path);
  ASSERT_EQ(res.volumes.size(), 1u);
  EXPECT_TRUE(rel_near(r.volume_measure(res.volumes[0]), vol));
  EXPECT_EQ(r.volume_surfaces(res.volumes[0]).size(), 7u);
  EXPECT_EQ(r.volume_curves(res.volumes[0]).size(), m.volume_curves(v).size());
  EXPECT_NEAR(distance(r.bbox(EntityType::Volume, 1).hi, {5, 5, 5}), 0, 1e-6);
  if (std::string(GetParam()) != "brep") {
    EXPECT_EQ(res.unit, "MM");
  }
  expect_valid(r);
}
INSTANTIATE_TEST_SUITE_P(Formats, GeomExchangeRoundTrip, ::testing::Values("step", "iges", "brep"));

TEST(GeomExchange, StepUnitIsReportedAndNumbersKept) {
  Model m;
  m.brick(10, 20, 30);
  std::string path = tmp_path("inch.step");
  m.export_file(path, {}, {.overwrite = true, .unit = "inch", .iges_surfaces = false});
  Model r;
  ImportResult res = r.import_file(path);
  EXPECT_EQ(res.unit, "INCH");
  EXPECT_DOUBLE_EQ(res.unit_to_mm, 25.4);
  EXPECT_EQ(r.model_unit(), "INCH");
  Vec3 s = r.bbox(EntityType::Volume, res.volumes[0]).size();  // numbers as written, not converted to mm
  EXPECT_NEAR(s.x, 10, 1e-6);
  EXPECT_NEAR(s.z, 30, 1e-6);
  // re-export from the INCH model labels the numbers INCH again
  std::string again = tmp_path("inch2.step");
  r.export_file(again, {}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  Model r2;
  EXPECT_EQ(r2.import_file(again).unit, "INCH");
  EXPECT_NEAR(r2.bbox(EntityType::Volume, 1).size().y, 20, 1e-6);
  expect_valid(r2);
}

TEST(GeomExchange, ExportRefusesExistingFileWithoutOverwrite) {
  Model m;
  m.brick(1, 1, 1);
  std::string path = tmp_path("exists.brep");
  m.export_file(path, {}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  EXPECT_THROW(m.export_file(path), GeometryError);
  m.brick(2, 2, 2);
  m.export_file(path, {2}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  Model r;
  auto res = r.import_file(path);
  ASSERT_EQ(res.volumes.size(), 1u);
  EXPECT_TRUE(rel_near(r.volume_measure(1), 8));
  for (auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find("exists.brep.tmp"), std::string::npos) << "temporary file left";
  EXPECT_THROW(m.export_file(tmp_path("x.unknown"), {}, {.overwrite = true, .unit = "", .iges_surfaces = false}), GeometryError);
}

TEST(GeomExchange, IgesLooseFacesAreSewnIntoASolid) {
  Model m;
  int v = holed_brick(m);
  std::string path = tmp_path("faces.igs");
  m.export_file(path, {}, {.overwrite = true, .unit = "", .iges_surfaces = true});
  Model raw;
  EXPECT_THROW(raw.import_file(path, {.heal = false}), GeometryError);  // only loose faces
  Model r;
  ImportResult res = r.import_file(path);
  ASSERT_EQ(res.volumes.size(), 1u);
  EXPECT_EQ(res.unused_faces, 0);
  EXPECT_TRUE(rel_near(r.volume_measure(1), m.volume_measure(v), 1e-5));
  EXPECT_EQ(r.volume_surfaces(1).size(), 7u);
  expect_valid(r);
}

TEST(GeomExchange, BadFilesGiveErrorsNamingTheFile) {
  Model m;
  auto expect_error_naming = [&](const std::string& path) {
    try {
      m.import_file(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expect_error_naming(tmp_path("does_not_exist.step"));
  std::string empty = tmp_path("empty.step");
  write_text(empty, "");
  expect_error_naming(empty);
  std::string garbage = tmp_path("garbage.step");
  write_text(garbage, "this is not a step file\n\x01\x02\x03 garbage;;;(((\n");
  expect_error_naming(garbage);
  std::string garbage_igs = tmp_path("garbage.igs");
  write_text(garbage_igs, "garbage garbage\n");
  expect_error_naming(garbage_igs);
  std::string garbage_brep = tmp_path("garbage.brep");
  write_text(garbage_brep, "CASCADE Topology V1, (c) Matra-Datavision\nLocations 3\nbroken");
  expect_error_naming(garbage_brep);
  // truncated STEP: the first half of a valid file
  Model src;
  holed_brick(src);
  std::string full = tmp_path("full.step");
  src.export_file(full, {}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  std::ifstream in(full, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string cut = tmp_path("truncated.step");
  write_text(cut, text.substr(0, text.size() / 2));
  expect_error_naming(cut);
  EXPECT_EQ(m.count(EntityType::Volume), 0);
}

TEST(GeomExchange, IgesUnitIsReportedAndBrepHasNone) {
  Model m;
  m.brick(10, 20, 30);
  std::string path = tmp_path("inch.igs");
  m.export_file(path, {}, {.overwrite = true, .unit = "INCH", .iges_surfaces = false});
  Model r;
  ImportResult res = r.import_file(path);
  EXPECT_EQ(res.unit, "INCH");
  EXPECT_NEAR(r.bbox(EntityType::Volume, res.volumes[0]).size().y, 20, 1e-6);
  std::string b = tmp_path("nounit.brep");
  m.export_file(b, {}, {.overwrite = true, .unit = "", .iges_surfaces = false});
  Model rb;
  EXPECT_EQ(rb.import_file(b).unit, "");
  EXPECT_EQ(rb.model_unit(), "");
  expect_valid(r);
}

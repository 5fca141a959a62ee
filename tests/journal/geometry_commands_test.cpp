// Geometry journal commands parsed and executed through a Session (the geom layer's own tests cover the
// OCCT side; these check the CUBIT syntax forms and the id rules as a journal sees them).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
void run(Session& s, const std::string& text) { s.run_text(text, "test.jou"); }
}  // namespace

TEST(GeometryCommands, PrimitivesHaveAnalyticVolumes) {
  Quiet q;
  Session s;
  run(s,
      "brick x 2 y 3 z 4\n"
      "cylinder height 5 radius 1\n"
      "sphere radius 2\n"
      "torus major 3 minor 1\n"
      "frustum height 2 radius 2 top 1\n"
      "create prism height 2 sides 6 radius 1\n"
      "pyramid height 3 sides 4 radius 1 top 0\n"
      "cyl rad 6 z 1\n");
  EXPECT_LT(rel(s.model.volume_measure(1), 24), 1e-6);
  EXPECT_LT(rel(s.model.volume_measure(2), M_PI * 5), 1e-6);
  EXPECT_LT(rel(s.model.volume_measure(3), 4.0 / 3 * M_PI * 8), 1e-6);
  EXPECT_LT(rel(s.model.volume_measure(4), 2 * M_PI * M_PI * 3), 1e-6);
  EXPECT_LT(rel(s.model.volume_measure(5), M_PI * 2 / 3 * (4 + 2 + 1)), 1e-6);
  EXPECT_LT(rel(s.model.volume_measure(6), 2 * 1.5 * std::sqrt(3.0)), 1e-6);  // hexagon area 3*sqrt(3)/2 r^2
  EXPECT_LT(rel(s.model.volume_measure(7), 3 * 2.0 / 3), 1e-6);              // square of circumradius 1: area 2
  EXPECT_LT(rel(s.model.volume_measure(8), M_PI * 36), 1e-6);
}

TEST(GeometryCommands, SubtractUniteWebcutAndCompress) {
  Quiet q;
  Session s;
  run(s, "brick x 10\ncylinder height 12 radius 2\nsubtract 2 from 1\n");
  EXPECT_LT(rel(s.model.volume_measure(1), 1000 - M_PI * 4 * 10), 1e-6);
  EXPECT_FALSE(s.model.exists(EntityType::Volume, 2));
  run(s, "brick x 4\nbrick x 4\nmove volume 4 x 2\nunite volume 3 4\n");
  auto vols = s.model.ids(EntityType::Volume);
  ASSERT_EQ(vols.size(), 2u);
  EXPECT_LT(rel(s.model.volume_measure(vols[1]), 4 * 4 * 6), 1e-6);
  run(s, "compress ids\n");
  EXPECT_EQ(s.model.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  Session w;
  run(w, "brick x 10\nwebcut volume 1 with plane xplane offset 1 imprint merge\n");
  ASSERT_EQ(w.model.ids(EntityType::Volume).size(), 2u);
  int shared = 0;
  for (int f : w.model.ids(EntityType::Surface))
    if (w.model.surface_volumes(f).size() == 2) ++shared;
  EXPECT_EQ(shared, 1);
  EXPECT_NEAR(w.model.volume_measure(1) + w.model.volume_measure(2), 1000, 1e-6);
}

TEST(GeometryCommands, TransformWordOrdersAndCopies) {
  Quiet q;
  Session s;
  run(s, "brick x 2\nvolume 1 move x 1 y 2 z 3\n");
  EXPECT_NEAR(s.model.bbox(EntityType::Volume, 1).center().x, 1, 1e-9);
  EXPECT_NEAR(s.model.bbox(EntityType::Volume, 1).center().z, 3, 1e-9);
  run(s, "move volume 1 location 0 0 0\nvolume 1 move 1 -0.5\n");
  EXPECT_NEAR(s.model.bbox(EntityType::Volume, 1).center().y, -0.5, 1e-9);
  run(s, "volume 1 copy move x 5\n");
  ASSERT_TRUE(s.model.exists(EntityType::Volume, 2));
  EXPECT_NEAR(s.model.bbox(EntityType::Volume, 2).center().x, 6, 1e-9);
  run(s, "brick x 4 y 1 z 1\nrotate volume 3 angle 90 about z\nvolume 3 rotate 90 about x\n");
  auto b = s.model.bbox(EntityType::Volume, 3).size();
  EXPECT_NEAR(b.x, 1, 1e-6);
  EXPECT_NEAR(b.y, 1, 1e-6);
  EXPECT_NEAR(b.z, 4, 1e-6);
  run(s, "volume 3 scale 2\nvolume 3 reflect x\n");
  EXPECT_NEAR(s.model.volume_measure(3), 32, 1e-6);
}

TEST(GeometryCommands, NamesAndAprepro) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nbrick x 2\nvolume 2 name \"core\"\nvolume core size 0.5\n#{n = NumVolumes()}\n#{last = Id(\"volume\")}\n");
  ASSERT_TRUE(s.specs.volumes.count(2));
  EXPECT_EQ(std::get<double>(*s.aprepro.find("n")), 2.0);
  EXPECT_EQ(std::get<double>(*s.aprepro.find("last")), 2.0);
  EXPECT_THROW(run(s, "volume nosuchname size 1\n"), ReportedError);
}

TEST(GeometryCommands, StepRoundTripAndBadFiles) {
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / ("hexloom_geomcmd_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string f = (dir / "part.step").string();
  Session s;
  run(s, "brick x 10\ncylinder height 12 radius 2\nsubtract 2 from 1\nexport step '" + f + "' overwrite\n");
  EXPECT_THROW(run(s, "export step '" + f + "'\n"), ReportedError);  // exists, no overwrite
  Session r;
  run(r, "import step '" + f + "'\n");
  ASSERT_EQ(r.model.ids(EntityType::Volume).size(), 1u);
  EXPECT_LT(rel(r.model.volume_measure(1), 1000 - M_PI * 40), 1e-6);
  EXPECT_EQ(r.model.volume_surfaces(1).size(), s.model.volume_surfaces(1).size());
  std::string bad = (dir / "garbage.step").string();
  std::ofstream(bad) << "ISO-10303-21;\nHEADER;\nthis is not step\n";
  Session g;
  try {
    run(g, "import step '" + bad + "'\n");
    FAIL() << "garbage STEP must fail";
  } catch (const ReportedError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.step"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(GeometryCommands, AnOpenTubeOfLooseFacesInAStepFileIsNoVolume) {
  // Gmsh's thrusections demo writes uncapped lofts as STEP surface models; `heal` sews loose faces into solids, and
  // an open tube of two half-cylinders was taken for a volume (measure 4.19, its surface mesh not closed)
  std::vector<std::string> warnings;
  auto old = log::set_sink([&](log::Level l, std::string_view, std::string_view msg) {
    if (l == log::Level::Warning) warnings.emplace_back(msg);
  });
  char tmpl[] = "/tmp/hexloom_opentube_XXXXXX";
  const std::filesystem::path dir = mkdtemp(tmpl);
  const std::string f = (dir / "tube.step").string(), g = (dir / "tube_and_brick.step").string();
  Session s;
  run(s, "create curve arc radius 1 center location 0 0 0 normal 0 0 1 start angle 0 stop angle 180\n"
         "create curve arc radius 1 center location 0 0 0 normal 0 0 1 start angle 180 stop angle 360\n"
         "sweep curve 1 2 vector 0 0 1 distance 2\n"
         "export step '" + f + "' overwrite\n"
         "brick x 1\nmove volume 3 x 5\n"
         "export step '" + g + "' overwrite\n");
  Session r;
  std::string err;
  try {
    run(r, "import step '" + f + "' heal\n");
  } catch (const ReportedError& e) {
    err = e.what();
  }
  Session both;
  run(both, "import step '" + g + "' heal\n");
  log::set_sink(old);
  std::filesystem::remove_all(dir);
  EXPECT_NE(err.find("holds no solid"), std::string::npos) << err;
  EXPECT_TRUE(r.model.ids(EntityType::Volume).empty());
  ASSERT_EQ(both.model.ids(EntityType::Volume).size(), 1u) << "the brick only";
  EXPECT_LT(rel(both.model.volume_measure(both.model.ids(EntityType::Volume).front()), 1), 1e-9);
  int named = 0;
  for (const std::string& w : warnings) named += w.find("2 face(s) do not bound a solid") != std::string::npos;
  EXPECT_EQ(named, 2) << "both imports skip the tube's two faces";
}

TEST(GeometryCommands, MeshedGeometryCannotBeChanged) {
  Quiet q;
  Session s;
  run(s, "brick x 2\nvolume 1 interval 1\nmesh volume 1\n");
  try {
    run(s, "webcut volume 1 with plane xplane\n");
    FAIL();
  } catch (const ReportedError& e) {
    EXPECT_NE(std::string(e.what()).find("is meshed"), std::string::npos);
  }
}

TEST(GeometryCommands, AWebcutThatCutsNothingSaysSo) {
  std::vector<std::string> warnings;
  auto old = log::set_sink([&](log::Level l, std::string_view, std::string_view msg) {
    if (l == log::Level::Warning) warnings.emplace_back(msg);
  });
  Session s;
  run(s, "brick x 1\nwebcut volume 1 with plane xplane offset 5\n");
  log::set_sink(old);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "webcut: no volume was cut (the tool misses volume 1)");
  EXPECT_EQ(s.model.ids(geom::EntityType::Volume).size(), 1u);
}

TEST(GeometryCommands, TheBenchmarkPartJournalsBuildTheirParts) {
  // bench/cad/parts: the parts of the real-CAD benchmark (bench/cad/corpus.sh) are built by journals; an id rule that
  // changes (unite keeping the first volume's id) must not break them unnoticed
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(HEXLOOM_SOURCE_DIR) / "bench" / "cad" / "parts";
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".jou") continue;
    SCOPED_TRACE(e.path().filename().string());
    ++n;
    Quiet q;
    Session s;
    EXPECT_EQ(s.run_file(e.path().string()), 0);
    EXPECT_GE(s.model.ids(geom::EntityType::Volume).size(), 1u);
  }
  EXPECT_GE(n, 9u);
}

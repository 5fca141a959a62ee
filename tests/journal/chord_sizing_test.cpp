// Chord sizing of the automatic sizes (`set auto size volume tolerance <f>`, issue 13 item 3): a curved curve gets
// intervals enough that the chords of its volume's curved faces change the volume by at most the fraction f. Known
// answers on a cylinder of radius 1 and height 2 (V = 2 pi, curved area 4 pi, so the allowed sagitta is 0.75 f and a
// circle needs ceil(2 pi / (2 acos(1 - 0.75 f))) intervals), the mesh read back from the Exodus file, and the
// setting's errors with the journal line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "fixtures/exodus_checks.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using geom::EntityType;
using hexloom::journal::test::error_of;
using hexloom::journal::test::Quiet;

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

/// Intervals of the circles of the model (every circle must have the same count).
int circle_intervals(const Session& s) {
  int n = -1;
  for (int c : s.model.ids(EntityType::Curve))
    if (s.model.curve_kind(c) == geom::CurveKind::Circle) {
      const int k = static_cast<int>(s.mesh.curve_nodes.at(c).size()) - 1;
      EXPECT_TRUE(n < 0 || n == k) << "curve " << c << ": " << k << " intervals, another circle " << n;
      n = k;
    }
  return n;
}

/// The cylinder meshed with `scheme auto` at the coarsest automatic size, after `setting` (if any), exported to a
/// fresh directory and checked (valid all-hex file, min scaled Jacobian 0.2). @return the mesh volume.
double meshed_cylinder(Session& s, const std::string& setting, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("hexloom_chord_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path exo = dir / "cylinder.e";
  if (!setting.empty()) s.execute_line(setting);
  s.execute_line("cylinder height 2 radius 1");
  s.execute_line("volume 1 size auto factor 10");
  s.execute_line("volume 1 scheme auto");
  s.execute_line("mesh volume 1");
  s.execute_line("block 1 volume 1");
  s.execute_line("export mesh '" + exo.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  const hexloom::test::ExodusFacts got = hexloom::test::expect_valid_exodus(exo, want);
  fs::remove_all(dir);
  return got.volume;
}

}  // namespace

TEST(ChordSizing, ChordIntervalsAndSagittaLimitHaveTheirKnownValues) {
  // a quarter circle of radius 2 split into two chords of pi/4 each has sagitta 2 (1 - cos(pi/8))
  const double s2 = 2 * (1 - std::cos(kPi / 8));
  EXPECT_EQ(surfmesh::chord_intervals(kPi, kPi / 2, s2 * 1.0001), 2);
  EXPECT_EQ(surfmesh::chord_intervals(kPi, kPi / 2, s2 * 0.9999), 3);
  EXPECT_EQ(surfmesh::chord_intervals(5, 0, 1e-3), 1) << "a straight curve";
  EXPECT_EQ(surfmesh::chord_intervals(kPi, kPi / 2, 3), 1) << "a sagitta beyond the radius";
  Quiet q;
  Session s;
  s.execute_line("cylinder height 2 radius 1");
  EXPECT_NEAR(surfmesh::sagitta_limit(s.model, s.specs, 1), 0.75 * 0.01, 1e-9) << "1.5 f V / A, f = 0.01 by default";
  s.specs.volume_tolerance = 0.04;
  EXPECT_NEAR(surfmesh::sagitta_limit(s.model, s.specs, 1), 0.75 * 0.04, 1e-9);
  s.specs.volume_tolerance = 0;
  EXPECT_TRUE(std::isinf(surfmesh::sagitta_limit(s.model, s.specs, 1))) << "off";
  s.execute_line("brick x 1");
  EXPECT_TRUE(std::isinf(surfmesh::sagitta_limit(s.model, s.specs, 2))) << "no curved face";
}

// At factor 10 the size (2.43) gives a circle 2.6 intervals; the quarter-turn rule (2 each) makes 8 and the mesh
// holds 10 % less than the cylinder. With the default tolerance 0.01 a circle needs 26 intervals (sagitta 0.0075)
// and the swept mesh is within 1 % of 2 pi; with 0.05, 12 intervals and within 5 %.
TEST(ChordSizing, CoarseCylinderGetsTheChordCountAndItsVolumeIsWithinTheTolerance) {
  Quiet q;
  {
    Session s;
    const double v = meshed_cylinder(s, "set auto size volume tolerance off", "off");
    EXPECT_EQ(circle_intervals(s), 8) << "2 per quarter circle";
    EXPECT_LT(v, 0.95 * 2 * kPi) << "an octagon prism";
  }
  {
    Session s;
    const double v = meshed_cylinder(s, "", "default");
    const int n = circle_intervals(s);
    EXPECT_GE(n, 26);
    EXPECT_LE(n, 28) << "not more than the matching's even count needs";
    EXPECT_GE(n, 4 * s.specs.arc_intervals) << "at least k per quarter circle";
    EXPECT_NEAR(v, 2 * kPi, 0.01 * 2 * kPi);
    EXPECT_LT(v, 2 * kPi) << "inscribed polygons";
    std::size_t quads = 0;
    for (int f : s.model.volume_surfaces(1)) quads += s.mesh.surface_quads.at(f).size();
    EXPECT_EQ(quads % 2, 0u) << "the volume's surface mesh is even";
  }
  {
    Session s;
    const double v = meshed_cylinder(s, "set auto size volume tolerance 0.05", "005");
    const int n = circle_intervals(s);
    EXPECT_GE(n, 12);
    EXPECT_LE(n, 14);
    EXPECT_NEAR(v, 2 * kPi, 0.05 * 2 * kPi);
  }
}

TEST(ChordSizing, VolumeToleranceIsSetAndBadValuesNameTheJournalLine) {
  Quiet q;
  Session s;
  EXPECT_DOUBLE_EQ(s.specs.volume_tolerance, 0.01);
  s.execute_line("set auto size volume tolerance 0.02");
  EXPECT_DOUBLE_EQ(s.specs.volume_tolerance, 0.02);
  s.execute_line("set auto size volume tolerance off");
  EXPECT_DOUBLE_EQ(s.specs.volume_tolerance, 0);
  s.execute_line("set auto size volume tolerance 0.01");
  for (const char* bad : {"set auto size volume tolerance -0.01", "set auto size volume tolerance 1"})
    EXPECT_NE(error_of(s, bad).find("is not a fraction of the volume"), std::string::npos) << bad;
  EXPECT_FALSE(error_of(s, "set auto size volume tolerance").empty()) << "a value is needed";
  EXPECT_FALSE(error_of(s, "set auto size volume tolerance 0.01 extra").empty());
  EXPECT_DOUBLE_EQ(s.specs.volume_tolerance, 0.01) << "a refused value leaves the setting";
  try {
    s.run_text("brick x 1\nset auto size volume tolerance 2\nbrick x 2\n", "tol.jou");
    FAIL() << "should fail";
  } catch (const ReportedError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("tol.jou:2: error:", 0), 0u) << m;
    EXPECT_NE(m.find("volume tolerance: 2 is not a fraction"), std::string::npos) << m;
  }
  EXPECT_EQ(s.model.count(EntityType::Volume), 1) << "the journal stops at the bad line";
  EXPECT_DOUBLE_EQ(s.specs.volume_tolerance, 0.01);
}

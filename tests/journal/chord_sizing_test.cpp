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
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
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

// A tube of radius 10 and wall 0.1 (V / A = 0.05, half the wall): the bound 1.5 f V / A alone allowed a sagitta of
// 7.5e-4 and gave each circle 258 intervals where the quarter-turn rule gives 8. The chords of the two walls cancel
// (n chords a circle keep n sin(2 pi / n) / 2 pi of the tube's volume, as of a solid cylinder), so the sagitta is no
// less than a solid cylinder's, 0.75 f r: 26 intervals a circle, and the swept tube within 1 % of the CAD volume.
TEST(ChordSizing, ThinWalledTubeKeepsTheSolidCylindersCountAndItsVolume) {
  Quiet q;
  Session s;
  s.execute_line("cylinder height 20 radius 10");
  s.execute_line("cylinder height 20 radius 9.9");
  s.execute_line("subtract volume 2 from volume 1");
  const double cad = s.model.volume_measure(1);
  EXPECT_NEAR(surfmesh::sagitta_limit(s.model, s.specs, 1), 1.5 * 0.01 * cad / (2 * kPi * 19.9 * 20), 1e-9);
  EXPECT_NEAR(surfmesh::chord_sagitta(s.model, s.specs, {1}, 10), 0.75 * 0.01 * 10, 1e-12) << "the floor";
  EXPECT_NEAR(surfmesh::chord_sagitta(s.model, s.specs, {1}, 10, true), 0.25 * 0.01 * 10, 1e-12) << "two-way floor";
  const surfmesh::CurvatureIntervals ci = surfmesh::curvature_intervals(s.model, s.specs, {1}, 2 * kPi * 10, 2 * kPi);
  EXPECT_EQ(ci.quarter_turn, 8);
  EXPECT_EQ(ci.chord, surfmesh::chord_intervals(2 * kPi, 2 * kPi, 0.0075)) << "a solid cylinder's count";
  EXPECT_EQ(ci.chord, 26);

  const fs::path dir = fs::temp_directory_path() / ("hexloom_chord_tube_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path exo = dir / "tube.e";
  s.execute_line("volume 1 size auto factor 5");
  s.execute_line("volume 1 scheme auto");
  s.execute_line("mesh volume 1");
  const int n = circle_intervals(s);
  EXPECT_GE(n, 26);
  EXPECT_LE(n, 28) << "bounded: before, 258";
  s.execute_line("block 1 volume 1");
  s.execute_line("export mesh '" + exo.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  const hexloom::test::ExodusFacts got = hexloom::test::expect_valid_exodus(exo, want);
  fs::remove_all(dir);
  EXPECT_NEAR(got.volume, cad, 0.01 * cad);
  EXPECT_LT(got.volume, cad) << "inscribed polygons on both walls";
}

// The layers of a revolution sweep follow the same size rules as the curves: the volume's automatic size comes before
// `set auto size default` (before, the layers used the default: 94 layers at 0.05 here), and the curvature rules apply
// to it. A unit square 2.5 to 3.5 from the y axis turned a quarter: at factor 10 (size 1.12, 4 layers over the
// centroid's path 4.71) the outer arc (radius 3.5) needs the chord count at the floor 0.75 f r (the bound 1.5 f V / A
// is 0.0075), 7, and the outer linking curve asks for the same count.
TEST(ChordSizing, RevolutionSweepLayersUseTheVolumesAutomaticSizeBeforeTheDefault) {
  Quiet q;
  Session s;
  s.execute_line("create surface rectangle width 1 height 1 zplane");
  s.execute_line("move surface 1 x 3");
  s.execute_line("sweep surface 1 axis 0 0 0 0 1 0 angle 90");
  s.execute_line("volume 1 scheme sweep");
  s.execute_line("set auto size default 0.5");
  s.execute_line("mesh volume 1");
  int outer = 0;  // the outer linking arc
  for (int c : s.model.ids(EntityType::Curve))
    if (s.model.curve_kind(c) == geom::CurveKind::Circle &&
        (outer == 0 || s.model.curve_length(c) > s.model.curve_length(outer) + 1e-9))
      outer = c;
  ASSERT_GT(outer, 0);
  EXPECT_NEAR(s.model.curve_length(outer), 3.5 * kPi / 2, 1e-6);
  EXPECT_EQ(static_cast<int>(s.mesh.curve_nodes.at(outer).size()) - 1, 9) << "an explicit default: 4.71 / 0.5";
  s.execute_line("delete mesh");
  s.execute_line("set auto size default 0.05");
  s.execute_line("volume 1 size auto factor 10");
  const int want = surfmesh::chord_intervals(3.5 * kPi / 2, kPi / 2, 0.75 * 0.01 * 3.5);
  EXPECT_EQ(want, 7);
  EXPECT_EQ(surfmesh::curve_target(s.model, s.mesh, s.specs, outer).target, want) << "the same rules on the curve";
  s.execute_line("mesh volume 1");
  EXPECT_EQ(static_cast<int>(s.mesh.curve_nodes.at(outer).size()) - 1, want);
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 7u) << "a 1 x 1 source at factor 10, 7 layers";
  for (int f : s.model.volume_surfaces(1)) {
    const surfmesh::SurfaceQuality sq = surfmesh::surface_quality(s.model, s.mesh, f);
    EXPECT_EQ(sq.inverted, 0u) << "surface " << f;
  }
}

// A face that curves one way inside (a half tube's outer face with a radial hole, radius 2, meshed with the hole
// scheme): its rings follow the curvature rules across it at the one-way sagitta. Before, the smallest radius of
// curvature of cylinders was taken as infinite, so the one-way branch could not run and the rings were the size's 3.
TEST(ChordSizing, HoleSchemeOnACylinderFaceFollowsItsCurvatureOneWay) {
  Quiet q;
  Session s;
  for (const char* line : {"cylinder height 6 radius 2", "cylinder height 6 radius 1.8", "subtract volume 2 from volume 1",
                           "webcut volume 1 with plane yplane", "delete volume 3", "cylinder height 10 radius 0.6",
                           "rotate volume 4 angle 90 about x", "subtract volume 4 from volume 1",
                           "volume 1 size auto factor 5"})
    s.execute_line(line);
  int face = 0;  // the outer cylinder face, with the hole
  for (int f : s.model.volume_surfaces(1))
    if (s.model.surface_kind(f) == geom::SurfaceKind::Cylinder &&
        (face == 0 || s.model.surface_area(f) > s.model.surface_area(face)))
      face = f;
  ASSERT_GT(face, 0);
  ASSERT_EQ(s.model.surface_loops(face).size(), 2u);
  s.execute_line("surface " + std::to_string(face) + " scheme hole");
  double perimeter[2] = {0, 0};
  const auto loops = s.model.surface_loops(face);
  for (int l = 0; l < 2; ++l)
    for (const auto& cu : loops[l]) perimeter[l] += s.model.curve_length(cu.curve);
  const double dist = s.model.surface_area(face) / (0.5 * (perimeter[0] + perimeter[1]));
  auto rings_at = [&](double r, bool two_way) {
    const double h = std::min(surfmesh::auto_size(s.model, 5), surfmesh::curvature_spacing(s.model, s.specs, {1}, r, two_way));
    return static_cast<int>(std::ceil(dist / h - 0.05));
  };
  const int size_only = static_cast<int>(std::lround(dist / surfmesh::auto_size(s.model, 5)));
  // the 7 x 7 grid measures the radius from chords of 30 degrees: 2 sin(15 deg) / (pi / 12) = 1.977
  const int lo = rings_at(2.0, false), hi = rings_at(1.95, false);
  ASSERT_GT(lo, size_only) << "the case distinguishes the curvature from the size";
  ASSERT_LT(hi, rings_at(2.0, true)) << "and one way from two ways";
  const auto reports = surfmesh::mesh_surfaces(s.model, s.mesh, s.specs, {face});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_GE(reports[0].hole_rings, lo) << to_string(reports[0]);
  EXPECT_LE(reports[0].hole_rings, hi) << to_string(reports[0]);
  const surfmesh::SurfaceQuality sq = surfmesh::surface_quality(s.model, s.mesh, face);
  EXPECT_EQ(sq.inverted, 0u);
  EXPECT_GT(sq.min_scaled_jacobian, 0.3);
}

// A quarter cylinder of radius 0.3 and height 0.42 next to a 10-cube (the automatic size, 1.7, comes from the cube):
// each 90-degree arc gets the chord count (6 or 7 intervals at the floor 0.75 f r) and each radial line 0.3 long one
// interval, and the advancing front found no row on the sectors' 8-node fronts: 4 quads with min scaled Jacobian 0.20
// (Gmsh's primitives demo had four such faces). Paved faces are graded: a curve's spacing is at most the finest
// spacing of the face's curves plus half the face's mean width, so the lines get 3 intervals here.
TEST(ChordSizing, SmallSectorFaceIsGradedBetweenItsFineArcAndItsLines) {
  Quiet q;
  Session s;
  for (const char* line : {"brick x 10", "move volume 1 x 20", "cylinder height 0.42 radius 0.3",
                           "webcut volume 2 with plane xplane", "webcut volume 2 with plane yplane", "delete volume 3 4",
                           "volume 2 size auto factor 5"})
    s.execute_line(line);
  std::vector<int> sectors;  // plane faces of a circle and two lines
  for (int f : s.model.volume_surfaces(2)) {
    const auto loops = s.model.surface_loops(f);
    if (s.model.surface_kind(f) == geom::SurfaceKind::Plane && loops.size() == 1 && loops[0].size() == 3) sectors.push_back(f);
  }
  ASSERT_EQ(sectors.size(), 2u);
  const auto reports = surfmesh::mesh_volume_surfaces(s.model, s.mesh, s.specs, {2});
  std::size_t quads = 0;
  for (int f : s.model.volume_surfaces(2)) quads += s.mesh.surface_quads.at(f).size();
  EXPECT_EQ(quads % 2, 0u) << "the volume's surface mesh is even";
  for (int f : sectors) {
    const auto loops = s.model.surface_loops(f);
    for (const auto& cu : loops[0]) {
      const int n = static_cast<int>(s.mesh.curve_nodes.at(cu.curve).size()) - 1;
      if (s.model.curve_kind(cu.curve) == geom::CurveKind::Circle) EXPECT_GE(n, 6) << "the arc keeps its chord count";
      else EXPECT_GE(n, 2) << "line " << cu.curve << " graded (1 before)";
    }
    const surfmesh::SurfaceQuality sq = surfmesh::surface_quality(s.model, s.mesh, f);
    EXPECT_EQ(sq.inverted, 0u) << "surface " << f;
    EXPECT_GE(sq.min_scaled_jacobian, 0.3) << "surface " << f << " (0.195 before)";
  }
  for (int f : s.model.volume_surfaces(2)) EXPECT_EQ(surfmesh::surface_quality(s.model, s.mesh, f).inverted, 0u);
}

// A whole torus left to scheme auto (its tube's O-grid revolved) at an automatic size follows the curves' curvature
// rules: a quarter of the tube circle (radius 1) needs the chord count at 0.75 f r, 7 (4k = 28 around the tube), and
// the outer equator (radius 4) 26 steps; before, the size alone gave 2 x 2 and 19 steps at factor 10 (8 around the
// tube: the mesh 10 % short of the torus).
TEST(ChordSizing, WholeTorusAtAnAutomaticSizeFollowsTheCurvatureRules) {
  Quiet q;
  Session s;
  s.execute_line("torus major 3 minor 1");
  const double cad = 2 * kPi * kPi * 3;
  EXPECT_NEAR(s.model.volume_measure(1), cad, 1e-6 * cad);
  EXPECT_EQ(surfmesh::curvature_intervals(s.model, s.specs, {1}, kPi / 2, kPi / 2).count(), 7);
  EXPECT_EQ(surfmesh::curvature_intervals(s.model, s.specs, {1}, 2 * kPi * 4, 2 * kPi).count(), 26);
  const fs::path dir = fs::temp_directory_path() / ("hexloom_chord_torus_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path exo = dir / "torus.e";
  s.execute_line("volume 1 size auto factor 10");
  s.execute_line("volume 1 scheme auto");
  s.execute_line("mesh volume 1");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), static_cast<std::size_t>((7 * 7 + 28) * 26)) << "the O-grid revolved";
  s.execute_line("block 1 volume 1");
  s.execute_line("export mesh '" + exo.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  const hexloom::test::ExodusFacts got = hexloom::test::expect_valid_exodus(exo, want);
  fs::remove_all(dir);
  EXPECT_NEAR(got.volume, cad, 0.02 * cad);
  EXPECT_LT(got.volume, cad);
}

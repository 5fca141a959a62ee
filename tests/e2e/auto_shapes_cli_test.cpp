// End to end: a closed face without curves that is not a sphere (an ellipsoid: `sphere` then an uneven `scale`, which
// OCCT turns into a B-spline face with a hidden seam and two poles) is meshed as a cubed sphere on the face's box
// ellipsoid with every node projected onto the face (surfmesh, SurfaceDomain::closed_ovoid). It used to stop at
// "surface 1: loop 1 does not close in the parameter domain". The files are checked by the in-project reader and the
// independent checkers; every boundary node lies on the ellipsoid. Also: a hollow sphere (two whole concentric spheres)
// left to scheme auto gets the sphere scheme's cubed-sphere layers, a whole torus its tube's O-grid revolved, a
// tet-like volume scheme tetprimitive and an axis-aligned rectilinear one that is no box scheme submap.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

using OvoidRun = hexloom::test::JournalRun;

OvoidRun run_journal(const std::string& name, const std::string& body) {
  return hexloom::test::run_journal(HEXLOOM_EXE, "auto_" + name, body);
}

constexpr double kPi = std::numbers::pi;

/// hexcheck.py on the file, with the CAD volume and a relative tolerance (skips without the outside checkers).
void hexcheck_volume(const OvoidRun& r, double volume, double tol) {
  hexloom::test::outside_check("hexcheck.py", r.exo.string() + " --volume " + std::to_string(volume) + " --rel-tol " +
                                                  std::to_string(tol));
}


/// Checks the file (the volume within `tol`), the checkers, and that every boundary node is on the ellipsoid
/// (x/a)^2 + (y/b)^2 + (z/c)^2 = 1 after the rotation by `deg` about z.
void expect_ellipsoid(const OvoidRun& r, double a, double b, double c, double deg, double min_sj, double tol) {
  const double volume = 4.0 / 3 * kPi * a * b * c;
  hexloom::test::ExodusExpect want;
  want.min_sj = min_sj;
  want.volume = volume;
  want.rel_tol = tol;
  const hexloom::test::ExodusFacts f = hexloom::test::expect_valid_exodus(r.exo, want);
  const hexloom::QuadMesh s = hexloom::boundary_quads(f.hexes);
  EXPECT_TRUE(hexloom::check_valid(s, true).empty());
  EXPECT_TRUE(hexloom::check_valid(f.hexes, &s).empty());
  const double t = -deg * kPi / 180;
  double worst = 0;
  std::size_t on = 0;
  for (const hexloom::Quad& q : s.quads())
    for (hexloom::NodeId n : q) {
      const hexloom::Vec3 p = s.position(n);
      const double x = std::cos(t) * p.x - std::sin(t) * p.y, y = std::sin(t) * p.x + std::cos(t) * p.y;
      worst = std::max(worst, std::abs(std::sqrt(x * x / (a * a) + y * y / (b * b) + p.z * p.z / (c * c)) - 1));
      ++on;
    }
  EXPECT_GT(on, 0u);
  EXPECT_LT(worst, 1e-5) << "a boundary node is off the ellipsoid";
  using hexloom::test::outside_check;
  outside_check("exo_check.py", r.exo.string());
  outside_check("exo_vtk_check.py", r.exo.string());
  hexcheck_volume(r, volume, tol);
}

TEST(OvoidCli, AnEllipsoidIsMeshedAsACubedSphereOnItsBoxAndMapped) {
  // intervals per axis: at least the quarter ellipse over the size, ceil(pi / 2 * 2 / 0.3 - 0.05) = 11 along x and
  // ceil(pi / 2 / 0.3 - 0.05) = 6 along y and z (the rounding of whole spheres); the surface 2 (11 * 6 + 6 * 6 + 6 * 11)
  // = 336 quads, the volume mapped 6 x 6 x 11 and pillowed
  const OvoidRun r = run_journal("map", "sphere radius 1\nvolume 1 scale x 2\nvolume 1 size 0.3\nvolume 1 scheme auto\n"
                           "mesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_EQ(r.run.out.find("does not close"), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find("surface 1: map, 336 quads"), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find("(map 6x6x11)"), std::string::npos) << r.run.out;
  expect_ellipsoid(r, 2, 1, 1, 0, 0.5, 0.05);  // 0.638 measured; the faceted volume is a few % low at this size
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(OvoidCli, ARotatedEllipsoidWithThreeAxesIsWoven) {
  const OvoidRun r = run_journal("weave", "sphere radius 1\nvolume 1 scale x 2 y 1.5\nrotate volume 1 angle 30 about z\n"
                             "volume 1 size 0.25\nvolume 1 scheme weave\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("(weave)"), std::string::npos) << r.run.out;
  expect_ellipsoid(r, 2, 1.5, 1, 30, 0.5, 0.03);  // 0.608, volume -1.7 %
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(OvoidCli, AFlatEllipsoidIsOrientedAwayFromItsCentreAtThePoles) {
  // the quads were oriented by the face normal, undefined at the poles: "quads 567 and 572 have opposite orientation"
  const OvoidRun r = run_journal("flat", "sphere radius 1\nvolume 1 scale x 2 y 0.5\nvolume 1 size 0.15\n"
                                         "volume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  expect_ellipsoid(r, 2, 0.5, 1, 0, 0.4, 0.03);  // a mapped cubed ellipsoid
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(OvoidCli, ThePaveSchemeOnAClosedFaceWithoutCurvesSaysItIsCubed) {
  const OvoidRun r = run_journal("pave", "sphere radius 1\nvolume 1 scale z 0.5\nvolume 1 size 0.3\nsurface 1 scheme pave\n"
                            "mesh surface 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("surface 1: a closed face without curves is meshed as a cubed sphere, not paved"),
            std::string::npos) << r.run.out;
  // axes 1, 1, 0.5 at 0.3: 6, 6 and ceil(pi / 4 / 0.3 - 0.05) = 3 intervals, 2 (36 + 18 + 18) quads
  EXPECT_NE(r.run.out.find("surface 1: map, 144 quads"), std::string::npos) << r.run.out;
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoSphereCli, AHollowSphereLeftToSchemeAutoGetsCubedSphereLayers) {
  // it was "weave inverted, fill: tet dicing": 2,452 hexes, min 0.229, mean 0.511, 1.4 s
  const OvoidRun r = run_journal("hollow", "sphere radius 1\nsphere radius 0.5\nsubtract volume 2 from volume 1\n"
                                           "volume 1 size 0.15\nvolume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("volume 1: a hollow sphere; meshed with scheme sphere (cubed-sphere layers)"), std::string::npos)
      << r.run.out;
  // pi / 2 / 0.15 -> 10 x 10 quads per cube face, (1 - 0.5) / 0.15 -> 3 layers: 6 x 100 x 3 hexes
  EXPECT_NE(r.run.out.find("1800 hexes"), std::string::npos) << r.run.out;
  const double volume = 4.0 / 3 * kPi * (1 - 0.125);
  hexloom::test::ExodusExpect want;
  want.elems = 1800;
  want.min_sj = 0.8;  // 0.862 measured
  want.volume = volume;
  want.rel_tol = 0.03;
  hexloom::test::expect_valid_exodus(r.exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", r.exo.string());
  hexcheck_volume(r, volume, 0.03);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoSphereCli, ASurfaceSchemeGivenByTheUserKeepsTheHollowSphereOutOfTheSphereScheme) {
  const OvoidRun r = run_journal("hollow_pave", "sphere radius 1\nsphere radius 0.5\nsubtract volume 2 from volume 1\n"
                                                "volume 1 size 0.25\nsurface 3 scheme pave\nvolume 1 scheme auto\n"
                                                "mesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_EQ(r.run.out.find("a hollow sphere; meshed with scheme sphere"), std::string::npos) << r.run.out;
  hexloom::test::ExodusExpect want;
  want.volume = 4.0 / 3 * kPi * (1 - 0.125);
  want.rel_tol = 0.05;
  hexloom::test::expect_valid_exodus(r.exo, want);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoTorusCli, AWholeTorusLeftToSchemeAutoIsItsTubesOGridRevolved) {
  // it was "weave stalled, fill: tet dicing": 31,504 hexes, min 0.321, mean 0.534, 15.8 s
  const OvoidRun r = run_journal("torus", "torus major 1.5 minor 0.5\nvolume 1 size 0.15\nvolume 1 scheme auto\n"
                                          "mesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("volume 1: a whole torus; its tube's O-grid revolved about the axis"), std::string::npos)
      << r.run.out;
  // per quarter tube round(pi / 2 * 0.5 / 0.15) = 5, rings round(0.25 / 0.15) = 2, steps round(2 pi 1.5 / 0.15) = 63:
  // (5 * 5 + 4 * 5 * 2) * 63 hexes, (36 + 20 * 2) * 63 nodes; the surface 20 x 63 quads
  EXPECT_NE(r.run.out.find("surface 1: mapped 20 x 63 around the torus, 1260 quads"), std::string::npos) << r.run.out;
  const double volume = 2 * kPi * kPi * 1.5 * 0.25;
  hexloom::test::ExodusExpect want;
  want.elems = 4095;
  want.nodes = 4788;
  want.min_sj = 0.65;  // 0.706 measured
  want.volume = volume;
  want.rel_tol = 0.03;  // -1.8 %
  const hexloom::test::ExodusFacts f = hexloom::test::expect_valid_exodus(r.exo, want);
  const hexloom::QuadMesh s = hexloom::boundary_quads(f.hexes);
  EXPECT_EQ(s.num_quads(), 1260u);
  EXPECT_TRUE(hexloom::check_valid(s, true).empty());
  EXPECT_TRUE(hexloom::check_valid(f.hexes, &s).empty());
  double worst = 0;
  for (const hexloom::Quad& q : s.quads())
    for (hexloom::NodeId n : q) {
      const hexloom::Vec3 p = s.position(n);
      worst = std::max(worst, std::abs(std::hypot(std::hypot(p.x, p.y) - 1.5, p.z) - 0.5));
    }
  EXPECT_LT(worst, 1e-7) << "a boundary node is off the torus";
  using hexloom::test::outside_check;
  outside_check("exo_check.py", r.exo.string());
  outside_check("exo_vtk_check.py", r.exo.string());
  hexcheck_volume(r, volume, 0.03);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoTorusCli, ARotatedAndMovedTorusHasTheSameStructuredMesh) {
  const OvoidRun r = run_journal("torus_moved", "torus major 3 minor 1\nrotate volume 1 angle 40 about x\n"
                                                "move volume 1 x 1 y 2 z -1\nvolume 1 size 0.3\nvolume 1 scheme auto\n"
                                                "mesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  hexloom::test::ExodusExpect want;
  want.elems = 4095;  // the same counts as the torus above: every length doubled
  want.min_sj = 0.65;
  want.volume = 2 * kPi * kPi * 3;
  want.rel_tol = 0.03;
  hexloom::test::expect_valid_exodus(r.exo, want);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoTorusCli, ASurfaceSchemeGivenByTheUserKeepsTheTorusOutOfTheTorusMesh) {
  const OvoidRun r = run_journal("torus_user", "torus major 2 minor 0.5\nvolume 1 size 0.4\nsurface 1 scheme map\n"
                                               "volume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_EQ(r.run.out.find("a whole torus; its tube's O-grid"), std::string::npos) << r.run.out;
  hexloom::test::expect_valid_exodus(r.exo, {});
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoNamedCli, ASphereOctantIsShapedLikeATetAndGetsTetprimitive) {
  // it was "weave stalled, fill: tet dicing": 452 hexes, min 0.243, mean 0.569, 2.3 s
  const OvoidRun r = run_journal("octant", "sphere radius 1 xpositive ypositive zpositive\nvolume 1 size 0.2\n"
                                           "volume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("volume 1: shaped like a tet; meshing it with scheme tetprimitive"), std::string::npos)
      << r.run.out;
  EXPECT_NE(r.run.out.find("(tetprimitive: "), std::string::npos) << r.run.out;
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.7;  // 0.743
  want.volume = kPi / 6;
  want.rel_tol = 0.05;
  hexloom::test::expect_valid_exodus(r.exo, want);
  hexcheck_volume(r, kPi / 6, 0.05);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoNamedCli, ABoxWithABoxCavityIsRectilinearAndGetsSubmap) {
  // it was "weave inverted, fill: tet dicing": 3,256 hexes, min 0.290, mean 0.538
  const OvoidRun r = run_journal("hollow_box", "brick x 3 y 3 z 3\nbrick x 1 y 1 z 1\nsubtract volume 2 from volume 1\n"
                                               "volume 1 size 0.3\nvolume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("volume 1: axis-aligned and rectilinear; meshing it with scheme submap"), std::string::npos)
      << r.run.out;
  hexloom::test::ExodusExpect want;
  want.elems = 9 * 9 * 9 - 3 * 3 * 3;  // hexes of size 1/3 in the 3 x 3 x 3 box, less the cavity's
  want.min_sj = 0.999;
  want.volume = 26;
  want.rel_tol = 1e-9;
  hexloom::test::expect_valid_exodus(r.exo, want);
  hexcheck_volume(r, 26, 1e-6);
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

TEST(AutoNamedCli, ATetprimitiveRefusalFallsBackToTheUsualPathAndSaysWhy) {
  const OvoidRun r = run_journal("tet_odd", "pyramid height 1 sides 3 radius 1 top 0\nvolume 1 size 0.25\n"
                                            "curve 1 interval 3\nvolume 1 scheme auto\nmesh volume 1\nblock 1 volume 1\n");
  ASSERT_EQ(r.run.rc, 0) << r.run.out;
  EXPECT_NE(r.run.out.find("volume 1: scheme tetprimitive refused it (volume 1: scheme tetprimitive needs the same even "
                           "interval count on its six curves; curve 1 has the hard count 3); meshing it as scheme auto "
                           "does otherwise"),
            std::string::npos) << r.run.out;
  EXPECT_EQ(r.run.out.find("(tetprimitive: "), std::string::npos) << r.run.out;
  hexloom::test::expect_valid_exodus(r.exo, {});
  if (!testing::Test::HasFailure()) fs::remove_all(r.dir);
}

}  // namespace

// The weave -> primal pipeline through the CLI (journal `mesh volume` with scheme weave), the exported Exodus
// files checked in the project (fixtures/exodus_checks.hpp) and by the independent checkers in ../shared/tools
// when they are there. The weave itself is another layer's and may change, so the checks are on validity, quality
// and volume, not on exact element counts.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

using hexloom::test::CliRun;
CliRun run(const std::string& cmd) { return hexloom::test::run_command(cmd); }

class WeaveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexloom_primal_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Run `body` + export to x.e through the CLI.
  CliRun mesh(const std::string& body) {
    const fs::path j = dir_ / "x.jou";
    std::ofstream(j) << body << "export mesh \"" << (dir_ / "x.e").string() << "\" overwrite\n";
    return run(std::string(HEXLOOM_EXE) + " " + j.string());
  }
  /// The in-project checks of x.e: one block, no sets, min scaled Jacobian `min_sj`, the volume when given.
  void expect_valid(double min_sj, std::optional<double> volume = {}, double rel_tol = 0) {
    hexloom::test::ExodusExpect want;
    want.min_sj = min_sj;
    want.volume = volume;
    want.rel_tol = rel_tol;
    hexloom::test::expect_valid_exodus(dir_ / "x.e", want);
  }
  /// An outside checker on x.e (the test is reported skipped without them).
  void check(const std::string& tool, const std::string& args) {
    hexloom::test::outside_check(tool, (dir_ / "x.e").string() + " " + args);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(WeaveCli, WovenCylindersAreValidWithMinScaledJacobianAbove03) {
  for (const char* size : {"1", "0.35"}) {
    CliRun r = mesh(std::string("cylinder height 4 radius 2\nvolume 1 size ") + size +
                    "\nvolume 1 scheme weave\nmesh volume 1\n");
    ASSERT_EQ(r.rc, 0) << "size " << size << "\n" << r.out;
    EXPECT_NE(r.out.find("(weave)"), std::string::npos) << r.out;
    expect_valid(0.3, 50.265, 0.06);
    check("exo_check.py", "--quiet --min-sj 0.3");
    check("exo_vtk_check.py", "--min-sj 0.3");
    // faceted: the coarse mesh (size 1, 8 segments per circle) has 48 of the 50.27
    check("hexcheck.py", "--min-sj 0.3 --volume 50.265 --rel-tol 0.06");
  }
}

TEST_F(WeaveCli, QuarterTorusIsValidOrItsConnectivityIsReportedUnrealizable) {
  // examples/shapes/quarter_torus.jou: the weave's connectivity has hexes sharing a face and one more node,
  // which no placement can make valid (docs/primal.md). Either the mesh comes out valid, or the log says why.
  CliRun r = mesh(
      "torus major 5 minor 1.5\nwebcut volume 1 with plane xplane\nwebcut volume all with plane yplane\n"
      "delete volume 2 3 4\nvolume 1 size 0.75\nvolume 1 scheme weave\nmesh volume 1\n");
  // Since the weave rejects moves whose hexes meet improperly (WeaveOptions::check_hex_contacts), it stalls
  // here instead, with the unwoven front reported.
  if (r.rc == 0) {
    expect_valid(0.0001);
    check("exo_check.py", "--quiet");
    check("hexcheck.py", "--min-sj 0.0001");
  } else if (r.out.find("whisker weaving stalled") != std::string::npos) {
    EXPECT_NE(r.out.find("faces left on the front"), std::string::npos) << r.out;
  } else {
    EXPECT_NE(r.out.find("has no valid embedding"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("meeting improperly"), std::string::npos) << r.out;
  }
}

TEST_F(WeaveCli, WovenPavedSpheresAreValidWithMinScaledJacobianAbove02) {
  // The whole sphere paved (two poles), then woven: the issue's sphere "from the paved surface meshes".
  for (const char* size : {"1", "0.5", "0.35"}) {
    CliRun r = mesh(std::string("sphere radius 2\nvolume 1 size ") + size +
                    "\nsurface 1 scheme pave\nvolume 1 scheme weave\nmesh volume 1\n");
    ASSERT_EQ(r.rc, 0) << "size " << size << "\n" << r.out;
    EXPECT_NE(r.out.find("pave (advancing front)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("weave complete"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(weave)"), std::string::npos) << r.out;
    expect_valid(0.2, 33.510, 0.12);
    check("exo_check.py", "--quiet --min-sj 0.2");
    check("exo_vtk_check.py", "--min-sj 0.2");
    // faceted: the coarse mesh encloses about 91% of the ball's 33.51
    check("hexcheck.py", "--min-sj 0.2 --volume 33.510 --rel-tol 0.12");
  }
}

TEST_F(WeaveCli, TheIssuesWovenShapesPassAllThreeCheckers) {
  // The woven shapes of the whisker-weaving issue through `mesh volume` with scheme weave: brick, L and T blocks
  // (unions of bricks), the cylinder with mapped side and circle caps, the quarter torus with circle caps, the
  // sphere paved whole, the square tube (merged sheets), and the plate with a hole and the round tube, whose paved
  // faces stall the weave and are remeshed with scheme hole by `mesh volume`. Each export passes exo_check, VTK's reader and
  // hexcheck with min scaled Jacobian above 0.2 (bricks and blocks 1.0); the in-project checks also take the volume
  // (exact for the flat shapes, the curved ones faceted).
  struct Case {
    const char* name;
    std::string body;
    const char* min_sj;
    double volume;
    double rel_tol;
  };
  const double pi = std::numbers::pi;
  const std::string weave = "volume 1 scheme weave\nmesh volume 1\n";
  const std::string weave_all = "volume all scheme weave\nmesh volume all\n";  // a union gets a new id
  const std::vector<Case> cases{
      {"brick", "brick x 4 y 3 z 5\nvolume 1 size 1\n" + weave, "0.999", 60, 1e-9},
      {"L block", "brick x 4 y 2 z 2\nbrick x 2 y 2 z 2\nmove volume 2 x -1 y 2\nunite volume 1 2\nvolume all size 1\n" + weave_all,
       "0.999", 24, 1e-9},
      {"T block", "brick x 6 y 2 z 2\nbrick x 2 y 4 z 2\nmove volume 2 y -3\nunite volume 1 2\nvolume all size 1\n" + weave_all,
       "0.999", 40, 1e-9},
      {"cylinder, circle caps", "cylinder height 4 radius 2\nvolume 1 size 0.7\nsurface 1 2 scheme circle\n" + weave, "0.2",
       pi * 2 * 2 * 4, 0.06},
      {"quarter torus, circle caps",
       "torus major 5 minor 1.5\nwebcut volume 1 with plane xplane\nwebcut volume all with plane yplane\n"
       "delete volume 2 3 4\nvolume 1 size 0.6\nsurface 3 9 scheme circle\n" + weave,
       "0.2", pi * 1.5 * 1.5 * 2 * pi * 5 / 4, 0.06},
      {"sphere, paved", "sphere radius 2\nvolume 1 size 0.5\nsurface 1 scheme pave\n" + weave, "0.2",
       4 * pi * 8 / 3, 0.12},
      {"square tube", "brick x 4 y 4 z 2\nbrick x 2 y 2 z 2\nsubtract volume 2 from volume 1\nvolume 1 size 0.5\n" + weave,
       "0.999", 24, 1e-9},
      {"plate with a hole, polar faces after the retry",
       "brick x 10 y 10 z 2\ncylinder height 4 radius 2\nsubtract volume 2 from volume 1\nvolume 1 size 1\n" + weave, "0.2",
       200 - pi * 2 * 2 * 2, 0.02},
      {"round tube, polar caps after the retry",
       "cylinder height 2 radius 2\ncylinder height 2 radius 1\nsubtract volume 2 from volume 1\nvolume 1 size 0.5\n" + weave,
       "0.2", pi * (2 * 2 - 1) * 2, 0.06},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    CliRun r = mesh(c.body);
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("weave complete"), std::string::npos) << r.out;
    expect_valid(std::stod(c.min_sj), c.volume, c.rel_tol);
    check("exo_check.py", std::string("--quiet --min-sj ") + c.min_sj);
    check("exo_vtk_check.py", std::string("--min-sj ") + c.min_sj);
    check("hexcheck.py", std::string("--min-sj ") + c.min_sj);
  }
}

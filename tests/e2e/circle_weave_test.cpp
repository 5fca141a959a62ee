// End to end: the quarter torus of examples/shapes/quarter_torus_circle.jou (mapped torus face, both
// caps with scheme circle, volume scheme weave) meshes through the CLI and exports a file that the in-project checks
// (fixtures/exodus_checks.hpp) and the independent checkers accept with a min scaled Jacobian of at least 0.2 and
// the torus's volume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "hexloom/io/exodus.hpp"
#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"
#include "fixtures/read_text.hpp"

namespace fs = std::filesystem;

namespace {

TEST(CircleWeaveE2E, QuarterTorusWithCircleCapsWeavesAndPassesTheCheckers) {
  const fs::path example = fs::path(HEXLOOM_SOURCE_DIR) / "examples" / "shapes" / "quarter_torus_circle.jou";
  ASSERT_TRUE(fs::exists(example)) << example;
  const fs::path dir = fs::temp_directory_path() / ("hexloom_circle_weave_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path jou = dir / "qt.jou", exo = dir / "qt.e";
  std::ofstream(jou) << hexloom::test::read_text(example) << "\nexport genesis \"qt.e\" overwrite\n";
  const auto r = hexloom::test::run_command(std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  // both caps were meshed as O-grids and the volume was woven
  std::size_t circles = 0;
  for (std::size_t p = r.out.find(": circle ("); p != std::string::npos; p = r.out.find(": circle (", p + 1)) ++circles;
  EXPECT_EQ(circles, 2u) << r.out;
  EXPECT_NE(r.out.find("(weave)"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(exo)) << r.out;
  // a quarter of the torus (R 5, r 1.5): pi r^2 * 2 pi R / 4; the 12-gon cross-section is 4.5% smaller
  const double volume = std::numbers::pi * 1.5 * 1.5 * 2 * std::numbers::pi * 5 / 4;
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  want.volume = volume;
  want.rel_tol = 0.08;
  hexloom::test::expect_valid_exodus(exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string() + " --min-sj 0.2");
  hexloom::test::outside_check_readers(exo.string());
  outside_check("exo_vtk_check.py", exo.string() + " --min-sj 0.2");
  outside_check("hexcheck.py", exo.string() + " --min-sj 0.2 --volume " + std::to_string(volume) + " --rel-tol 0.08");
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace

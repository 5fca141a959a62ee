// End to end: the user-style journals of tests/journal/ that name CUBIT's schemes (tetprimitive on the octants of a
// ball, scheme sphere on a core and its shell) run unchanged through the CLI (copied into a temporary folder, where
// they write their Exodus file), and the files pass the in-project checks and the independent checkers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

struct Journal {
  const char* name;     ///< tests/journal/<name>.jou
  const char* exodus;   ///< the file it writes
  std::size_t hexes;
  std::size_t blocks;
  std::size_t node_sets;
  double volume;        ///< of the geometry
  double rel_tol;       ///< the faceted sphere: the measured deviation is in the comment
  const char* method;   ///< in each summary line
};

constexpr double kBall = 4.0 / 3 * std::numbers::pi;

const Journal kJournals[] = {
    // 8 octants x 4 blocks of 4^3; measured volume 4.11908 (-1.66 %)
    {"sphere_octants_tetprimitive", "sphere_octants.e", 8 * 256, 1, 0, kBall, 0.02, "(tetprimitive: 4 blocks of 4x4x4)"},
    // core 6^3 + 6 x 36 x 3, shell 6 x 36 x 4; measured volume 4.06507 (-2.95 %)
    {"sphere_core_shell", "sphere_core_shell.e", 216 + 648 + 864, 2, 1, kBall, 0.035, "(sphere: "},
};

class NamedSchemeJournal : public ::testing::TestWithParam<Journal> {};

TEST_P(NamedSchemeJournal, RunsUnchangedAndPassesTheCheckers) {
  const Journal& j = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("hexloom_named_" + std::string(j.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / (std::string(j.name) + ".jou");
  const fs::path jou = dir / src.filename();
  fs::copy_file(src, jou);
  const auto r = hexloom::test::run_command(std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find(j.method), std::string::npos) << r.out;
  const fs::path exo = dir / j.exodus;
  hexloom::test::ExodusExpect want;
  want.elems = j.hexes;
  want.blocks = j.blocks;
  want.node_sets = j.node_sets;
  want.min_sj = 0.5;
  want.volume = j.volume;
  want.rel_tol = j.rel_tol;
  hexloom::test::expect_valid_exodus(exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string() + " --min-sj 0.5");
  outside_check("exo_vtk_check.py", exo.string());
  outside_check("hexcheck.py", exo.string() + " --min-sj 0.5 --volume " + std::to_string(j.volume) + " --rel-tol " +
                                   std::to_string(j.rel_tol));
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Journals, NamedSchemeJournal, ::testing::ValuesIn(kJournals),
                         [](const ::testing::TestParamInfo<Journal>& i) { return std::string(i.param.name); });

}  // namespace

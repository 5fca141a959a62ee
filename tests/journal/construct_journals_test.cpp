// User-style journals of bottom-up geometry and sweeps (tests/journal/journals/*.jou) run unchanged through the
// CLI in a scratch directory: geometry built from vertices, curves and surfaces, swept, meshed and exported. The
// Exodus file passes the in-project checks (fixtures/exodus_checks.hpp: counts, validity, closed boundary, side
// sets outward, volume) and the outside checkers exo_check.py and hexcheck.py when they are present.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

struct Journal {
  const char* name;       ///< tests/journal/journals/<name>.jou, exporting <name>.e
  double volume;          ///< of the CAD model (analytic)
  std::size_t node_sets, side_sets;
  const char* expect;     ///< a line the run must print
};

const Journal kJournals[] = {
    // outline of 12 vertices: gauge 4 x 1, grips 2 x 3, four fillets of radius 1: area 22 - pi; thickness 0.5
    {"dogbone", (22 - kPi) * 0.5, 2, 1, "Created surface 1"},
    // a full arc of radius 2 through three vertices, swept 0.75
    {"disk_arc", kPi * 4 * 0.75, 0, 1, "(sweep 1 -> 3"},
    // hexagons of circumradius 2 and 1 (area 3 sqrt(3)/2 r^2), swept 6, inner subtracted
    {"hex_duct", 1.5 * std::sqrt(3.0) * (4 - 1) * 6, 0, 0, "Exported"},
    // circles of radius 5 and 0.5, the annulus swept 1 along its normal
    {"borehole", kPi * (25 - 0.25), 1, 1, "(sweep 1 -> 4"},
    // a 1 x 1 section at radii 2..3 revolved 90 degrees about z: (pi/4)(9 - 4)
    {"quarter_ring", kPi / 4 * 5, 1, 1, "(map"},
    // a 1 x 1 section swept along a quarter circle of radius 5 (Pappus: area x centroid path 5 pi / 2)
    {"bent_bar", 5 * kPi / 2, 0, 0, "Exported"},
};

class ConstructJournal : public ::testing::TestWithParam<Journal> {};

TEST_P(ConstructJournal, RunsUnchangedMeshesAndExportsValidExodus) {
  const Journal& j = GetParam();
  const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "journals" / (std::string(j.name) + ".jou");
  ASSERT_TRUE(fs::exists(src)) << src;
  const fs::path dir = fs::temp_directory_path() / ("hexloom_construct_" + std::string(j.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path jou = dir / src.filename(), exo = dir / (std::string(j.name) + ".e");
  fs::copy_file(src, jou);
  const auto r = hexloom::test::run_command("cd " + dir.string() + " && " + std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find(j.expect), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(exo)) << r.out;
  hexloom::test::ExodusExpect want;
  want.node_sets = j.node_sets;
  want.side_sets = j.side_sets;
  want.min_sj = 0.2;
  want.volume = j.volume;
  want.rel_tol = 0.01;  // faceted arcs and circles
  hexloom::test::expect_valid_exodus(exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  hexloom::test::outside_check_readers(exo.string());
  outside_check("hexcheck.py", exo.string() + " --volume " + std::to_string(j.volume) + " --rel-tol 0.01");
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Journals, ConstructJournal, ::testing::ValuesIn(kJournals),
                         [](const ::testing::TestParamInfo<Journal>& i) { return std::string(i.param.name); });

}  // namespace

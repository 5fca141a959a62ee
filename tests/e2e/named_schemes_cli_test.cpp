// End to end: the user-style journals of tests/journal/ that name CUBIT's schemes (tetprimitive on the octants of a
// ball, scheme sphere on a core and its shell) run unchanged through the CLI (copied into a temporary folder, where
// they write their Exodus file), and the files pass the in-project checks and the independent checkers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <algorithm>
#include <numbers>
#include <set>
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
  hexloom::test::outside_check_readers(exo.string());
  outside_check("exo_vtk_check.py", exo.string());
  outside_check("hexcheck.py", exo.string() + " --min-sj 0.5 --volume " + std::to_string(j.volume) + " --rel-tol " +
                                   std::to_string(j.rel_tol));
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Journals, NamedSchemeJournal, ::testing::ValuesIn(kJournals),
                         [](const ::testing::TestParamInfo<Journal>& i) { return std::string(i.param.name); });

}  // namespace

namespace {

/// Volume of a TETRA4/TETRA10 element from its corners.
double tet_volume(const std::vector<hexloom::Vec3>& x, const std::int64_t* c) {
  const hexloom::Vec3 a = x[static_cast<std::size_t>(c[0] - 1)];
  return dot(cross(x[static_cast<std::size_t>(c[1] - 1)] - a, x[static_cast<std::size_t>(c[2] - 1)] - a),
             x[static_cast<std::size_t>(c[3] - 1)] - a) /
         6;
}

TEST(TetJournal, ATetBoxNextToAHexBoxRunsUnchangedAndPassesTheCheckers) {
  const fs::path dir = fs::temp_directory_path() / ("hexloom_named_tet_box_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "tet_box_next_to_hexes.jou";
  const fs::path jou = dir / src.filename();
  fs::copy_file(src, jou);
  const auto r = hexloom::test::run_command(std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("1 quad-meshed surface split into triangles"), std::string::npos) << r.out;
  const fs::path exo = dir / "tet_box.e";
  // in-project checks: a HEX8 block of the unit box (4^3), a TETRA4 block filling the other unit box with positive
  // tets, the side set's tet faces on x = 1.5 pointing +x, the node set on x = -0.5
  const hexloom::io::ExodusModel m = hexloom::io::read_exodus(exo.string());
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].elem_type, "HEX8");
  EXPECT_EQ(m.blocks[0].num_elems(), 64u);
  EXPECT_EQ(m.blocks[1].elem_type, "TETRA");
  ASSERT_EQ(m.blocks[1].nodes_per_elem, 4);
  double vol = 0, min_vol = 1;
  for (std::size_t e = 0; e < m.blocks[1].num_elems(); ++e) {
    const double v = tet_volume(m.coords, &m.blocks[1].conn[4 * e]);
    vol += v;
    min_vol = std::min(min_vol, v);
  }
  EXPECT_NEAR(vol, 1.0, 1e-9);
  EXPECT_GT(min_vol, 0);
  // the tets use the nodes of the hexes' x = 0.5 face: 25 nodes there, all in both blocks
  std::set<std::int64_t> hex_nodes(m.blocks[0].conn.begin(), m.blocks[0].conn.end()),
      tet_nodes(m.blocks[1].conn.begin(), m.blocks[1].conn.end());
  std::size_t shared = 0;
  for (auto n : tet_nodes) shared += hex_nodes.count(n);
  EXPECT_EQ(shared, 25u);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].elems.size(), 32u);  // 16 quads, two triangles each
  static constexpr int kSides[4][3] = {{0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 2, 1}};
  for (std::size_t i = 0; i < m.side_sets[0].elems.size(); ++i) {
    const std::size_t e = static_cast<std::size_t>(m.side_sets[0].elems[i]) - 1 - 64;  // after the hexes
    ASSERT_LT(e, m.blocks[1].num_elems());
    const std::int64_t* c = &m.blocks[1].conn[4 * e];
    const int* sd = kSides[m.side_sets[0].sides[i] - 1];
    const hexloom::Vec3 a = m.coords[static_cast<std::size_t>(c[sd[0]] - 1)],
                        b = m.coords[static_cast<std::size_t>(c[sd[1]] - 1)],
                        d = m.coords[static_cast<std::size_t>(c[sd[2]] - 1)];
    EXPECT_NEAR(a.x, 1.5, 1e-12);
    EXPECT_GT(cross(b - a, d - a).x, 0);  // outward
  }
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 25u);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  hexloom::test::outside_check_readers(exo.string());
  outside_check("exo_vtk_check.py", exo.string());
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace

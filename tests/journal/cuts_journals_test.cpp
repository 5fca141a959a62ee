// User-style journals of 2-D models and cuts (tests/journal/cuts/*.jou) run unchanged through the CLI in a scratch
// directory: sheet primitives, booleans, imprint and merge of sheets, webcuts with planes, sheets and cylinders,
// merge off, meshed and exported (2-D files with `dimension 2`). Every Exodus file passes the in-project checks
// (fixtures/exodus_checks.hpp) with its exact counts where the mesh is mapped, the area of its quads (2-D) or the
// volume of its hexes (3-D) against the analytic value, and the outside checkers exo_check.py, quadcheck.py (2-D)
// and hexcheck.py (3-D) when they are present. Entities are named by IDless references (`(at x y z ordinal 1)`)
// and filters, so that the journals do not depend on how ids are numbered.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

struct Journal {
  const char* name;      ///< tests/journal/cuts/<name>.jou, exporting <name>.e
  bool two_d;            ///< a 2-D file of quads (else hexes)
  double measure;        ///< area of the quads (2-D) or volume of the hexes (3-D), analytic
  double rel_tol;        ///< on the measure (faceted circles)
  std::size_t blocks, node_sets, side_sets;
  std::optional<std::size_t> elems, nodes;
};

const Journal kJournals[] = {
    // 4 x 2 minus a disk of radius 0.5, paved
    {"plate_hole_2d", true, 8 - kPi / 4, 5e-3, 1, 1, 2, {}, {}},
    // a 2 x 1 foundation (8 x 4 quads) and a 1 x 0.5 punch (4 x 2), conforming: 45 + 15 - 5 shared nodes
    {"contact_sheets_2d", true, 2.5, 1e-9, 2, 1, 1, 40, 55},
    // a quarter of the annulus 1 < r < 2, mapped 8 x 8 (the quads are chords of the arcs)
    {"quarter_annulus_2d", true, 0.75 * kPi, 1e-2, 1, 0, 0, 64, 81},
    // 2 x 1 x 1 cut at z = 0.25 and merged: one 8 x 4 x 4 grid of nodes 9 x 5 x 5
    {"box_sheet_cut", false, 2, 1e-9, 2, 0, 1, 128, 225},
    // 2 x 1 x 1 cut at x = 0, the fault surfaces, curves and vertices not merged: 2 x 27 nodes (merged: 45)
    {"fault_merge_off", false, 2, 1e-9, 2, 0, 0, 16, 54},
    // a tube 1.8 < r < 2 of height 0.5 cut at r = 1.9
    {"ring_cylinder_cut", false, kPi * (4 - 1.8 * 1.8) * 0.5, 5e-3, 1, 0, 0, {}, {}},
    // 2 x 1 x 1 cut by a brick tool (x > 0.5) and by a sheet swept 0.5 into it (x < -0.5), merged: 8 x 4 x 4 hexes
    // on one 9 x 5 x 5 grid of nodes, a block per piece, a side set on both ends from a group, a node set on top
    {"slot_tool_cut", false, 2, 1e-9, 3, 1, 1, 128, 225},
};

double quad_area(const hexloom::QuadMesh& q) {
  double a = 0;
  for (const hexloom::Quad& e : q.quads()) {
    const hexloom::Vec3 p0 = q.position(e[0]), p1 = q.position(e[1]), p2 = q.position(e[2]), p3 = q.position(e[3]);
    a += 0.5 * norm(cross(p2 - p0, p3 - p1));
  }
  return a;
}

class CutsJournal : public ::testing::TestWithParam<Journal> {};

TEST_P(CutsJournal, RunsUnchangedMeshesAndExportsValidExodus) {
  const Journal& j = GetParam();
  const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "cuts" / (std::string(j.name) + ".jou");
  ASSERT_TRUE(fs::exists(src)) << src;
  const fs::path dir = fs::temp_directory_path() / ("hexloom_cuts_" + std::string(j.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path jou = dir / src.filename(), exo = dir / (std::string(j.name) + ".e");
  fs::copy_file(src, jou);
  const auto r = hexloom::test::run_command("cd " + dir.string() + " && " + std::string(HEXLOOM_EXE) + " " + jou.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  ASSERT_TRUE(fs::exists(exo)) << r.out;
  hexloom::test::ExodusExpect want;
  want.blocks = j.blocks;
  want.node_sets = j.node_sets;
  want.side_sets = j.side_sets;
  want.elems = j.elems;
  want.nodes = j.nodes;
  want.min_sj = 0.2;
  if (!j.two_d) {
    want.volume = j.measure;
    want.rel_tol = j.rel_tol;
  }
  const auto facts = hexloom::test::expect_valid_exodus(exo, want);
  if (j.two_d) {
    EXPECT_EQ(facts.model.dimension, 2);
    EXPECT_EQ(facts.hexes.num_hexes(), 0u);
    const double a = quad_area(facts.quads);
    EXPECT_LE(std::abs(a - j.measure), j.rel_tol * j.measure) << "quad area " << a << ", want " << j.measure;
  }
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  hexloom::test::outside_check_readers(exo.string());
  if (j.two_d) outside_check("quadcheck.py", exo.string() + " --min-sj 0.2");
  else outside_check("hexcheck.py", exo.string() + " --volume " + std::to_string(j.measure) + " --rel-tol 0.01");
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Journals, CutsJournal, ::testing::ValuesIn(kJournals),
                         [](const ::testing::TestParamInfo<Journal>& i) { return std::string(i.param.name); });

}  // namespace

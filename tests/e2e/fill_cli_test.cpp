// End to end: shapes whose weave stalls (or leaves inverted hexes) mesh all-hex through the guaranteed fill (tet
// dicing, docs/fill.md): the journal ends with "fill: tet dicing" in the summary line and exports a file that the
// in-project checks (fixtures/exodus_checks.hpp) and the independent checkers accept: valid hexes, positive scaled
// Jacobians, the CAD volume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <numbers>
#include <string>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

namespace fs = std::filesystem;

namespace {

using JournalRun = hexloom::test::JournalRun;
using GroupRun = JournalRun;
using FillRun = JournalRun;

JournalRun run_journal(const std::string& name, const std::string& body) {
  return hexloom::test::run_journal(HEXLOOM_EXE, "fill_" + name, body);
}

struct Shape {
  const char* name;
  const char* journal;  ///< the model and its mesh settings; `mesh volume 1` and the export are added
  double volume;        ///< of the CAD model
  const char* method;   ///< the summary line's method
  double min_sj;        ///< a floor below the minimum scaled Jacobian measured (docs/fill.md), to catch regressions
  const char* also_says = nullptr;  ///< a line the run must print too
};

constexpr double kPi = std::numbers::pi;

const Shape kShapes[] = {
    {"pyramid", "pyramid height 2 sides 4 radius 1.5 top 0\nvolume 1 size 0.4\nvolume 1 scheme weave\n",
     4.5 * 2 / 3, "(weave stalled, fill: tet dicing)", 0.2},  // 0.232
    // the apex is a node of 3 quads (surfmesh's apex patch; with 2, a doublet, the fill gave 0.057 at 0.3, 0.288 at 0.4)
    {"cone", "frustum height 3 radius 1.5 top 0\nvolume 1 size 0.4\nvolume 1 scheme weave\n", kPi * 2.25 * 3 / 3,
     "(weave stalled, fill: tet dicing)", 0.23},  // 0.243 (0.288 with the doublet apex, the one size where it did well)
    {"cone_at_0_3", "frustum height 3 radius 1.5 top 0\nvolume 1 size 0.3\nvolume 1 scheme weave\n", kPi * 2.25 * 3 / 3,
     "(weave stalled, fill: tet dicing)", 0.2},  // 0.255
    // from the surfaces at twice the size 0.182; from those at the size asked for 0.350 (kept: FillCliRetry)
    {"paved_cylinder", "cylinder height 4 radius 2\nvolume 1 size 0.5\nsurface 1 2 scheme pave\nvolume 1 scheme weave\n",
     kPi * 4 * 4, "(weave stalled, fill: tet dicing)", 0.3},  // 0.350
    {"hollow_sphere",
     "sphere radius 2\nsphere radius 1\nsubtract volume 2 from volume 1\nvolume 1 size 0.4\nvolume 1 scheme weave\n",
     4.0 / 3 * kPi * (8 - 1), "(weave inverted, fill: tet dicing)", 0.3,  // 0.341
     // the woven hexes cannot be untangled: the untangler stops early and says why (issue 16: 2.8 s before)
     "gave up: no progress in 8 passes after every reset"},
    {"forced_brick", "brick x 2 y 1 z 1\nvolume 1 size 0.5\nvolume 1 scheme fill\n", 2.0, "(fill: tet dicing)", 0.3},  // 0.363
};

class FillCli : public ::testing::TestWithParam<Shape> {};

TEST_P(FillCli, MeshesAllHexAndPassesTheCheckers) {
  const Shape& s = GetParam();
  const JournalRun j = run_journal(s.name, std::string(s.journal) + "mesh volume 1\nblock 1 volume 1\n");
  const auto& r = j.run;
  const fs::path& exo = j.exo;
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find(s.method), std::string::npos) << r.out;
  if (s.also_says) {
    EXPECT_NE(r.out.find(s.also_says), std::string::npos) << r.out;
  }
  EXPECT_NE(r.out.find("filling the whole volume from its surface by tet dicing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("its surfaces are meshed again at twice the size asked for"), std::string::npos) << r.out;
  hexloom::test::ExodusExpect want;
  want.min_sj = s.min_sj;
  want.volume = s.volume;
  want.rel_tol = 0.03;  // the faceted surface of the curved shapes
  hexloom::test::expect_valid_exodus(exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  hexloom::test::outside_check_readers(exo.string());
  outside_check("exo_vtk_check.py", exo.string());
  outside_check("hexcheck.py", exo.string() + " --volume " + std::to_string(s.volume) + " --rel-tol 0.03");
  if (!HasFailure()) fs::remove_all(j.dir);
}

INSTANTIATE_TEST_SUITE_P(Shapes, FillCli, ::testing::ValuesIn(kShapes),
                         [](const ::testing::TestParamInfo<Shape>& i) { return std::string(i.param.name); });

// The guaranteed-fill issue's real-part case: a shaft with a keyway written to STEP, imported, `size auto factor 5`,
// `scheme auto`. The weave stalls; the first fill's worst hexes (0.156) are corners of coarse tets at the keyway's
// concave edges, so the fill is made again with finer tets inside (FillOptions::retry_below) and reaches 0.219. (The
// chord sizing's default, `set auto size volume tolerance 0.01`, gives the circles 3 times the intervals and a first
// fill of 0.269 with no retry: it is turned off here, the sizing this test is about.)
// The volume: the cylinder less the slot's part inside it (x in [-0.2, 0.2], y in [0.5, sqrt(1 - x^2)], 3 long).
TEST(FillCliRetry, AKeywayShaftFromStepIsFilledAgainWithFinerTets) {
  const fs::path stp = fs::temp_directory_path() / ("hexloom_fill_keyway_" + std::to_string(::getpid()) + ".stp");
  const JournalRun j = run_journal(
      "keyway", "cylinder height 6 radius 1\nbrick x 0.4 y 0.6 z 3\nmove volume 2 y 0.8 z 1\n"
                "subtract volume 2 from volume 1\nexport step \"" + stp.string() + "\" overwrite\nreset\n"
                "import step \"" + stp.string() + "\" heal\nset auto size volume tolerance off\n"
                "volume all size auto factor 5\n"
                "volume all scheme auto\nmesh volume all\n");
  fs::remove(stp);
  const auto& r = j.run;
  const fs::path& exo = j.exo;
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("(weave stalled, fill: tet dicing)"), std::string::npos) << r.out;
  // the factor kept (0.4 measured) may change with Netgen's tets; the minimum must reach the floor (below)
  EXPECT_NE(r.out.find("made again with finer tets inside (size factor 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("since the first fill's min scaled Jacobian was 0.1"), std::string::npos) << r.out;
  const double volume = 6 * kPi - 3 * (0.2 * std::sqrt(0.96) + std::asin(0.2) - 0.2);
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  want.volume = volume;
  want.rel_tol = 0.02;  // the bound for real parts
  hexloom::test::expect_valid_exodus(exo, want);
  using hexloom::test::outside_check;
  outside_check("exo_check.py", exo.string());
  outside_check("exo_vtk_check.py", exo.string());
  outside_check("hexcheck.py", exo.string() + " --volume " + std::to_string(volume) + " --rel-tol 0.02");
  if (!HasFailure()) fs::remove_all(j.dir);
}

}  // namespace

namespace {

// A 2x1x1 brick at size 0.5 forced to the fill; `keep` is its `set fill keep size` setting. Its surface 1 (the z = +0.5
// face) is a grid of a x b quads before the dicing, six diced quads each after it.
hexloom::test::ExodusFacts filled_brick_sets(const std::string& name, const char* keep) {
  const JournalRun j = run_journal(
      "sets_" + name, std::string("brick x 2 y 1 z 1\nvolume 1 size 0.5\nvolume 1 scheme fill\nset fill keep size ") +
                          keep + "\nmesh volume 1\nblock 1 volume 1\nsideset 1 surface 1\nnodeset 2 surface 1\n");
  const auto& r = j.run;
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.find("meshed again at twice the size asked for") != std::string::npos, std::string(keep) == "on")
      << r.out;
  hexloom::test::ExodusExpect want;
  want.node_sets = 1;
  want.side_sets = 1;
  want.volume = 2.0;
  hexloom::test::ExodusFacts f = hexloom::test::expect_valid_exodus(j.exo, want);
  if (!testing::Test::HasFailure()) fs::remove_all(j.dir);
  return f;
}

TEST(FillCliSets, SideAndNodeSetsOfAFilledVolumeAreItsDicedFaces) {
  // surfaces kept at the size asked for: surface 1 is 4x2 quads, 48 diced quads; its nodes are the grid refined 2x
  // (corners, edge midpoints and the diagonals' midpoints at the quad centres: 9 x 5) and two centroids per quad
  const hexloom::test::ExodusFacts f = filled_brick_sets("kept", "off");
  EXPECT_EQ(f.side_faces, 6u * 4 * 2);
  ASSERT_EQ(f.model.node_sets.size(), 1u);
  EXPECT_EQ(f.model.node_sets[0].nodes.size(), 9u * 5 + 2 * 8);
}

TEST(FillCliSets, TheFillKeepsTheSizeAskedForByMeshingTheSurfacesAtTwice) {
  // the default: surface 1 is meshed at size 1 (2x1 quads) and diced (12 quads, edges of 0.5: the size asked for)
  const hexloom::test::ExodusFacts f = filled_brick_sets("doubled", "on");
  EXPECT_EQ(f.side_faces, 6u * 2 * 1);
  ASSERT_EQ(f.model.node_sets.size(), 1u);
  EXPECT_EQ(f.model.node_sets[0].nodes.size(), 5u * 3 + 2 * 2);
}

}  // namespace

namespace {

// A cone webcut in two (merged): the tip's weave stalls and the fill refines the surface it shares with the frustum
// below, so both are filled together (fill groups, docs/fill.md) and the two blocks conform: no boundary face of the
// union lies on the cut plane z = 0.5, the union is closed, and its volume is the cone's.
GroupRun run_cut_cone(const std::string& name, const std::string& meshing) {
  return run_journal("group_" + name,
                     "frustum height 3 radius 1.5 top 0\nwebcut volume 1 zplane offset 0.5\nmerge volume all\n"
                     "volume all size 0.4\nvolume all scheme auto\n" +
                         meshing + "block 1 volume 1\nblock 2 volume 2\n");
}

void expect_conforming_cone(const GroupRun& g) {
  hexloom::test::ExodusExpect want;
  want.blocks = 2;
  want.volume = kPi * 2.25 * 3 / 3;
  want.rel_tol = 0.03;
  const hexloom::test::ExodusFacts f = hexloom::test::expect_valid_exodus(g.exo, want);
  const hexloom::QuadMesh b = hexloom::boundary_quads(f.hexes);
  EXPECT_TRUE(hexloom::check_valid(b, true).empty());
  EXPECT_TRUE(hexloom::check_valid(f.hexes, &b).empty());
  std::size_t on_cut = 0;
  for (const hexloom::Quad& q : b.quads()) {
    bool all = true;
    for (hexloom::NodeId n : q) all = all && std::abs(b.position(n).z - 0.5) < 1e-9;
    on_cut += all;
  }
  EXPECT_EQ(on_cut, 0u) << "the two volumes' meshes do not conform on the cut";
  using hexloom::test::outside_check;
  outside_check("exo_check.py", g.exo.string());
  outside_check("hexcheck.py", g.exo.string() + " --volume " + std::to_string(kPi * 2.25) + " --rel-tol 0.03");
}

TEST(FillCliGroups, AStalledVolumeIsFilledWithTheVolumeBelowIt) {
  const GroupRun g = run_cut_cone("all", "mesh volume all\n");
  ASSERT_EQ(g.run.rc, 0) << g.run.out;
  EXPECT_NE(g.run.out.find("volume 1: its fill refines surface meshes that volume 2 uses: they are filled with it"),
            std::string::npos) << g.run.out;
  EXPECT_NE(g.run.out.find("(fill: tet dicing, with volume 1)"), std::string::npos) << g.run.out;
  expect_conforming_cone(g);
  if (!testing::Test::HasFailure()) fs::remove_all(g.dir);
}

TEST(FillCliGroups, AMeshedNeighbourIsRefilledAndSaysSo) {
  const GroupRun g = run_cut_cone("replaced", "mesh volume 2\nmesh volume 1\n");
  ASSERT_EQ(g.run.rc, 0) << g.run.out;
  EXPECT_NE(g.run.out.find("(the hexes of volume 2 are replaced)"), std::string::npos) << g.run.out;
  expect_conforming_cone(g);
  if (!testing::Test::HasFailure()) fs::remove_all(g.dir);
}

TEST(FillCliGroups, ANeighbourMeshedWithTetsIsNotReplaced) {
  // the shared surface is meshed with quads first, which the tets of volume 2 then split into triangles
  const GroupRun g = run_cut_cone("tets", "volume 2 scheme tetmesh\nmesh surface 3\nmesh volume 2\nmesh volume 1\n");
  EXPECT_NE(g.run.rc, 0) << g.run.out;
  EXPECT_NE(g.run.out.find("meshed with tets, whose mesh would no longer conform"), std::string::npos) << g.run.out;
  EXPECT_FALSE(fs::exists(g.exo));
  if (!testing::Test::HasFailure()) fs::remove_all(g.dir);
}

}  // namespace

namespace {

TEST(FillCliGroups, AHexSchemeRefusesASurfaceTetsMeshedWithTriangles) {
  // was "map::at": volume 2's tets mesh the shared surface 3 with triangles before volume 1 is meshed
  const GroupRun g = run_cut_cone("tris", "volume 2 scheme tetmesh\nmesh volume 2\nmesh volume 1\n");
  EXPECT_NE(g.run.rc, 0) << g.run.out;
  EXPECT_NE(g.run.out.find("volume 1: surface 3 is meshed with triangles (by volume 2's tets); its hex schemes need "
                           "quads: mesh volume 1 first"),
            std::string::npos) << g.run.out;
  EXPECT_FALSE(fs::exists(g.exo));
  if (!testing::Test::HasFailure()) fs::remove_all(g.dir);
}

}  // namespace

namespace {

/// Runs `journal` with `mesh volume 1` and the export added.
FillRun run_fill_journal(const std::string& name, const std::string& journal) {
  return run_journal(name, journal + "mesh volume 1\n");
}

/// The summary line's minimum scaled Jacobian ("scaled Jacobian min X avg").
double summary_min(const std::string& out) {
  const std::size_t at = out.rfind("scaled Jacobian min ");
  return at == std::string::npos ? -1 : std::stod(out.substr(at + 20));
}

const char* const kCoarseCylinder =
    "cylinder height 4 radius 2\nvolume 1 size 0.5\nsurface 1 2 scheme pave\nvolume 1 scheme weave\n";

}  // namespace

// The cylinder's surfaces at twice the size (caps of 14 quads) fill at 0.182, below the quality floor (`set fill
// quality`, 0.2 by default): the fill from the surfaces at the size asked for reaches 0.350 and is kept, with its
// edges at half the size asked for; the output says both.
TEST(FillCliRetry, ACoarseCylinderIsFilledFromTheSurfacesAtTheSizeAskedFor) {
  const FillRun f = run_fill_journal("coarse_cyl", kCoarseCylinder);
  ASSERT_EQ(f.run.rc, 0) << f.run.out;
  EXPECT_NE(f.run.out.find("reaches min scaled Jacobian 0.1"), std::string::npos) << f.run.out;
  EXPECT_NE(f.run.out.find("kept the fill from the surfaces at the size asked for (min scaled Jacobian 0.3"),
            std::string::npos) << f.run.out;
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.3;
  want.volume = kPi * 4 * 4;
  want.rel_tol = 0.03;
  const auto facts = hexloom::test::expect_valid_exodus(f.exo, want);
  EXPECT_NEAR(facts.min_sj, summary_min(f.run.out), 1e-3);
  hexloom::test::outside_check("hexcheck.py", f.exo.string());
  if (!HasFailure()) fs::remove_all(f.dir);
}

// `set fill quality off` keeps the first fill (no retry); `set fill quality 0.99` makes every fill compare, and where
// the fill from the surfaces at the size asked for is worse (the quarter torus) the model mesh goes back to the first:
// the exported mesh is that fill's (its minimum, its hex count), valid and closed.
TEST(FillCliRetry, TheQualityFloorIsASettingAndAWorseSecondFillIsUndone) {
  {
    const FillRun f = run_fill_journal("cyl_off", std::string(kCoarseCylinder) + "set fill quality off\n");
    ASSERT_EQ(f.run.rc, 0) << f.run.out;
    EXPECT_EQ(f.run.out.find("kept the fill"), std::string::npos) << f.run.out;
    EXPECT_EQ(f.run.out.find("made again with finer tets"), std::string::npos) << f.run.out;
    EXPECT_LT(summary_min(f.run.out), 0.2) << f.run.out;
    hexloom::test::expect_valid_exodus(f.exo, {});
    if (!HasFailure()) fs::remove_all(f.dir);
  }
  const FillRun f = run_fill_journal(
      "qtorus_099", "torus major 3 minor 0.75\nwebcut volume 1 with plane xplane\nwebcut volume all with plane yplane\n"
                    "delete volume 2 3 4\nvolume 1 size 0.3\nsurface all scheme pave\nvolume 1 scheme weave\n"
                    "set fill quality 0.99\n");
  ASSERT_EQ(f.run.rc, 0) << f.run.out;
  const std::string key = "kept the fill from the surfaces at twice the size (min scaled Jacobian ";
  const std::size_t kept = f.run.out.find(key);
  ASSERT_NE(kept, std::string::npos) << f.run.out;
  const double first = std::stod(f.run.out.substr(kept + key.size()));
  EXPECT_NEAR(summary_min(f.run.out), first, 1e-3) << f.run.out;
  hexloom::test::ExodusExpect want;
  want.min_sj = first - 1e-3;
  want.volume = kPi * kPi * 3 * 0.75 * 0.75 / 2;  // a quarter of 2 pi^2 R r^2
  want.rel_tol = 0.03;
  const auto facts = hexloom::test::expect_valid_exodus(f.exo, want);
  EXPECT_NEAR(facts.min_sj, first, 1e-3);
  hexloom::test::outside_check("hexcheck.py", f.exo.string());
  if (!HasFailure()) fs::remove_all(f.dir);
}

TEST(FillCliRetry, AQualityFloorOutsideZeroToOneIsAnErrorNamingTheLine) {
  const FillRun f = run_fill_journal("quality_bad", "brick x 1\nset fill quality 2\n");
  EXPECT_NE(f.run.rc, 0);
  EXPECT_NE(f.run.out.find("fill_quality_bad.jou:2: "), std::string::npos) << f.run.out;
  EXPECT_NE(f.run.out.find("set fill quality: 2 is not a scaled Jacobian (0 to 1, or off"), std::string::npos)
      << f.run.out;
  EXPECT_FALSE(fs::exists(f.exo));
  fs::remove_all(f.dir);
}

// Netgen's 3-D optimiser writes "BFGS update error2" to stderr on this torus's tets (harmless: the fill is valid);
// the user's output must show hexloom's lines only (fill/src/tets.cpp captures Netgen's stderr for its errors).
TEST(FillCliOutput, NetgenDiagnosticsStayOutOfTheOutput) {
  const FillRun f = run_fill_journal("torus_quiet", "torus major 2 minor 0.5\nvolume 1 size 0.2\nvolume 1 scheme weave\n");
  ASSERT_EQ(f.run.rc, 0) << f.run.out;
  EXPECT_NE(f.run.out.find("fill: tet dicing"), std::string::npos) << f.run.out;
  EXPECT_EQ(f.run.out.find("BFGS"), std::string::npos) << f.run.out;
  hexloom::test::expect_valid_exodus(f.exo, {});
  if (!HasFailure()) fs::remove_all(f.dir);
}

// End-to-end journal tests through the CLI (issue 2's acceptance criteria). Every exported mesh is checked in the
// project (fixtures/exodus_checks.hpp), then by the outside checkers when they are there (fixtures/outside_checkers.hpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hexloom/io/exodus.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"
#include "fixtures/read_text.hpp"

using namespace hexloom;
namespace fs = std::filesystem;

namespace {

using hexloom::test::CliRun;
using hexloom::test::ExodusExpect;
using hexloom::test::expect_valid_exodus;
using hexloom::test::outside_check;
CliRun run(const std::string& cmd) { return hexloom::test::run_command(cmd); }

class E2E : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hexloom_e2e_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  CliRun hexloom(const std::string& args) { return run(std::string(HEXLOOM_EXE) + " " + args); }
  fs::path dir_;
};

const char* kBrick =
    "brick x 10 y 4 z 2\n"
    "volume 1 size 1\n"
    "mesh volume 1\n"
    "block 1 volume 1\n"
    "nodeset 1 surface 4\n"
    "sideset 2 surface 6\n"
    "export mesh \"b.e\" overwrite\n";

}  // namespace

TEST_F(E2E, BrickMeshesTo80HexesWithSetsAsSpecified) {
  std::string j = write("brick.jou", kBrick);
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  fs::path e = dir_ / "b.e";  // relative export paths resolve against the journal's directory
  ASSERT_TRUE(fs::exists(e)) << r.out;
  ExodusExpect want;
  want.elems = 80;
  want.nodes = 165;
  want.node_sets = want.side_sets = 1;
  want.min_sj = 0.999999;
  want.volume = 80;
  want.rel_tol = 1e-9;
  const io::ExodusModel m = expect_valid_exodus(e, want).model;
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].id, 1);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 15u);
  for (auto n : m.node_sets[0].nodes) EXPECT_NEAR(m.coords[n - 1].x, -5.0, 1e-12);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].id, 2);
  ASSERT_EQ(m.side_sets[0].elems.size(), 8u);
  const auto& blk = m.blocks.at(0);
  for (std::size_t i = 0; i < 8; ++i) {
    auto el = m.side_sets[0].elems[i] - 1, side = m.side_sets[0].sides[i] - 1;
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = m.coords[blk.conn[el * 8 + hexdesc::face_nodes[side][k]] - 1];
    for (auto& q : p) EXPECT_NEAR(q.x, 5.0, 1e-12);
    Vec3 n = cross(p[1] - p[0], p[3] - p[0]);
    EXPECT_GT(n.x, 0) << "side face must point outward (+x)";
  }
  HEXLOOM_SKIP_WITHOUT_OUTSIDE_CHECKERS();
  std::string a = outside_check("exo_check.py", e.string() + " --min-sj 0.999999");
  EXPECT_NE(a.find("num_nodes 165  num_elem 80"), std::string::npos) << a;
  EXPECT_NE(a.find("inward faces 0"), std::string::npos) << a;
  std::string b = outside_check("exo_vtk_check.py", e.string() + " --min-sj 0.999999");
  EXPECT_NE(b.find("nodes 165  elements 80"), std::string::npos) << b;
  outside_check("hexcheck.py", e.string() + " --hexes 80 --volume 80 --min-sj 0.999999");
}

TEST_F(E2E, CommandLineAliasesAndDashC) {
  std::string j = write("b.jou", kBrick);
  CliRun r = hexloom("-batch -nographics -nojournal -input " + j);
  EXPECT_EQ(r.rc, 0) << r.out;
  CliRun c = hexloom("-c \"brick x 2; volume 1 interval 2; mesh volume 1; export mesh '" + (dir_ / "c.e").string() +
                  "' overwrite\"");
  EXPECT_EQ(c.rc, 0) << c.out;
  EXPECT_EQ(io::read_exodus((dir_ / "c.e").string()).num_elems(), 8u);
  EXPECT_EQ(hexloom("--version").rc, 0);
  EXPECT_NE(hexloom("--help").out.find("usage"), std::string::npos);
  EXPECT_NE(hexloom("--bogus").rc, 0);
}

struct BadCase {
  const char* name;
  const char* journal;
  const char* expect;  ///< substring of the error message
};

TEST_F(E2E, BadInputGivesOneLineErrorWithLocationAndNoFile) {
  fs::create_directories(dir_ / "sub");
  std::ofstream(dir_ / "exists.e") << "old";
  const BadCase cases[] = {
      {"unknown", "brick x 1\nfrobnicate volume 1\nexport mesh 'out.e'\n", "unknown command 'frobnicate'"},
      {"ambiguous", "brick x 1\ns 1 size 2\n", "is ambiguous"},
      {"missing", "brick x 1\nvolume 1 size\n", "missing value for size"},
      {"noentity", "brick x 1\nvolume 9 size 1\n", "volume 9 does not exist"},
      {"undefined", "brick x {width}\n", "undefined variable 'width'"},
      {"playback", "playback 'nowhere.jou'\n", "cannot read"},
      {"exists", "brick x 1\nmesh volume 1\nexport mesh 'exists.e'\n", "file exists"},
      {"nodir", "brick x 1\nmesh volume 1\nexport mesh 'no/such/dir/x.e'\n", "does not exist"},
  };
  for (const BadCase& c : cases) {
    std::string j = write(std::string(c.name) + ".jou", c.journal);
    CliRun r = hexloom(j);
    EXPECT_NE(r.rc, 0) << c.name;
    EXPECT_NE(r.out.find(std::string(c.name) + ".jou:"), std::string::npos) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(": error: "), std::string::npos) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.name << ": " << r.out;
    EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << c.name;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.e"));
  std::ifstream in(dir_ / "exists.e");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "old") << "an existing file must not be touched without 'overwrite'";
  for (auto& f : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(f.path().string().find(".tmp."), std::string::npos) << "left a temporary file " << f.path();
}

TEST_F(E2E, ContinueOnErrorRunsTheRestButFails) {
  std::string j = write("c.jou", "brick x 2\nbogus\nvolume 1 interval 1\nmesh volume 1\nexport mesh 'c.e'\n");
  CliRun r = hexloom("--continue-on-error " + j);
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(fs::exists(dir_ / "c.e")) << r.out;
}

TEST_F(E2E, ContinueOnErrorFailsForAnErrorInsidePlayback) {
  write("inner.jou", "brick x 2\nbrick q 1\n");
  std::string j = write("outer.jou", "playback 'inner.jou'\nvolume 1 interval 1\nmesh volume 1\nexport mesh 'c.e'\n");
  CliRun r = hexloom("--continue-on-error " + j);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("inner.jou:2: error:"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "c.e")) << "the rest of the outer journal ran: " << r.out;
  CliRun ok = hexloom("--continue-on-error -c \"playback '" + write("good.jou", "brick x 1\n") + "'\"");
  EXPECT_EQ(ok.rc, 0) << ok.out;
}

TEST_F(E2E, PlaybackIsRelativeToTheCallingJournal) {
  fs::create_directories(dir_ / "inc");
  write("inc/geom.jou", "#{side = 3}\nbrick x {side}\n");
  std::string j = write("main.jou", "playback 'inc/geom.jou'\nvolume 1 interval {side}\nmesh volume 1\n"
                                    "export mesh 'p.e' overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(io::read_exodus((dir_ / "p.e").string()).num_elems(), 27u);
}

TEST_F(E2E, ErrorInsidePlaybackNamesTheInnerFile) {
  write("inner.jou", "brick x 1\nbrick q 1\n");
  std::string j = write("outer.jou", "playback 'inner.jou'\n");
  CliRun r = hexloom(j);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("inner.jou:2: error:"), std::string::npos) << r.out;
}

TEST_F(E2E, BundledExampleRuns) {
  fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "examples" / "brick.jou";
  fs::copy_file(src, dir_ / "brick.jou");
  CliRun r = hexloom((dir_ / "brick.jou").string());
  ASSERT_EQ(r.rc, 0) << r.out;
  ExodusExpect want;
  want.elems = 80;
  want.nodes = 165;
  want.node_sets = want.side_sets = 1;
  want.min_sj = 0.999999;
  want.volume = 80;
  const io::ExodusModel m = expect_valid_exodus(dir_ / "brick.e", want).model;
  ASSERT_EQ(m.blocks.size(), 1u);
  ASSERT_EQ(m.node_sets.size(), 1u);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.blocks.at(0).name, "steel");
  EXPECT_EQ(m.node_sets.at(0).name, "fixed");
  EXPECT_EQ(m.side_sets.at(0).name, "load");
  EXPECT_NE(r.out.find("Scaled Jacobian"), std::string::npos) << r.out;
  outside_check("exo_check.py", (dir_ / "brick.e").string());
  hexloom::test::outside_check_readers((dir_ / "brick.e").string());
  outside_check("exo_vtk_check.py", (dir_ / "brick.e").string());
}

TEST_F(E2E, JournalReferenceDocMatchesTheCommandTable) {
  CliRun r = hexloom("--list-commands");
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(hexloom::test::read_text(fs::path(HEXLOOM_SOURCE_DIR) / "docs" / "journal.md"), r.out) << "docs/journal.md is stale: regenerate with `hexloom --list-commands > docs/journal.md`";
}

TEST_F(E2E, WovenBrickIsStructuredAndPassesTheCheckers) {
  std::string j = write("w.jou",
                        "brick x 3 y 4 z 5\nvolume 1 size 1\nvolume 1 scheme weave\nmesh volume 1\nlist weave\n"
                        "export mesh 'w.e' overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("weave complete"), std::string::npos) << r.out;
  ExodusExpect want;
  want.elems = 60;
  want.nodes = 4u * 5 * 6;
  want.min_sj = 0.999;
  want.volume = 60;
  expect_valid_exodus(dir_ / "w.e", want);
  HEXLOOM_SKIP_WITHOUT_OUTSIDE_CHECKERS();
  std::string h = outside_check("hexcheck.py", (dir_ / "w.e").string() + " --hexes 60 --volume 60 --min-sj 0.999");
  EXPECT_NE(h.find("irregular 0"), std::string::npos) << h;
  EXPECT_NE(h.find("12 sheets"), std::string::npos) << h;
  outside_check("exo_check.py", (dir_ / "w.e").string());
  hexloom::test::outside_check_readers((dir_ / "w.e").string());
  outside_check("exo_vtk_check.py", (dir_ / "w.e").string());
}

TEST_F(E2E, SweptPlateWithHoleAndQuarterTorusPassTheCheckersWithSets) {
  // two shapes the weave stalls on, meshed by `scheme sweep`; node and side sets on swept surfaces
  std::string j = write("s.jou",
            "brick x 10 y 10 z 2\ncylinder height 4 radius 2\nsubtract 2 from 1\n"
            "volume 1 scheme sweep\nvolume 1 size 0.8\nmesh volume 1\nblock 1 volume 1\n"
            "nodeset 1 surface 12\nsideset 2 surface all\nexport mesh 'plate.e' overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("(sweep "), std::string::npos) << r.out;
  std::string t = write("t.jou",
                        "torus major 2 minor 0.5\nwebcut volume 1 with plane xplane\nwebcut volume all with plane yplane\n"
                        "delete volume 2 3 4\nvolume 1 scheme sweep\nvolume 1 size 0.2\nmesh volume 1\n"
                        "export mesh 'torus.e' overwrite\n");
  CliRun rt = hexloom(t);
  ASSERT_EQ(rt.rc, 0) << rt.out;
  ExodusExpect plate;
  plate.node_sets = plate.side_sets = 1;
  plate.min_sj = 0.5;
  plate.volume = 10 * 10 * 2 - std::numbers::pi * 2 * 2 * 2;  // faceted hole: a little more
  plate.rel_tol = 0.02;
  expect_valid_exodus(dir_ / "plate.e", plate);
  ExodusExpect torus;
  torus.min_sj = 0.4;
  torus.volume = std::numbers::pi * 0.5 * 0.5 * 2 * std::numbers::pi * 2 / 4;  // a quarter of the torus
  torus.rel_tol = 0.05;
  expect_valid_exodus(dir_ / "torus.e", torus);
  outside_check("hexcheck.py", (dir_ / "plate.e").string() + " --min-sj 0.5");
  outside_check("exo_check.py", (dir_ / "plate.e").string() + " --min-sj 0.5");
  hexloom::test::outside_check_readers((dir_ / "plate.e").string());
  outside_check("exo_vtk_check.py", (dir_ / "plate.e").string() + " --min-sj 0.5");
  outside_check("hexcheck.py", (dir_ / "torus.e").string() + " --min-sj 0.4");
  outside_check("exo_vtk_check.py", (dir_ / "torus.e").string() + " --min-sj 0.4");
}

TEST_F(E2E, PillowedWovenCubeStaysValid) {
  std::string j = write("p.jou",
                        "brick x 3\nvolume 1 interval 3\nvolume 1 scheme weave\nmesh volume 1\npillow volume 1\n"
                        "export mesh 'p.e' overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  ExodusExpect want;
  want.elems = 27u + 54u;  // one new hex per boundary face
  want.min_sj = 0.2;
  want.volume = 27;
  expect_valid_exodus(dir_ / "p.e", want);
  outside_check("hexcheck.py", (dir_ / "p.e").string() + " --hexes 81 --volume 27 --min-sj 0.2");
  outside_check("exo_vtk_check.py", (dir_ / "p.e").string() + " --min-sj 0.2");
}

TEST_F(E2E, ExportMeshToVtuForParaView) {
  std::string j = write("v.jou", "brick x 2\nvolume 1 interval 2\nmesh volume 1\nexport mesh 'v.vtu' overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(hexloom::test::read_text(dir_ / "v.vtu").find("NumberOfCells=\"8\""), std::string::npos);
  CliRun again = hexloom(write("v2.jou", "brick x 2\nmesh volume 1\nexport mesh 'v.vtu'\n"));
  EXPECT_NE(again.rc, 0);
  EXPECT_NE(again.out.find("file exists"), std::string::npos) << again.out;
}

TEST_F(E2E, SurfaceOnlyJournalExportsQuad4Blocks) {
  std::string j = write("s.jou",
                        "brick x 4 y 2 z 1\nsurface 1 size 0.5\nmesh surface 1\nblock 3 surface 1\nblock 3 name 'top'\n"
                        "export mesh 's.e' dimension 3 overwrite\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  ExodusExpect want;
  want.elems = 32;  // even, as quadcheck --even asks
  want.nodes = 9u * 5;
  want.min_sj = 0.999;
  const hexloom::test::ExodusFacts f = expect_valid_exodus(dir_ / "s.e", want);
  const io::ExodusModel& m = f.model;
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].elem_type, "QUAD4");
  EXPECT_EQ(m.blocks[0].name, "top");
  EXPECT_EQ(f.quads.num_quads(), 32u);
  outside_check("quadcheck.py", (dir_ / "s.e").string() + " --even --min-sj 0.999");
}

TEST_F(E2E, HardcopyWritesPngAndSvg) {
  std::string j = write("h.jou", "brick x 2\nvolume 1 interval 2\nmesh volume 1\nhardcopy 'm.png' cut x\nhardcopy 'm.svg' svg explode 0.5\n");
  CliRun r = hexloom(j);
  ASSERT_EQ(r.rc, 0) << r.out;
  std::ifstream png(dir_ / "m.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_NE(hexloom::test::read_text(dir_ / "m.svg").find("<svg"), std::string::npos);
  EXPECT_NE(hexloom(write("h2.jou", "hardcopy 'x.png'\n")).rc, 0);  // nothing meshed
}

// A cube with valence-3 and valence-5 nodes on every face (a pillowed patch per face), whisker-woven and taken
// through the journal's primal steps (placement with untangling and smoothing, automatic pillowing), exported
// to Exodus and checked by the independent checkers in ../shared/tools.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "hexloom/core/log.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"
#include "fixtures/cli_run.hpp"

using namespace hexloom;
namespace fs = std::filesystem;

TEST(WovenPatchCube, ExportsValidWithMinScaledJacobianAbove02) {
  for (auto [n, k] : {std::pair{4, 2}, std::pair{6, 2}, std::pair{6, 4}}) {
    log::set_level(log::Level::Error);
    QuadMesh s = weave::pillowed_patch_cube_surface(n, k);
    weave::WeaveResult r = weave::weave(s);
    ASSERT_TRUE(r.complete) << n << "/" << k << "\n" << r.report;
    HexMesh hm = std::move(r.hexes);
    primal::place_interior_nodes(hm, s.num_nodes());
    primal::auto_pillow(hm);
    log::set_level(log::Level::Info);
    ASSERT_TRUE(check_valid(hm).empty());
    EXPECT_EQ(primal::count_inverted(hm).inverted, 0u) << n << "/" << k;
    quality::Summary q = primal::hex_quality(hm, quality::Metric::ScaledJacobian);
    std::printf("woven pillowed-patch cube %d/%d: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", n, k,
                hm.num_hexes(), q.min, q.average);
    EXPECT_GE(q.min, 0.2) << n << "/" << k;
    // export and check independently
    io::ExodusModel em;
    for (NodeId v : id_range<NodeId>(hm.num_nodes())) em.coords.push_back(hm.position(v));
    io::ExodusBlock b;
    b.id = 1;
    b.name = "cube";
    b.elem_type = "HEX8";
    for (const Hex& h : hm.hexes())
      for (NodeId v : h) b.conn.push_back(static_cast<std::int64_t>(v.v) + 1);
    em.blocks.push_back(b);
    const fs::path f = fs::temp_directory_path() / ("hexloom_patch_cube_" + std::to_string(::getpid()) + ".e");
    io::write_exodus(em, f.string(), true);
    const fs::path tools(HEXLOOM_SHARED_TOOLS);
    ASSERT_TRUE(fs::exists(tools / "hexcheck.py")) << "independent checkers not found at " << tools;
    test::CliRun exo =
        test::run_command("/usr/bin/python3 " + (tools / "exo_check.py").string() + " " + f.string() + " --quiet --min-sj 0.2");
    EXPECT_EQ(exo.rc, 0) << exo.out;
    test::CliRun vtk = test::run_command("/usr/bin/python3 " + (tools / "exo_vtk_check.py").string() + " " + f.string() +
                                         " --min-sj 0.2");
    EXPECT_EQ(vtk.rc, 0) << vtk.out;
    const double volume = static_cast<double>(n) * n * n;
    test::CliRun hex = test::run_command("/usr/bin/python3 " + (tools / "hexcheck.py").string() + " " + f.string() +
                                         " --min-sj 0.2 --volume " + std::to_string(volume) + " --rel-tol 0.001");
    EXPECT_EQ(hex.rc, 0) << hex.out;
    fs::remove(f);
  }
}

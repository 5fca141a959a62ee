// A cube with valence-3 and valence-5 nodes on every face (a pillowed patch per face), whisker-woven and taken
// through the journal's primal steps (placement with untangling and smoothing, automatic pillowing), exported
// to Exodus and checked in the project (fixtures/exodus_checks.hpp) and by the independent checkers in
// ../shared/tools when they are there.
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
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"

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
    const double volume = static_cast<double>(n) * n * n;
    test::ExodusExpect want;
    want.elems = hm.num_hexes();
    want.nodes = hm.num_nodes();
    want.min_sj = 0.2;
    want.volume = volume;
    want.rel_tol = 0.001;
    const test::ExodusFacts got = test::expect_valid_exodus(f, want);
    EXPECT_NEAR(got.min_sj, q.min, 1e-9) << "the file's min scaled Jacobian is the mesh's";
    test::outside_check("exo_check.py", f.string() + " --quiet --min-sj 0.2");
    test::outside_check("exo_vtk_check.py", f.string() + " --min-sj 0.2");
    test::outside_check("hexcheck.py", f.string() + " --min-sj 0.2 --volume " + std::to_string(volume) + " --rel-tol 0.001");
    fs::remove(f);
  }
}

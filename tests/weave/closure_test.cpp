// Constructive cavity closure (loop contraction + sheet insertion) on surfaces with known answers, and the
// weave's use of it on fronts where the moves alone stall.
#include <gtest/gtest.h>

#include <algorithm>

#include "hexloom/core/log.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/weave/closure.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"
#include "mesh_checks.hpp"

using namespace hexloom;
namespace ww = hexloom::weave;

namespace {
std::vector<ww::CavityQuad> quads_of(const QuadMesh& s) {
  std::vector<ww::CavityQuad> out;
  for (const Quad& q : s.quads()) out.push_back({q[0].v, q[1].v, q[2].v, q[3].v});
  return out;
}

/// The fill as a HexMesh over the surface's nodes (new nodes at the centroid: topology only).
HexMesh mesh_of(const QuadMesh& s, const ww::CavityFill& f) {
  HexMesh m;
  Vec3 c;
  for (NodeId n : id_range<NodeId>(s.num_nodes())) {
    m.add_node(s.position(n));
    c += s.position(n);
  }
  c = c / static_cast<double>(s.num_nodes());
  for (std::size_t i = 0; i < f.nodes.size(); ++i) m.add_node(c);
  for (const auto& h : f.hexes) {
    Hex hx;
    for (int k = 0; k < 8; ++k) hx[k] = NodeId(h[k]);
    m.add_hex(hx);
  }
  return m;
}
}  // namespace

TEST(CavityFill, SingleCubeIsOneHex) {
  QuadMesh s = ww::brick_surface(1, 1, 1);
  ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()));
  ASSERT_TRUE(f.closed) << f.reason;
  EXPECT_EQ(f.hexes.size(), 1u);
  EXPECT_EQ(f.sheets, 0u);
  EXPECT_TRUE(f.nodes.empty());
  EXPECT_TRUE(check_valid(mesh_of(s, f), &s).empty());
}

TEST(CavityFill, TwoByOneByOneIsOneSheetOfOneHex) {
  // the ring around the middle contracts to the cube; re-inserting it as a sheet gives the structured answer
  QuadMesh s = ww::brick_surface(2, 1, 1);
  ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()));
  ASSERT_TRUE(f.closed) << f.reason;
  EXPECT_EQ(f.sheets, 1u);
  EXPECT_EQ(f.hexes.size(), 2u);  // smaller side of the middle ring: one end quad, all four nodes on the rail
  EXPECT_TRUE(f.nodes.empty());
  EXPECT_TRUE(check_valid(mesh_of(s, f), &s).empty());
}

TEST(CavityFill, ClosesBricksIrregularCubesCylindersAndPrisms) {
  for (const QuadMesh& s : {ww::brick_surface(2, 2, 2), ww::brick_surface(3, 5, 7), ww::l_block_surface(2, 3),
                            ww::cylinder_surface(3, 4),
                            ww::prism_surface(5, 3)}) {
    ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()));
    ASSERT_TRUE(f.closed) << s.num_quads() << " quads: " << f.reason;
    HexMesh m = mesh_of(s, f);
    auto bad = check_valid(m, &s);
    EXPECT_TRUE(bad.empty()) << s.num_quads() << " quads: " << (bad.empty() ? "" : bad.front());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(m), 0u) << s.num_quads() << " quads";
    EXPECT_GT(f.sheets, 0u);
  }
}

TEST(CavityFill, RejectsOddOpenAndNonSphereSurfaces) {
  QuadMesh s = ww::brick_surface(2, 2, 2);
  auto q = quads_of(s);
  auto open = q;
  open.pop_back();
  open.pop_back();
  EXPECT_NE(ww::check_cavity_surface(open).find("open"), std::string::npos);
  auto odd = q;
  odd.pop_back();
  EXPECT_NE(ww::check_cavity_surface(odd).find("odd"), std::string::npos);
  auto flipped = q;
  std::swap(flipped[0][1], flipped[0][3]);
  EXPECT_FALSE(ww::check_cavity_surface(flipped).empty());
  ww::CavityFill f = ww::fill_cavity(odd, 100);
  EXPECT_FALSE(f.closed);
  EXPECT_NE(f.reason.find("odd"), std::string::npos);
  EXPECT_TRUE(f.hexes.empty());
}

TEST(CavityFill, AcceptanceTestCanRejectEveryFill) {
  QuadMesh s = ww::brick_surface(2, 2, 1);
  std::size_t calls = 0;
  ww::CavityFillOptions small;
  small.budget = 300;
  ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()), small,
                                     [&](const std::vector<ww::CavityHex>&) { return ++calls, false; });
  EXPECT_FALSE(f.closed);
  EXPECT_GT(calls, 1u);  // alternatives were tried
  EXPECT_NE(f.reason.find("rejected"), std::string::npos);
}

TEST(CavityFill, ASearchWithoutProgressStopsBeforeItsBudget) {
  // Every fill is rejected, so the search of the pillowed-patch cube (144 quads) reaches cubes, its smallest
  // surfaces, after 16 surfaces and then finds nothing smaller: it stops 64 surfaces later (max(64, 16)). Without
  // the rule it goes on, rejecting fills, until its budget (500 * 40 / 144 = 138 surfaces) runs out.
  QuadMesh s = ww::pillowed_patch_cube_surface(4, 2);
  ww::CavityFillOptions o;
  o.budget = 500;
  o.pillow_fallback = false;
  auto reject_all = [](const std::vector<ww::CavityHex>&) { return false; };
  ww::CavityFill stopped = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()), o, reject_all);
  o.stop_without_progress = false;
  ww::CavityFill full = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()), o, reject_all);
  EXPECT_FALSE(stopped.closed);
  EXPECT_FALSE(stopped.budget_exhausted);
  EXPECT_NE(stopped.reason.find("no progress: the smallest surface (6 quads) was reached after 16 surfaces and the "
                                "next 64 brought nothing smaller"),
            std::string::npos)
      << stopped.reason;
  EXPECT_EQ(stopped.surfaces_examined, 81u);
  EXPECT_FALSE(full.closed);
  EXPECT_TRUE(full.budget_exhausted);
  EXPECT_NE(full.reason.find("search budget of 138 surfaces exhausted"), std::string::npos) << full.reason;
  EXPECT_EQ(full.surfaces_examined, 139u);
}

TEST(CavityFill, ChecksNearTheStepAgreeWithChecksOfTheWholeComplex) {
  // The search checks each child's complex only near what its step changed; with verify_local_checks it also
  // checks the whole complex. On fills of bricks, an L block, a cylinder and a prism, and on the long search of
  // the pillowed-patch cube with every fill rejected (556 surfaces: contractions, flips, glued hexes, seams),
  // the two must agree on every child, and the fills close as before.
  for (const QuadMesh& s : {ww::brick_surface(2, 2, 2), ww::brick_surface(3, 5, 7), ww::l_block_surface(2, 3),
                            ww::cylinder_surface(3, 4), ww::prism_surface(5, 3)}) {
    ww::CavityFillOptions o;
    o.verify_local_checks = true;
    ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()), o);
    ASSERT_TRUE(f.closed) << s.num_quads() << " quads: " << f.reason;
    EXPECT_EQ(f.check_mismatches, 0u) << s.num_quads() << " quads";
    EXPECT_TRUE(check_valid(mesh_of(s, f), &s).empty());
  }
  QuadMesh s = ww::pillowed_patch_cube_surface(4, 2);
  ww::CavityFillOptions o;
  o.budget = 2000;  // 2000 * 40 / 144 = 555 surfaces
  o.verify_local_checks = true;
  o.stop_without_progress = false;
  o.pillow_fallback = false;
  ww::CavityFill f = ww::fill_cavity(quads_of(s), static_cast<std::uint32_t>(s.num_nodes()), o,
                                     [](const std::vector<ww::CavityHex>&) { return false; });
  EXPECT_EQ(f.surfaces_examined, 556u);
  EXPECT_EQ(f.check_mismatches, 0u);
}

TEST(WeaveClosure, AStoppedWeaveIsClosedConstructively) {
  // stop the moves early (max_moves): the front left is an even quad sphere with simple loops, which the
  // closure fills; the result is a valid hex mesh of the whole brick
  log::set_level(log::Level::Error);
  QuadMesh s = ww::brick_surface(4, 4, 4);
  ww::WeaveOptions stop;
  stop.max_moves = 20;
  stop.constructive_closure = false;
  ww::WeaveResult stalled = ww::weave(s, stop);
  stop.constructive_closure = true;
  ww::WeaveResult r = ww::weave(s, stop);
  log::set_level(log::Level::Info);
  ASSERT_FALSE(stalled.complete);
  // the stall says the move budget stopped it
  EXPECT_NE(stalled.report.find("the move budget ran out (20 moves, WeaveOptions::max_moves)"), std::string::npos)
      << stalled.report;
  EXPECT_TRUE(check_valid(stalled.hexes).empty());
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.front_faces, 0u);
  EXPECT_EQ(r.stats.closed_cavities, 1u);
  EXPECT_GT(r.stats.closure_hexes, 0u);
  EXPECT_GT(r.stats.closure_sheets, 0u);
  EXPECT_EQ(r.stats.hexes, stalled.stats.hexes + r.stats.closure_hexes);
  EXPECT_TRUE(check_valid(r.hexes, &s).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_EQ(r.stc.whiskers.size(), 0u);
  EXPECT_EQ(r.stats.sheets, r.stc.sheets.size());
}

TEST(WeaveClosure, EarlierFrontsTooLargeToCloseAreNotWovenAgain) {
  // The 4x4x4 brick stopped at 20 moves leaves a 90-face front. With the closure limited to 80-quad cavities that
  // front is not attempted, and the earlier fronts the closure would weave again (after 10, 5, 2 and 1 moves, and
  // the bare surface of 96 quads) are all larger than 90: none is woven again, all five are skipped. With the
  // default limit the first front closes and no earlier one is needed.
  log::set_level(log::Level::Error);
  QuadMesh s = ww::brick_surface(4, 4, 4);
  ww::WeaveOptions stop;
  stop.max_moves = 20;
  stop.closure_max_cavity = 80;
  ww::WeaveResult r = ww::weave(s, stop);
  stop.closure_max_cavity = ww::WeaveOptions{}.closure_max_cavity;
  ww::WeaveResult closed = ww::weave(s, stop);
  log::set_level(log::Level::Info);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.front_faces, 90u);
  EXPECT_EQ(r.stats.closure_retries, 0u);
  EXPECT_EQ(r.stats.closure_retries_skipped, 5u);
  EXPECT_NE(ww::to_string(r.stats).find("closure retries skipped 5\n"), std::string::npos);
  EXPECT_TRUE(check_valid(r.hexes).empty());
  ASSERT_TRUE(closed.complete) << closed.report;
  EXPECT_EQ(closed.stats.closure_retries + closed.stats.closure_retries_skipped, 0u);
  EXPECT_TRUE(check_valid(closed.hexes, &s).empty());
}

TEST(WeaveClosure, IrregularCubeStallReportsWhyTheClosureFailed) {
  // Known limit: the flipped-edge cube's last 20-quad front has loops that cross themselves, which the closure
  // does not search by default; the report says so for that cavity.
  log::set_level(log::Level::Error);
  QuadMesh s = ww::irregular_cube_surface(4);
  ww::WeaveResult r = ww::weave(s);
  log::set_level(log::Level::Info);
  if (r.complete) {
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    return;
  }
  EXPECT_NE(r.report.find("not closed"), std::string::npos) << r.report;
  EXPECT_NE(r.report.find("crossed twice by one loop"), std::string::npos) << r.report;
  EXPECT_EQ(r.stats.closed_cavities, 0u);
  EXPECT_TRUE(check_valid(r.hexes).empty());
}

TEST(CavityFill, SelfCrossingCavitiesAreSearchedOnlyOnRequest) {
  QuadMesh s = ww::irregular_cube_surface(4);
  auto q = quads_of(s);
  EXPECT_GT(ww::loop_self_crossings(q), 0u);
  EXPECT_EQ(ww::loop_self_crossings(quads_of(ww::brick_surface(3, 4, 5))), 0u);
  ww::CavityFill refused = ww::fill_cavity(q, static_cast<std::uint32_t>(s.num_nodes()));
  EXPECT_FALSE(refused.closed);
  EXPECT_NE(refused.reason.find("crossed twice"), std::string::npos) << refused.reason;
  EXPECT_EQ(refused.surfaces_examined, 0u);
  ww::CavityFillOptions on;
  on.self_crossing = true;
  on.budget = 200;
  ww::CavityFill tried = ww::fill_cavity(q, static_cast<std::uint32_t>(s.num_nodes()), on);
  EXPECT_GT(tried.surfaces_examined, 0u);
  if (tried.closed) {  // a fill, if one is found, is a valid complex
    HexMesh m = mesh_of(s, tried);
    EXPECT_TRUE(check_valid(m, &s).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(m), 0u);
  } else {
    EXPECT_NE(tried.reason.find("budget"), std::string::npos) << tried.reason;
  }
}

TEST(WeaveBudgets, ATinyTrialBudgetStopsTheBlindChordTrialsAndSaysSo) {
  // The flipped-edge cube stalls after 60 moves and blind-chord lookaheads and closure searches that roll moves
  // back. With a budget of one trial move the first rolled-back trial ends the trials: the same 60 moves, fewer
  // rejected ones (34 against 126), and the stall says which budget stopped it. The brick needs no trial: it weaves to its structured 27 hexes with the same budget.
  log::set_level(log::Level::Error);
  QuadMesh s = ww::irregular_cube_surface(4);
  ww::WeaveOptions o;
  o.constructive_closure = false;
  ww::WeaveResult free_run = ww::weave(s, o);
  o.max_trial_moves = 1;
  ww::WeaveResult r = ww::weave(s, o);
  QuadMesh b = ww::brick_surface(3, 3, 3);
  ww::WeaveResult brick = ww::weave(b, o);
  log::set_level(log::Level::Info);
  ASSERT_FALSE(free_run.complete);
  EXPECT_EQ(free_run.budget_stop.find("trial moves"), std::string::npos) << free_run.budget_stop;
  ASSERT_FALSE(r.complete);
  EXPECT_EQ(r.stats.moves, free_run.stats.moves);
  EXPECT_LT(r.stats.rejected_moves, free_run.stats.rejected_moves)
      << r.stats.rejected_moves << " against " << free_run.stats.rejected_moves;
  EXPECT_NE(r.budget_stop.find("the budget of trial moves ran out"), std::string::npos) << r.budget_stop;
  EXPECT_NE(r.budget_stop.find("WeaveOptions::max_trial_moves"), std::string::npos) << r.budget_stop;
  EXPECT_NE(r.report.find("the budget of trial moves ran out"), std::string::npos) << r.report;
  EXPECT_TRUE(check_valid(r.hexes).empty());
  ASSERT_TRUE(brick.complete);
  EXPECT_EQ(brick.stats.hexes, 27u);
  EXPECT_TRUE(brick.budget_stop.empty());
  EXPECT_TRUE(check_valid(brick.hexes, &b).empty());
}

TEST(WeaveBudgets, ATinyTimeBudgetStopsTheMovesAndSaysSo) {
  log::set_level(log::Level::Error);
  QuadMesh s = ww::brick_surface(4, 4, 4);
  ww::WeaveOptions o;
  o.max_seconds = 1e-9;  // runs out at the first clock check, on any machine
  o.constructive_closure = false;
  ww::WeaveResult r = ww::weave(s, o);
  log::set_level(log::Level::Info);
  ASSERT_FALSE(r.complete);
  EXPECT_EQ(r.stats.moves, 0u);
  EXPECT_NE(r.budget_stop.find("the time budget ran out (0.0 s, during the moves)"), std::string::npos) << r.budget_stop;
  EXPECT_NE(r.report.find("the time budget ran out"), std::string::npos) << r.report;
  EXPECT_TRUE(check_valid(r.hexes).empty());
}

TEST(WeaveBudgets, ATinyClosureBudgetLeavesTheCavityOpenAndSaysSo) {
  // as AStoppedWeaveIsClosedConstructively, with one surface per cavity for the closure's search
  log::set_level(log::Level::Error);
  QuadMesh s = ww::brick_surface(4, 4, 4);
  ww::WeaveOptions o;
  o.max_moves = 20;
  o.closure_cavity_budget = 1;
  ww::WeaveResult r = ww::weave(s, o);
  log::set_level(log::Level::Info);
  ASSERT_FALSE(r.complete);
  EXPECT_NE(r.budget_stop.find("the move budget ran out (20 moves, WeaveOptions::max_moves)"), std::string::npos)
      << r.budget_stop;
  EXPECT_NE(r.budget_stop.find("left open when the constructive closure's search ran out of its budget (1 surfaces "
                               "per cavity)"),
            std::string::npos)
      << r.budget_stop;
  EXPECT_NE(r.report.find("search budget of 1 surfaces exhausted"), std::string::npos) << r.report;
  EXPECT_TRUE(check_valid(r.hexes).empty());
}

TEST(WeaveBudgets, NoBudgetStopOnACompleteWeave) {
  QuadMesh s = ww::brick_surface(3, 3, 3);
  ww::WeaveResult r = ww::weave(s);
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(r.budget_stop.empty()) << r.budget_stop;
  EXPECT_TRUE(check_valid(r.hexes, &s).empty());
}

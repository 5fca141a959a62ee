#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/interval_matching.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

/// The curve opposite `c` on a 4-sided surface s.
int opposite(const geom::Model& m, int s, int c) {
  auto loop = m.surface_loops(s)[0];
  for (std::size_t i = 0; i < 4; ++i)
    if (loop[i].curve == c) return loop[(i + 2) % 4].curve;
  return 0;
}

TEST(SurfMeshIntervals, HardIntervalPropagatesToOppositeCurves) {
  geom::Model m;
  int v = m.brick(10, 4, 2);
  ModelMesh mm;
  MeshSpecs specs;
  specs.volumes[v].size = 1.0;
  const int c1 = m.surface_curves(1)[0];
  specs.curves[c1].intervals = 3;
  specs.curves[c1].hard = true;
  // the opposite curves ask for other sizes (soft)
  for (int s : m.curve_surfaces(c1)) specs.curves[opposite(m, s, c1)].size = 0.5;
  mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_EQ(curve_intervals(mm, c1), 3);
  // every curve parallel to c1 has 3 intervals
  for (int s : m.curve_surfaces(c1)) EXPECT_EQ(curve_intervals(mm, opposite(m, s, c1)), 3);
  test::expect_closed_outward(m, mm, v);
}

TEST(SurfMeshIntervals, ConflictingHardIntervalsNameTheCurves) {
  geom::Model m;
  int v = m.brick(10, 4, 2);
  ModelMesh mm;
  MeshSpecs specs;
  const int c1 = m.surface_curves(1)[0];
  const int c2 = opposite(m, 1, c1);
  specs.curves[c1].intervals = 3;
  specs.curves[c1].hard = true;
  specs.curves[c2].intervals = 5;
  specs.curves[c2].hard = true;
  specs.surfaces[1].scheme = Scheme::Map;  // forced map: no fallback to pave
  try {
    mesh_volume_surfaces(m, mm, specs, {v});
    FAIL() << "expected a MeshError";
  } catch (const MeshError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("surface 1"), std::string::npos) << w;
    EXPECT_NE(w.find(std::to_string(c1) + " hard 3"), std::string::npos) << w;
    EXPECT_NE(w.find(std::to_string(c2) + " hard 5"), std::string::npos) << w;
  }
  EXPECT_TRUE(mm.surface_quads.empty());
}

TEST(SurfMeshIntervals, SolverKeepsEvenLoopsAndTargets) {
  IntervalProblem P;
  P.curves[1] = {1, 3.2, false};
  P.curves[2] = {2, 4.0, true};
  P.even_loops.push_back({7, 0, {1, 2}, 6});
  auto n = solve_intervals(P);
  EXPECT_EQ(n[2], 4);
  EXPECT_EQ((n[1] + n[2]) % 2, 0);
  EXPECT_EQ(n[1], 4);  // 3.2 -> nearest count that makes the loop even and >= 6
}

TEST(SurfMeshIntervals, VolumeParityIsEnforced) {
  // one mapped face a x b plus a paved loop: total must be even
  IntervalProblem P;
  P.curves[1] = {1, 3.0, false};
  P.curves[2] = {2, 3.0, true};
  P.curves[3] = {3, 6.0, true};
  P.even_loops.push_back({2, 0, {3}, 6});
  IntervalProblem::VolumeParity vp;
  vp.volume = 1;
  vp.mapped.push_back({1, {1}, {2}});
  vp.paved_loops.push_back({2, 0});
  P.parities.push_back(vp);
  auto n = solve_intervals(P);
  // 3 * n1 + 6/2 even -> n1 odd
  EXPECT_EQ((n[1] * n[2] + n[3] / 2) % 2, 0);
  EXPECT_EQ(n[1], 3);
}

TEST(SurfMeshIntervals, VolumeParityCountsTheAreaOfASubmappedFace) {
  // an L-shaped submapped face walked +i n1, +j n2, -i n3, +j n4, -i n5, -j n6 has n1 n2 + (n1 - n3) n4 quads;
  // with n2 = n3 = 1 fixed and n1 = n3 + n5 that is 1 + n5 (1 + n4), even only for n5 odd and n4 even. The
  // targets (n5 2, n4 3) give 9 quads; the parity row has to move one of them.
  IntervalProblem P;
  P.curves[1] = {1, 3.0, false};
  P.curves[2] = {2, 1.0, true};
  P.curves[3] = {3, 1.0, true};
  P.curves[4] = {4, 3.0, false};
  P.curves[5] = {5, 2.0, false};
  P.curves[6] = {6, 4.0, false};
  P.equalities.push_back({9, {1}, {3, 5}});
  P.equalities.push_back({9, {2, 4}, {6}});
  IntervalProblem::VolumeParity vp;
  vp.volume = 1;
  vp.submapped.push_back({9, {1, 2, 3, 4, 5, 6}, {0, 1, 2, 1, 2, 3}});
  P.parities.push_back(vp);
  auto n = solve_intervals(P);
  EXPECT_EQ(n[1], n[3] + n[5]);
  EXPECT_EQ(n[2] + n[4], n[6]);
  const int area = n[1] * n[2] + (n[1] - n[3]) * n[4];
  EXPECT_EQ(area % 2, 0) << "n5 " << n[5] << ", n4 " << n[4];
  EXPECT_TRUE(n[5] % 2 == 1 && n[4] % 2 == 0);
}

TEST(SurfMeshIntervals, SolverProvesItsOptimumQuicklyOnManyFractionalTargets) {
  // 60 curves with fractional targets in 30 mapped-style equalities and 10 even loops: the |n - t| cost through
  // its convex hull over the integers lets branch and bound close at once (the plain |n - t| split had an LP
  // bound of 0, and GLPK ran into its 5 s limit on a 21-face STEP part; the result was taken as infeasible)
  IntervalProblem P;
  for (int c = 1; c <= 60; ++c) P.curves[c] = {c, 2.3 + 0.37 * (c % 7), false};
  for (int k = 0; k < 30; ++k) P.equalities.push_back({100 + k, {2 * k + 1}, {2 * k + 2}});
  for (int k = 0; k < 10; ++k) P.even_loops.push_back({200 + k, 0, {6 * k + 1, 6 * k + 3, 6 * k + 5}, 6});
  IntervalWork w;
  auto n = solve_intervals(P, &w);
  EXPECT_EQ(w.programs, 1);
  EXPECT_EQ(w.stopped, 0);
  EXPECT_LT(w.nodes, 200) << "branch and bound should close at once (13 nodes)";
  for (int k = 0; k < 30; ++k) EXPECT_EQ(n[2 * k + 1], n[2 * k + 2]);
  for (int k = 0; k < 10; ++k) EXPECT_EQ((n[6 * k + 1] + n[6 * k + 3] + n[6 * k + 5]) % 2, 0);
  for (auto [c, k] : n) EXPECT_LE(std::abs(k - P.curves[c].target), 2.5) << "curve " << c;
}

// The paved pyramid of examples/shapes/pyramid_fill.jou (square base mapped n2 x n3, four paved triangles): the volume
// parity n2 n3 + the sum of the half loops must be even. With the base's side parities fixed as in the solution without
// parity, branch and bound searched its whole 0.5 s without a point (the LP relaxation does not see parity), and two of
// the three flips did the same: 1.5 s of CPU for an answer found in 1 ms. The trials now get kParityQuickSteps first
// and are retried under the best cost found, which their LP cannot beat. The limits count GLPK's search steps, so the
// trials stop at the same points in every run.
TEST(SurfMeshIntervals, ParityTrialsThatCannotBeatTheBestStopAtOnce) {
  IntervalProblem P;
  for (int c = 1; c <= 4; ++c) P.curves[c] = {c, 5.303300858899106, false};
  for (int c = 5; c <= 8; ++c) P.curves[c] = {c, 6.25, false};
  P.equalities.push_back({1, {2}, {4}});
  P.equalities.push_back({1, {3}, {1}});
  P.even_loops.push_back({2, 0, {1, 5, 6}, 6});
  P.even_loops.push_back({3, 0, {4, 7, 5}, 6});
  P.even_loops.push_back({4, 0, {3, 8, 7}, 6});
  P.even_loops.push_back({5, 0, {2, 6, 8}, 6});
  IntervalProblem::VolumeParity vp;
  vp.volume = 1;
  vp.mapped.push_back({1, {2}, {3}});
  for (int s = 2; s <= 5; ++s) vp.paved_loops.push_back({s, 0});
  P.parities.push_back(vp);
  IntervalWork w, again;
  auto n = solve_intervals(P, &w);
  // the first trial (the side parities of the solution without parity) is the one whose search finds nothing: its
  // limit stops it, at exactly that many steps (a limit of work, not of time); the flips find the answer, and the
  // first trial's retry under their cost ends at once
  ASSERT_GE(w.trials.size(), 3u);
  const auto& first = w.trials.front();
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.limit, kParityQuickSteps);
  EXPECT_EQ(first.steps, kParityQuickSteps);
  EXPECT_GT(first.nodes, 100);
  const auto& retry = w.trials.back();
  EXPECT_EQ(retry.limit, kParityFullSteps);
  EXPECT_FALSE(retry.stopped);
  EXPECT_FALSE(retry.found);
  EXPECT_LT(retry.steps, 1000) << "the retry could not beat the best and should end at once";
  long trial_steps = 0;
  for (const auto& t : w.trials) trial_steps += t.steps;
  EXPECT_LT(trial_steps, kParityQuickSteps + 2000) << "the parity trials ran to their limits";
  EXPECT_EQ(w.stopped, 1);
  // the same problem again: the same counts, and the same work to the step
  EXPECT_EQ(solve_intervals(P, &again), n);
  ASSERT_EQ(again.trials.size(), w.trials.size());
  for (std::size_t i = 0; i < w.trials.size(); ++i) {
    EXPECT_EQ(again.trials[i].steps, w.trials[i].steps) << "trial " << i;
    EXPECT_EQ(again.trials[i].nodes, w.trials[i].nodes) << "trial " << i;
    EXPECT_EQ(again.trials[i].found, w.trials[i].found) << "trial " << i;
  }
  EXPECT_EQ(again.steps, w.steps);
  EXPECT_EQ(n[2], n[4]);
  EXPECT_EQ(n[3], n[1]);
  int half = 0;
  for (const auto& e : P.even_loops) {
    int sum = 0;
    for (int c : e.curves) sum += n[c];
    EXPECT_EQ(sum % 2, 0) << "surface " << e.surface;
    EXPECT_GE(sum, 6);
    half += sum / 2;
  }
  EXPECT_EQ((n[2] * n[3] + half) % 2, 0) << "odd quad count on the volume";
  for (auto [c, k] : n) EXPECT_LE(std::abs(k - P.curves[c].target), 2.0) << "curve " << c;
}

// The long sides of a filleted L bracket's face (bench/cad/parts/bracket_fillets.jou at factor 2): mapped, the outer
// side (leg 15.5, fillet 3.5, leg 15.5 intervals asked) must match the inner one (12, 2.1, 12). With the cost
// |n - t| / t alone every way of taking the 8 surplus intervals off the outer legs costs the same and GLPK took them
// all off one leg (15 + 3 + 8): against 12 inside, that leg's mapped quads skewed to min SJ 0.2. The spreading pass
// after the program moves them: the two outer legs differ by at most one interval.
TEST(SurfMeshIntervals, SurplusOfAMappedSideIsSpreadOverItsCurves) {
  IntervalProblem P;
  P.curves[1] = {1, 15.5, false};
  P.curves[2] = {2, 3.5, false};
  P.curves[3] = {3, 15.5, false};
  P.curves[4] = {4, 12.0, false};
  P.curves[5] = {5, 2.1, false};
  P.curves[6] = {6, 12.0, false};
  P.curves[7] = {7, 4.0, false};
  P.curves[8] = {8, 4.0, false};
  P.equalities.push_back({1, {1, 2, 3}, {4, 5, 6}});
  P.equalities.push_back({1, {7}, {8}});
  auto n = solve_intervals(P);
  EXPECT_EQ(n[1] + n[2] + n[3], n[4] + n[5] + n[6]);
  EXPECT_LE(std::abs(n[1] - n[3]), 1) << n[1] << " + " << n[2] << " + " << n[3];
  EXPECT_LE(std::abs(n[4] - n[6]), 1) << n[4] << " + " << n[5] << " + " << n[6];
  EXPECT_EQ(n[7], 4);
}

}  // namespace
}  // namespace hexloom::surfmesh

namespace hexloom::surfmesh {
namespace {

/// The top face of a brick with a through hole: a paved face with two loops.
struct HoledTop {
  geom::Model m;
  int face = 0;
  std::vector<int> outer, hole;
  HoledTop() {
    int b = m.brick(10, 10, 4);
    int c = m.cylinder(6, 2);
    int v = m.subtract({c}, {b}).front();
    for (int s : m.volume_surfaces(v))
      if (m.surface_loops(s).size() == 2 && m.surface_kind(s) == geom::SurfaceKind::Plane) face = s;
    auto loops = m.surface_loops(face);
    for (const auto& cu : loops[0]) outer.push_back(cu.curve);
    for (const auto& cu : loops[1]) hole.push_back(cu.curve);
    if (outer.size() < hole.size()) std::swap(outer, hole);
  }
};

int loop_sum(const ModelMesh& mm, const std::vector<int>& cs) {
  int n = 0;
  for (int c : cs) n += curve_intervals(mm, c);
  return n;
}

TEST(SurfMeshIntervals, OddSoftLoopOnAPavedFaceIsMadeEven) {
  HoledTop h;
  ASSERT_NE(h.face, 0);
  ASSERT_EQ(h.outer.size(), 4u);
  ASSERT_EQ(h.hole.size(), 1u);
  ModelMesh mm;
  MeshSpecs specs;
  const int soft[4] = {3, 3, 3, 4};  // 13: odd
  for (int k = 0; k < 4; ++k) specs.curves[h.outer[k]].intervals = soft[k];  // soft (hard = false)
  specs.curves[h.hole[0]].intervals = 9;                                       // odd
  auto reports = mesh_surfaces(h.m, mm, specs, {h.face});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].scheme_used, Scheme::Pave);
  EXPECT_EQ(loop_sum(mm, h.outer) % 2, 0);
  EXPECT_EQ(loop_sum(mm, h.hole) % 2, 0);
  // matching stays close: one curve of the outer loop moves by one, the circle by one
  int moved = 0;
  for (int k = 0; k < 4; ++k) {
    int d = std::abs(curve_intervals(mm, h.outer[k]) - soft[k]);
    EXPECT_LE(d, 1);
    moved += d;
  }
  EXPECT_EQ(moved, 1);
  EXPECT_EQ(std::abs(curve_intervals(mm, h.hole[0]) - 9), 1);
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads({{h.face, false}}, l2g);
  EXPECT_TRUE(check_valid(qm, false).empty());
}

TEST(SurfMeshIntervals, HardOddLoopOnAPavedFaceNamesTheSurfaceAndCurves) {
  HoledTop h;
  ASSERT_EQ(h.outer.size(), 4u);
  ModelMesh mm;
  MeshSpecs specs;
  const int hard[4] = {3, 3, 3, 4};
  for (int k = 0; k < 4; ++k) {
    specs.curves[h.outer[k]].intervals = hard[k];
    specs.curves[h.outer[k]].hard = true;
  }
  try {
    mesh_surfaces(h.m, mm, specs, {h.face});
    FAIL() << "expected an IntervalMatchingError";
  } catch (const IntervalMatchingError& e) {
    std::string w = e.what();
    EXPECT_EQ(e.surface, h.face);
    EXPECT_NE(w.find("surface " + std::to_string(h.face)), std::string::npos) << w;
    for (int k = 0; k < 4; ++k)
      EXPECT_NE(w.find(std::to_string(h.outer[k]) + " hard " + std::to_string(hard[k])), std::string::npos) << w;
  }
  EXPECT_TRUE(mm.surface_quads.empty());
  EXPECT_TRUE(mm.curve_nodes.empty());
}

TEST(SurfMeshIntervals, SizeAutoFactorSetsTheSizeOfSurfacesAndVolumes) {
  geom::Model m;
  int v = m.brick(10, 4, 2);
  const int c10 = [&] {
    for (int c : m.volume_curves(v))
      if (std::abs(m.curve_length(c) - 10) < 1e-9) return c;
    return 0;
  }();
  ASSERT_NE(c10, 0);
  std::map<double, int> n10;
  for (double f : {1.0, 5.0, 10.0}) {
    ModelMesh mm;
    MeshSpecs specs;
    specs.volumes[v].auto_factor = f;
    mesh_volume_surfaces(m, mm, specs, {v});
    n10[f] = curve_intervals(mm, c10);
    EXPECT_NEAR(n10[f], 10 / auto_size(m, f), 1.0) << "factor " << f;
    test::expect_closed_outward(m, mm, v);
  }
  EXPECT_GT(n10[1.0], n10[5.0]);
  EXPECT_GT(n10[5.0], n10[10.0]);
  // unset: the default factor 5
  ModelMesh mm;
  mesh_volume_surfaces(m, mm, {}, {v});
  EXPECT_EQ(curve_intervals(mm, c10), n10[5.0]);
  // on a surface: its curves inherit it, the other curves keep the default
  ModelMesh ms;
  MeshSpecs specs;
  specs.surfaces[m.curve_surfaces(c10)[0]].auto_factor = 1.0;
  mesh_surfaces(m, ms, specs, {m.curve_surfaces(c10)[0]});
  EXPECT_NEAR(curve_intervals(ms, c10), 10 / auto_size(m, 1.0), 1.0);
}

}  // namespace
}  // namespace hexloom::surfmesh

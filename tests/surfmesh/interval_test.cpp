#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexloom::surfmesh

// Step 1 of whisker weaving: loops, sheets, chords and sheetchords of closed quad meshes built in code.
#include <gtest/gtest.h>

#include "hexloom/weave/corner_marks.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/stc.hpp"

using namespace hexloom;
using namespace hexloom::weave;

namespace {
struct Dims { int a, b, c; };
class BrickStc : public ::testing::TestWithParam<Dims> {};
}  // namespace

TEST_P(BrickStc, HasOneSheetPerLayerAndOneChordPerQuad) {
  auto [a, b, c] = GetParam();
  QuadMesh m = brick_surface(a, b, c);
  ASSERT_TRUE(check_valid(m, true).empty());
  Stc stc = initial_stc(m);
  EXPECT_EQ(stc.loops.size(), static_cast<std::size_t>(a + b + c));
  EXPECT_EQ(stc.sheets.size(), static_cast<std::size_t>(a + b + c));
  EXPECT_EQ(stc.chords.size(), m.num_quads());
  EXPECT_EQ(stc.chords.size(), static_cast<std::size_t>(2 * (a * b + b * c + c * a)));
  EXPECT_EQ(stc.sheetchords.size(), 2 * m.num_quads());
  EXPECT_EQ(stc.whiskers.size(), m.num_quads());
  EXPECT_EQ(stc.num_self_intersecting_sheets(), 0u);
  // loop lengths: a sheet crossed by x-edges goes around the y-z section: 2(b+c) quads; there are a of them
  std::vector<int> lens;
  for (const Loop& l : stc.loops) {
    lens.push_back(static_cast<int>(l.steps.size()));
    EXPECT_EQ(l.self_intersections, 0u);
  }
  std::sort(lens.begin(), lens.end());
  std::vector<int> want;
  for (int i = 0; i < a; ++i) want.push_back(2 * (b + c));
  for (int i = 0; i < b; ++i) want.push_back(2 * (a + c));
  for (int i = 0; i < c; ++i) want.push_back(2 * (a + b));
  std::sort(want.begin(), want.end());
  EXPECT_EQ(lens, want);
  // every quad is crossed by two different loops, and each sheetchord's other sheet is its chord's other sheet
  for (QuadId q : id_range<QuadId>(m.num_quads())) EXPECT_NE(stc.loop_of[q.idx()][0], stc.loop_of[q.idx()][1]);
  for (const SheetChord& sc : stc.sheetchords) {
    const Chord& ch = stc.chords[sc.chord.idx()];
    EXPECT_TRUE((ch.sheets[0] == sc.sheet && ch.sheets[1] == sc.other) ||
                (ch.sheets[1] == sc.sheet && ch.sheets[0] == sc.other));
  }
  // 2-cells of the surface: one per edge, two whiskers each, on the sheet crossing the edge
  EXPECT_EQ(stc.cells.size(), m.num_edges());
  for (const Cell2& cell : stc.cells) EXPECT_EQ(cell.edges.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Bricks, BrickStc,
                         ::testing::Values(Dims{1, 1, 1}, Dims{2, 2, 2}, Dims{3, 5, 7}, Dims{1, 4, 2}));

TEST(CornerMarks, BoxEdgesAreCornersFaceInteriorsAreNot) {
  QuadMesh m = brick_surface(2, 3, 4);
  auto ang = dihedral_angles(m);
  auto marks = corner_marks(m, 150.0);
  std::size_t corners = 0, flat = 0;
  for (QuadId q : id_range<QuadId>(m.num_quads()))
    for (int k = 0; k < 4; ++k) {
      double x = ang[q.idx()][k];
      EXPECT_TRUE(std::abs(x - 90.0) < 1e-9 || std::abs(x - 180.0) < 1e-9) << x;
      (marks[q.idx()][k] ? corners : flat)++;
    }
  // box edges: 4(a+b+c) edges, each seen from two quads
  EXPECT_EQ(corners, static_cast<std::size_t>(2 * 4 * (2 + 3 + 4)));
}

TEST(CornerMarks, ReflexEdgeOfLBlockIsNotACorner) {
  QuadMesh m = l_block_surface(2, 2);
  auto ang = dihedral_angles(m);
  std::size_t reflex = 0;
  for (auto& a : ang)
    for (double x : a) reflex += std::abs(x - 270.0) < 1e-9 ? 1 : 0;
  EXPECT_EQ(reflex, 2u * 2u);  // the reflex edge has m = 2 segments, each seen from two quads
}

TEST(CornerMarks, InvariantUnderRotation) {
  QuadMesh m = cylinder_surface(2, 3);
  QuadMesh r = rotated(m, {0.3, -0.5, 0.8}, 37.0, {1.5, -2, 3});
  auto a = corner_marks(m, 150.0), b = corner_marks(r, 150.0);
  EXPECT_EQ(a, b);
}

TEST(Loops, SelfIntersectionParityMatchesQuadParity) {
  // Mitchell 1996 / seed paper section 4: on a ball, an all-hex mesh needs an even number of quads, and equivalently
  // an even number of self-intersection quads, so the two parities agree on every closed quad mesh of a sphere.
  for (const QuadMesh& m : {irregular_cube_surface(4), irregular_cube_surface(6), cylinder_surface(2, 3),
                            cylinder_surface(3, 2), l_block_surface(2, 3), t_block_surface(1, 2)}) {
    ASSERT_TRUE(check_valid(m, true).empty());
    Stc stc = initial_stc(m);
    std::size_t self = 0;
    for (const Loop& l : stc.loops) self += l.self_intersections;
    EXPECT_EQ(self % 2, m.num_quads() % 2);
    for (QuadId q : id_range<QuadId>(m.num_quads())) {
      if (stc.loop_of[q.idx()][0] != stc.loop_of[q.idx()][1]) continue;
      const Loop& l = stc.loops[stc.loop_of[q.idx()][0].idx()];
      int visits = 0;
      for (const LoopStep& s : l.steps) visits += s.quad == q ? 1 : 0;
      EXPECT_EQ(visits, 2);
    }
  }
}

TEST(Loops, IrregularCubeHasSelfIntersectingLoops) {
  QuadMesh m = irregular_cube_surface(4);
  Stc stc = initial_stc(m);
  std::size_t self = 0, quads_in_loops = 0;
  for (const Loop& l : stc.loops) {
    self += l.self_intersections;
    quads_in_loops += l.steps.size();
  }
  EXPECT_EQ(quads_in_loops, 2 * m.num_quads());
  EXPECT_GT(self, 0u);
  EXPECT_GT(stc.num_self_intersecting_sheets(), 0u);
  EXPECT_GT(stc.num_self_intersecting_chords(), 0u);
}

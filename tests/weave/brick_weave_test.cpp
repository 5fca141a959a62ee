// Steps 2-4 of whisker weaving on mapped bricks: exactly abc hexes, structured topology, a+b+c sheets.
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <set>

#include "hexloom/core/parallel.hpp"

#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"
#include "mesh_checks.hpp"

using namespace hexloom;
using namespace hexloom::weave;

namespace {
struct Dims { int a, b, c; };
class BrickWeave : public ::testing::TestWithParam<Dims> {};
}  // namespace

TEST_P(BrickWeave, WeavesTheStructuredGrid) {
  auto [a, b, c] = GetParam();
  QuadMesh m = brick_surface(a, b, c);
  WeaveResult r = hexloom::weave::weave(m);
  ASSERT_TRUE(r.complete) << r.report;
  const std::size_t abc = static_cast<std::size_t>(a) * b * c;
  EXPECT_EQ(r.stats.hexes, abc);
  EXPECT_EQ(r.hexes.num_hexes(), abc);
  EXPECT_EQ(r.hexes.num_nodes(), static_cast<std::size_t>(a + 1) * (b + 1) * (c + 1));
  for (NodeId n : id_range<NodeId>(m.num_nodes())) EXPECT_EQ(r.hexes.position(n), m.position(n));
  auto nv = node_valences(r.hexes, m.num_nodes());
  EXPECT_EQ(nv.interior_nodes, static_cast<std::size_t>(a - 1) * (b - 1) * (c - 1));
  EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
  EXPECT_EQ(r.stats.sheets, static_cast<std::size_t>(a + b + c));
  EXPECT_EQ(r.stats.chords, static_cast<std::size_t>(a * b + b * c + c * a));
  EXPECT_EQ(r.stats.seams, static_cast<std::size_t>(a * b + b * c + c * a));  // one join per chord
  EXPECT_EQ(r.stats.blind_chords, 0u);
  EXPECT_EQ(r.stats.merged_sheets, 0u);
  EXPECT_EQ(r.stats.self_intersecting_sheets, 0u);
  EXPECT_EQ(r.stats.self_intersecting_chords, 0u);
  EXPECT_EQ(r.stats.knives, 0u);
  EXPECT_EQ(r.stats.blind_chord_hexes, 0u);
  // the final STC: every triple of sheets (one per family) crosses exactly once
  EXPECT_EQ(r.stc.sheets.size(), static_cast<std::size_t>(a + b + c));
  EXPECT_EQ(r.stc.chords.size(), r.stats.chords);
  EXPECT_EQ(r.stc.num_blind_chords(), 0u);
  EXPECT_EQ(r.stc.num_merged_sheets(), 0u);
  std::set<std::array<std::uint32_t, 3>> triples;
  for (const StcVertex& v : r.stc.vertices) {
    std::array<std::uint32_t, 3> t{v.sheets[0].v, v.sheets[1].v, v.sheets[2].v};
    std::sort(t.begin(), t.end());
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2]);
    triples.insert(t);
  }
  EXPECT_EQ(triples.size(), abc);
  for (const Chord& ch : r.stc.chords) {
    EXPECT_FALSE(ch.blind);
    EXPECT_EQ(ch.edges.size(), ch.vertices.size() + 1);
  }
  std::string text = to_string(r.stats);
  EXPECT_NE(text.find("hexes " + std::to_string(abc) + "\n"), std::string::npos);
  EXPECT_NE(text.find("sheets " + std::to_string(a + b + c) + "\n"), std::string::npos);
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_TRUE(check_valid(r.hexes, &m).empty());
}

INSTANTIATE_TEST_SUITE_P(Bricks, BrickWeave,
                         ::testing::Values(Dims{1, 1, 1}, Dims{2, 2, 2}, Dims{3, 5, 7}, Dims{1, 1, 5}, Dims{4, 1, 3},
                                           Dims{20, 20, 20}));

TEST(BrickWeave, CheckedInvariantsHoldAfterEveryMove) {
  QuadMesh m = brick_surface(3, 2, 4);
  WeaveOptions o;
  o.check_invariants = true;
  WeaveResult r = hexloom::weave::weave(m, o);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 24u);
  EXPECT_TRUE(check_valid(r.hexes, &m).empty());
}

TEST(BrickWeave, SameConnectivityAfterRotating37DegreesAboutAnArbitraryAxis) {
  for (const QuadMesh& m : {brick_surface(3, 5, 7), l_block_surface(2, 3), t_block_surface(2, 2),
                            prism_surface(5, 3), cylinder_surface(3, 4), irregular_cube_surface(4),
                            pillowed_patch_cube_surface(6, 2)}) {
    QuadMesh rot = rotated(m, {0.267, -0.534, 0.802}, 37.0, {10.0, -3.0, 7.5});
    WeaveResult a = hexloom::weave::weave(m), b = hexloom::weave::weave(rot);
    EXPECT_EQ(a.complete, b.complete);
    EXPECT_EQ(a.stats.hexes, b.stats.hexes);
    EXPECT_EQ(connectivity_signature(a.hexes), connectivity_signature(b.hexes));
    if (a.complete) {
      EXPECT_TRUE(check_valid(a.hexes, &m).empty());
      EXPECT_TRUE(check_valid(b.hexes, &rot).empty());
    }
  }
}

TEST(BrickWeave, FirstPositionsAreTheSameForOneAndTwoThreads) {
  // the first positions' Laplacian sweeps run in parallel blocks of 8192 nodes: 27,342 nodes are four blocks; the
  // rotated brick's coordinates are not integers, so the sweeps do not stop at a fixed point after the first
  QuadMesh m = rotated(brick_surface(30, 20, 41, 0.1), {0.267, -0.534, 0.802}, 37.0, {10.0, -3.0, 7.5});
  parallel::set_threads(1);
  WeaveResult one = hexloom::weave::weave(m);
  parallel::set_threads(2);
  std::optional<parallel::ThreadCensus> census(std::in_place);
  WeaveResult two = hexloom::weave::weave(m);
  const int used = census->threads();
  census.reset();
  parallel::set_threads(0);
  // at least 2: over many loops another worker may take the arena's second slot on a machine with more cores
  EXPECT_GE(used, 2) << "the 2-thread weave ran its blocks on one thread: the comparison would prove nothing";
  ASSERT_TRUE(one.complete && two.complete);
  ASSERT_EQ(one.hexes.num_nodes(), 31u * 21 * 42);
  ASSERT_EQ(one.hexes.num_nodes(), two.hexes.num_nodes());
  std::size_t differ = 0;
  for (NodeId n : id_range<NodeId>(one.hexes.num_nodes()))
    differ += std::memcmp(&one.hexes.position(n), &two.hexes.position(n), sizeof(Vec3)) != 0;
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(one.hexes.hexes().raw(), two.hexes.hexes().raw());
  EXPECT_TRUE(check_valid(one.hexes, &m).empty());
}

// Knives formed by the weave (WeaveOptions::form_knives) resolved by primal's collapse (resolve_knives): the
// seed's "a wedge can be easily removed by pulling it out, closing a mesh face on the surface".
#include <gtest/gtest.h>

#include "hexloom/core/log.hpp"
#include "hexloom/primal/knife.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"

using namespace hexloom;

namespace {
using Edge = std::pair<Vec3, Vec3>;
struct Resolved {
  weave::WeaveResult woven;
  HexMesh mesh;
  primal::KnifeReport report;
  std::vector<primal::DegenerateHex> left;
};
/// The 2x2x2 brick surface with quad pairs re-split (weave::resplit_quad_pair), woven with knife formation,
/// then its knives resolved by collapse.
Resolved weave_and_resolve(const std::vector<Edge>& resplits) {
  QuadMesh s = weave::brick_surface(2, 2, 2);
  for (const auto& [a, b] : resplits) s = weave::resplit_quad_pair(s, a, b);
  weave::WeaveOptions o;
  o.form_knives = true;
  log::set_level(log::Level::Error);
  Resolved r;
  r.woven = weave::weave(s, o);
  log::set_level(log::Level::Info);
  r.mesh = r.woven.hexes;
  std::vector<std::array<NodeId, 8>> raw(r.woven.knives.begin(), r.woven.knives.end());
  r.left = primal::add_elements(r.mesh, raw);
  r.report = primal::resolve_knives(r.mesh, r.left);
  return r;
}
}  // namespace

TEST(WovenKnives, TheKnifeOfAnOddSurfaceIsPulledOutThroughTheSurface) {
  // 25 quads: no hex mesh has this boundary. The weave closes with one knife; collapsing its base chord
  // closes one surface quad (the re-split is undone) and leaves the 2x2x2 brick's 8 hexes.
  Resolved r = weave_and_resolve({Edge{{1, 1, 2}, {1, 0, 2}}});
  ASSERT_TRUE(r.woven.complete) << r.woven.report;
  ASSERT_EQ(r.woven.stats.knives, 1u);
  EXPECT_EQ(r.report.knives, 1u) << r.report.to_string();
  EXPECT_EQ(r.report.collapsed, 1u);
  EXPECT_EQ(r.report.unresolved, 0u);
  EXPECT_EQ(r.report.removed_boundary_quads, 1u);
  EXPECT_TRUE(r.left.empty());
  EXPECT_EQ(r.mesh.num_hexes(), 8u);
  EXPECT_EQ(r.mesh.boundary_faces().size(), 24u);
  EXPECT_TRUE(check_valid(r.mesh).empty());
  primal::smooth_shape(r.mesh);
  EXPECT_GT(primal::hex_quality(r.mesh, quality::Metric::ScaledJacobian).min, 0.3);
  EXPECT_TRUE(check_valid(r.mesh).empty());
}

TEST(WovenKnives, AKnifePairOfAnEvenSurfaceIsResolvedToAValidAllHexMesh) {
  // 26 quads with two self-crossings: the weave stalls without knives and closes with 9 hexes and two knives.
  // Both are collapsed to the surface (their base chords end there, not at each other): a valid all-hex mesh
  // whose surface has lost the two re-split quads. Cancelling the pair inside (keeping the surface) would need
  // their base chords to meet, which they do not here.
  Resolved r = weave_and_resolve({Edge{{1, 1, 2}, {1, 0, 2}}, Edge{{0, 1, 1}, {0, 1, 0}}});
  ASSERT_TRUE(r.woven.complete) << r.woven.report;
  ASSERT_EQ(r.woven.stats.knives, 2u);
  EXPECT_EQ(r.report.collapsed + r.report.cancelled, 2u) << r.report.to_string();
  EXPECT_EQ(r.report.unresolved, 0u);
  EXPECT_EQ(r.report.removed_boundary_quads, r.report.collapsed);  // one surface quad closed per collapse
  EXPECT_TRUE(r.left.empty());
  EXPECT_EQ(r.mesh.boundary_faces().size(), 26u - r.report.removed_boundary_quads);
  EXPECT_TRUE(check_valid(r.mesh).empty());
  primal::smooth_shape(r.mesh);
  EXPECT_GT(primal::hex_quality(r.mesh, quality::Metric::ScaledJacobian).min, 0.3);
  EXPECT_TRUE(check_valid(r.mesh).empty());
}

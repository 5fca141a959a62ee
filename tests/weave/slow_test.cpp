// Large weaves (label slow).
#include <gtest/gtest.h>

#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"

using namespace hexloom;
using namespace hexloom::weave;

TEST(BrickWeaveSlow, FiftyCubedIsStructured) {
  QuadMesh m = brick_surface(50, 50, 50);
  WeaveOptions o;
  o.build_stc = false;
  WeaveResult r = hexloom::weave::weave(m, o);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 125000u);
  auto nv = node_valences(r.hexes, m.num_nodes());
  EXPECT_EQ(nv.regular_interior_nodes, 49u * 49u * 49u);
  EXPECT_TRUE(check_valid(r.hexes, &m).empty());
}

// Paver tests on synthetic planar domains (a disk, a plate with 3 holes) laid in the plane of a brick
// face, so they do not depend on curved geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "detail/paver.hpp"
#include "loop_fixtures.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace hexloom::surfmesh {
namespace {

using detail::BoundaryLoop;
using detail::SurfaceDomain;
using detail::Vec2;

using test::circle_loop;
using test::square_loop;

struct Stats {
  double min_sj = 1e9, mean_sj = 0;
  std::size_t quads = 0;
};

Stats pave_and_check(const SurfaceDomain& dom, ModelMesh& mm, const std::vector<BoundaryLoop>& loops, int surface) {
  auto quads = detail::pave_loops(dom, mm, loops, 1.0);
  mm.surface_quads[surface] = quads;
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads({{surface, false}}, l2g);
  auto problems = check_valid(qm, false);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  // boundary edges of the quad mesh are exactly the loop edges
  std::size_t boundary_edges = 0, loop_edges = 0;
  for (std::size_t e = 0; e < qm.num_edges(); ++e)
    if (qm.edge_quads(EdgeId(e)).size() == 1) ++boundary_edges;
  for (const auto& L : loops) loop_edges += L.nodes.size();
  EXPECT_EQ(boundary_edges, loop_edges);
  Stats st;
  st.quads = quads.size();
  Vec3 n = dom.normal({});
  for (const Quad& q : quads) {
    std::array<Vec3, 4> p{mm.position(q[0]), mm.position(q[1]), mm.position(q[2]), mm.position(q[3])};
    double sj = quad_scaled_jacobian_about(p, n);
    st.min_sj = std::min(st.min_sj, sj);
    st.mean_sj += sj;
  }
  st.mean_sj /= std::max<std::size_t>(1, st.quads);
  return st;
}

TEST(SurfMeshPave, DiskIsAllQuadWithGoodQuality) {
  geom::Model m;
  m.brick(100, 100, 1);
  SurfaceDomain dom(m, 1);
  ModelMesh mm;
  auto st = pave_and_check(dom, mm, {circle_loop(dom, mm, {0, 0}, 10, 64, false)}, 1);
  EXPECT_GT(st.quads, 100u);
  EXPECT_GE(st.min_sj, 0.3);
  EXPECT_GE(st.mean_sj, 0.8);
  std::cout << "disk: " << st.quads << " quads, min SJ " << st.min_sj << ", mean " << st.mean_sj << "\n";
}

TEST(SurfMeshPave, PlateWithThreeHolesIsAllQuadWithGoodQuality) {
  geom::Model m;
  m.brick(100, 100, 1);
  SurfaceDomain dom(m, 1);
  ModelMesh mm;
  std::vector<BoundaryLoop> loops{square_loop(dom, mm, 10, 20), circle_loop(dom, mm, {-4, -4}, 2, 24, true),
                                  circle_loop(dom, mm, {4, -3}, 1.5, 18, true), circle_loop(dom, mm, {0, 5}, 2.5, 30, true)};
  auto st = pave_and_check(dom, mm, loops, 1);
  EXPECT_GE(st.min_sj, 0.3);
  EXPECT_GE(st.mean_sj, 0.8);
  std::cout << "plate: " << st.quads << " quads, min SJ " << st.min_sj << ", mean " << st.mean_sj << "\n";
}

TEST(SurfMeshPave, OddLoopIsRejected) {
  geom::Model m;
  m.brick(100, 100, 1);
  SurfaceDomain dom(m, 1);
  ModelMesh mm;
  EXPECT_THROW(detail::pave_loops(dom, mm, {circle_loop(dom, mm, {0, 0}, 10, 63, false)}, 1.0), MeshError);
}

}  // namespace
}  // namespace hexloom::surfmesh

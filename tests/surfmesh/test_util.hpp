#pragma once
// Shared checks for the surfmesh tests.
#include <gtest/gtest.h>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"

namespace hexloom::surfmesh::test {

/// Signed volume enclosed by a closed quad mesh (each quad split in two triangles).
inline double enclosed_volume(const QuadMesh& qm) {
  double v = 0;
  for (const Quad& q : qm.quads()) {
    const Vec3 &a = qm.position(q[0]), &b = qm.position(q[1]), &c = qm.position(q[2]), &d = qm.position(q[3]);
    v += dot(a, cross(b, c)) / 6.0 + dot(a, cross(c, d)) / 6.0;
  }
  return v;
}

/// The closed surface mesh of a volume: valid, closed, outward, even.
inline void expect_closed_outward(const geom::Model& m, const ModelMesh& mm, int volume) {
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  auto problems = check_valid(qm, true);
  EXPECT_TRUE(problems.empty()) << "volume " << volume << ": " << (problems.empty() ? "" : problems.front());
  EXPECT_TRUE(qm.is_closed());
  EXPECT_EQ(qm.num_quads() % 2, 0u) << "odd quad count on volume " << volume;
  double vol = enclosed_volume(qm);
  EXPECT_GT(vol, 0) << "surface mesh of volume " << volume << " is not outward";
  EXPECT_NEAR(vol, m.volume_measure(volume), 0.05 * m.volume_measure(volume));
}

/// Every node of the closed surface mesh of a volume lies on the geometry entity that owns it (vertex,
/// curve or surface) within `tol`. @return the largest distance found.
inline double max_node_distance_to_owner(const geom::Model& m, const ModelMesh& mm, int volume) {
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  double worst = 0;
  for (NodeId g : l2g) {
    const GeomRef o = mm.node_owner(g);
    const Vec3 p = mm.position(g);
    double d = 1e300;
    switch (o.dim) {
      case 0: d = distance(p, m.vertex_position(o.id)); break;
      case 1: d = m.project_to_curve(o.id, p).distance; break;
      case 2: d = m.project_to_surface(o.id, p).distance; break;
      default: break;
    }
    EXPECT_LT(d, 1e299) << "node " << g.v << " of volume " << volume << " has no geometry owner";
    worst = std::max(worst, d);
  }
  return worst;
}

/// The Done-when check on a volume: even quad count, watertight (every edge in exactly two
/// quads, valid, outward) and every node on its geometry within 1e-6 of the model size.
inline void expect_done_when(const geom::Model& m, const ModelMesh& mm, int volume) {
  expect_closed_outward(m, mm, volume);
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  for (std::size_t e = 0; e < qm.num_edges(); ++e)
    ASSERT_EQ(qm.edge_quads(EdgeId(e)).size(), 2u) << "volume " << volume << ": edge " << e << " not shared by two quads";
  EXPECT_LT(max_node_distance_to_owner(m, mm, volume), 1e-6 * m.model_bbox().diagonal()) << "volume " << volume;
}

}  // namespace hexloom::surfmesh::test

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

}  // namespace hexloom::surfmesh::test

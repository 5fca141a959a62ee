#pragma once
// Boundary loops built in code for the paving tests (nodes on curve 1 of a synthetic domain).
#include <cmath>
#include <numbers>

#include "detail/boundary.hpp"
#include "detail/surface_domain.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::surfmesh::test {

/// A polygonal loop of n nodes on a circle (counter-clockwise, or clockwise for holes).
inline detail::BoundaryLoop circle_loop(const detail::SurfaceDomain& dom, ModelMesh& mm, detail::Vec2 c, double r,
                                        int n, bool hole) {
  detail::BoundaryLoop L;
  for (int k = 0; k < n; ++k) {
    double a = 2 * std::numbers::pi * k / n * (hole ? -1 : 1);
    detail::Vec2 p{c.x + r * std::cos(a), c.y + r * std::sin(a)};
    L.uv.push_back(p);
    L.nodes.push_back(mm.add_node(dom.to3d(p), GeomRef::curve(1)));
    L.vertex.push_back(0);
    L.use.push_back(0);
  }
  return L;
}

/// A square loop of side 2*half centred at the origin, per_side nodes on each side (counter-clockwise).
inline detail::BoundaryLoop square_loop(const detail::SurfaceDomain& dom, ModelMesh& mm, double half, int per_side) {
  detail::BoundaryLoop L;
  detail::Vec2 corners[4] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < per_side; ++k) {
      detail::Vec2 p = corners[s] + (corners[(s + 1) % 4] - corners[s]) * (static_cast<double>(k) / per_side);
      L.uv.push_back(p);
      L.nodes.push_back(mm.add_node(dom.to3d(p), GeomRef::curve(1)));
      L.vertex.push_back(0);
      L.use.push_back(0);
    }
  return L;
}

}  // namespace hexloom::surfmesh::test

/// Cubed sphere (C. Ronchi, R. Iacono, P. S. Paolucci, "The cubed sphere", J. Comput. Phys. 124, 1996):
/// equiangular grids on the 6 faces of a cube projected radially onto the sphere.
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "detail/structured.hpp"

namespace hexloom::surfmesh::detail {

std::vector<Quad> cubed_sphere(const SurfaceDomain& dom, ModelMesh& mesh, int n) {
  n = std::max(n, 1);
  return cubed_sphere(dom, mesh, {n, n, n});
}

std::vector<Quad> cubed_sphere(const SurfaceDomain& dom, ModelMesh& mesh, std::array<int, 3> na) {
  for (int& k : na) k = std::max(k, 1);
  const Vec3 c = dom.sphere_center();
  const double R = dom.sphere_radius();
  const bool ovoid = dom.closed_ovoid();
  const Vec3 axes = dom.ovoid_axes();
  std::map<std::array<int, 3>, NodeId> nodes;  // integer box coordinates in [0, na[0]] x [0, na[1]] x [0, na[2]]
  auto node = [&](std::array<int, 3> k) {
    auto it = nodes.find(k);
    if (it != nodes.end()) return it->second;
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::tan(std::numbers::pi / 4 * (2.0 * k[a] / na[a] - 1.0));
    Vec3 at = c + normalized(p) * R;
    if (ovoid) {
      // on the ellipsoid of the face's box (exact for an ellipsoid along the axes), then onto the face
      const Vec3 d = normalized(p);
      at = dom.project(c + Vec3{d.x * axes.x, d.y * axes.y, d.z * axes.z});
    }
    NodeId id = mesh.add_node(at, GeomRef::surface(dom.surface()));
    nodes[k] = id;
    return id;
  };
  std::vector<Quad> quads;
  quads.reserve(2 * (na[0] * na[1] + na[1] * na[2] + na[2] * na[0]));
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= 1; ++side) {
      const int b = (axis + 1) % 3, d = (axis + 2) % 3;
      for (int i = 0; i < na[b]; ++i)
        for (int j = 0; j < na[d]; ++j) {
          auto at = [&](int ii, int jj) {
            std::array<int, 3> k{};
            k[axis] = side * na[axis];
            k[b] = ii;
            k[d] = jj;
            return node(k);
          };
          Quad q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          // orient along the surface normal: away from the centre times the sense
          Vec3 p0 = mesh.position(q[0]), p1 = mesh.position(q[1]), p3 = mesh.position(q[3]);
          Vec3 ctr = (p0 + mesh.position(q[2])) * 0.5;
          // away from the centre (an ovoid is star-shaped about its box centre; its normal is undefined at its poles)
          Vec3 nrm = normalized(ctr - c) * static_cast<double>(dom.sphere_sense());
          if (dot(cross(p1 - p0, p3 - p0), nrm) < 0) std::swap(q[1], q[3]);
          quads.push_back(q);
        }
    }
  return quads;
}

}  // namespace hexloom::surfmesh::detail

#pragma once
// Connectivity-only hex meshes of curved shapes, shaped like weave output: a structured box of hexes whose
// boundary nodes (ids 0..k-1) sit exactly on the shape and whose interior nodes are unplaced (at the origin).
// The box corners/edges land on smooth surfaces, so hexes there have two faces on one smooth patch:
// the doublets that pillowing removes. Used by tests/primal and bench/primal.
#include <cmath>
#include <functional>
#include <string>

#include "hexloom/mesh/hex_mesh.hpp"
#include "fixtures/structured.hpp"

namespace hexloom::shapes {

struct ShapeMesh {
  HexMesh mesh;
  std::size_t k = 0;  ///< boundary nodes are 0..k-1
};

/// Box grid (nx,ny,nz) of [-1,1]^3 whose boundary nodes (ids 0..k-1, owned by surface 1) are mapped by `f`;
/// interior nodes unplaced.
inline ShapeMesh mapped_box(int nx, int ny, int nz, const std::function<Vec3(const Vec3&)>& f) {
  fixtures::GridOptions o;
  o.boundary_first = true;
  o.owners = fixtures::GridOwners::OneSurface;
  o.boundary_map = f;
  ShapeMesh s{fixtures::structured_grid(nx, ny, nz, o), 0};
  s.k = s.mesh.num_nodes() - static_cast<std::size_t>(nx - 1) * (ny - 1) * (nz - 1);
  return s;
}

/// Square [-1,1]^2 -> unit disk (elliptical grid mapping; the square's sides go onto the circle).
inline std::pair<double, double> disk(double u, double v) {
  return {u * std::sqrt(1 - v * v / 2), v * std::sqrt(1 - u * u / 2)};
}

/// Cylinder of radius r, height h (axis z from 0 to h).
inline ShapeMesh cylinder(int n, int nz, double r = 1, double h = 2) {
  return mapped_box(n, n, nz, [=](const Vec3& u) {
    auto [x, y] = disk(u.x, u.y);
    return Vec3{r * x, r * y, h * (u.z + 1) / 2};
  });
}

/// Quarter torus: major radius R, minor radius r, angle 0..90 degrees about z.
inline ShapeMesh quarter_torus(int n, int nt, double R = 2, double r = 0.5) {
  return mapped_box(n, n, nt, [=](const Vec3& u) {
    auto [x, y] = disk(u.x, u.y);
    double t = M_PI / 4 * (u.z + 1), rho = R + r * y;  // (u, v, w) -> (z, radial, angle): right-handed
    return Vec3{rho * std::cos(t), rho * std::sin(t), r * x};
  });
}

/// Sphere of radius r from an equiangular cube.
inline ShapeMesh sphere(int n, double r = 1) {
  return mapped_box(n, n, n, [=](const Vec3& u) {
    Vec3 p{std::tan(M_PI / 4 * u.x), std::tan(M_PI / 4 * u.y), std::tan(M_PI / 4 * u.z)};
    return normalized(p) * r;
  });
}

}  // namespace hexloom::shapes

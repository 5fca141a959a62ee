#pragma once
// Canonical meshes for the primal tests.
#include <random>

#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::test {

/// Structured nx*ny*nz grid of the box [0,sx]x[0,sy]x[0,sz]. With `boundary_first`, boundary nodes get ids
/// 0..k-1 and interior nodes follow (the weave's convention). Boundary nodes own a surface (side), curve or vertex.
inline HexMesh grid(int nx, int ny, int nz, double sx = 1, double sy = 1, double sz = 1, bool boundary_first = false) {
  HexMesh m;
  auto idx = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  std::vector<NodeId> id((nx + 1) * (ny + 1) * (nz + 1));
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
          bool b = i == 0 || j == 0 || k == 0 || i == nx || j == ny || k == nz;
          if (boundary_first ? (pass == 0) != b : pass == 1) continue;
          // Owners like a brick: surface per side (1..6), curves and vertices where sides meet.
          int planes = 0, surf = 0;
          if (i == 0 || i == nx) { ++planes; surf = i == 0 ? 4 : 6; }
          if (j == 0 || j == ny) { ++planes; surf = j == 0 ? 3 : 5; }
          if (k == 0 || k == nz) { ++planes; surf = k == 0 ? 2 : 1; }
          GeomRef owner = planes == 1 ? GeomRef::surface(surf)
                          : planes == 2 ? GeomRef::curve(1 + (i == nx) + 2 * (j == ny) + 4 * (k == nz))
                          : planes == 3 ? GeomRef::vertex(1 + (i == nx) + 2 * (j == ny) + 4 * (k == nz))
                                        : GeomRef{};
          id[idx(i, j, k)] = m.add_node({sx * i / nx, sy * j / ny, sz * k / nz}, owner);
        }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.add_hex({id[idx(i, j, k)], id[idx(i + 1, j, k)], id[idx(i + 1, j + 1, k)], id[idx(i, j + 1, k)],
                   id[idx(i, j, k + 1)], id[idx(i + 1, j, k + 1)], id[idx(i + 1, j + 1, k + 1)],
                   id[idx(i, j + 1, k + 1)]},
                  GeomRef::volume(1));
  return m;
}

/// True when node n lies on the boundary of the box [0,s]^3 (up to round-off).
inline bool on_box(const Vec3& p, const Vec3& s) {
  const double e = 1e-12;
  return p.x < e || p.y < e || p.z < e || p.x > s.x - e || p.y > s.y - e || p.z > s.z - e;
}

/// Move every interior node by a uniform random offset of up to `amp` times the spacing h (seeded).
inline void perturb_interior(HexMesh& m, double amp, double h, unsigned seed, const Vec3& box = {1, 1, 1}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    if (on_box(p, box)) continue;
    m.set_position(n, p + Vec3{u(rng), u(rng), u(rng)} * (amp * h));
  }
}

}  // namespace hexloom::test

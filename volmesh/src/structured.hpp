#pragma once
// Internal to volmesh: structured grids of points and transfinite interpolation (W. J. Gordon, C. A. Hall,
// "Construction of curvilinear co-ordinate systems and applications to mesh generation", IJNME 7, 1973), used by
// the named schemes (tetprimitive, sphere) and by refine to place the nodes inside a block from its boundary.
#include <array>
#include <cstddef>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::volmesh::detail {

/// (a+1) x (b+1) points.
struct Grid2 {
  int a = 0, b = 0;
  std::vector<Vec3> p;
  Grid2(int na, int nb) : a(na), b(nb), p(static_cast<std::size_t>((na + 1) * (nb + 1))) {}
  Vec3& at(int i, int j) { return p[static_cast<std::size_t>(i * (b + 1) + j)]; }
  [[nodiscard]] const Vec3& at(int i, int j) const { return p[static_cast<std::size_t>(i * (b + 1) + j)]; }
};

/// (a+1) x (b+1) x (c+1) points.
struct Grid3 {
  int a = 0, b = 0, c = 0;
  std::vector<Vec3> p;
  Grid3(int na, int nb, int nc) : a(na), b(nb), c(nc), p(static_cast<std::size_t>((na + 1) * (nb + 1) * (nc + 1))) {}
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>((i * (b + 1) + j) * (c + 1) + k);
  }
  Vec3& at(int i, int j, int k) { return p[index(i, j, k)]; }
  [[nodiscard]] const Vec3& at(int i, int j, int k) const { return p[index(i, j, k)]; }
};

/// Fill the interior points of `g` from its four boundary rows by the Coons patch (uniform parameters).
inline void coons_fill(Grid2& g) {
  for (int i = 1; i < g.a; ++i)
    for (int j = 1; j < g.b; ++j) {
      const double u = static_cast<double>(i) / g.a, v = static_cast<double>(j) / g.b;
      g.at(i, j) = g.at(0, j) * (1 - u) + g.at(g.a, j) * u + g.at(i, 0) * (1 - v) + g.at(i, g.b) * v -
                   (g.at(0, 0) * ((1 - u) * (1 - v)) + g.at(g.a, 0) * (u * (1 - v)) + g.at(0, g.b) * ((1 - u) * v) +
                    g.at(g.a, g.b) * (u * v));
    }
}

/// Fill the interior points of `g` from its six boundary faces by transfinite interpolation (uniform parameters).
inline void tfi_fill(Grid3& g) {
  const int A = g.a, B = g.b, C = g.c;
  for (int i = 1; i < A; ++i)
    for (int j = 1; j < B; ++j)
      for (int k = 1; k < C; ++k) {
        const double u = static_cast<double>(i) / A, v = static_cast<double>(j) / B, w = static_cast<double>(k) / C;
        const double U[2] = {1 - u, u}, V[2] = {1 - v, v}, W[2] = {1 - w, w};
        const int I[2] = {0, A}, J[2] = {0, B}, K[2] = {0, C};
        Vec3 p{};
        for (int s = 0; s < 2; ++s) {
          p = p + g.at(I[s], j, k) * U[s] + g.at(i, J[s], k) * V[s] + g.at(i, j, K[s]) * W[s];
          for (int t = 0; t < 2; ++t) {
            p = p - g.at(I[s], J[t], k) * (U[s] * V[t]) - g.at(I[s], j, K[t]) * (U[s] * W[t]) -
                g.at(i, J[s], K[t]) * (V[s] * W[t]);
            for (int r = 0; r < 2; ++r) p = p + g.at(I[s], J[t], K[r]) * (U[s] * V[t] * W[r]);
          }
        }
        g.at(i, j, k) = p;
      }
}

/// Signed volume of a hex (hexdesc order) from its five-tet split; positive for a valid, positively oriented hex.
inline double hex_signed_volume(const std::array<Vec3, 8>& x) {
  auto tet = [&](int a, int b, int c, int d) { return dot(cross(x[b] - x[a], x[c] - x[a]), x[d] - x[a]) / 6.0; };
  return tet(0, 1, 3, 4) + tet(1, 2, 3, 6) + tet(1, 6, 4, 5) + tet(3, 4, 6, 7) + tet(1, 3, 4, 6);
}

/// The hex with nodes 0..3 and 4..7 reversed in order when its signed volume is negative (a mirrored block).
inline Hex positively_oriented(const HexMesh& m, Hex h) {
  std::array<Vec3, 8> x;
  for (int k = 0; k < 8; ++k) x[static_cast<std::size_t>(k)] = m.position(h[static_cast<std::size_t>(k)]);
  if (hex_signed_volume(x) < 0) {
    std::swap(h[1], h[3]);
    std::swap(h[5], h[7]);
  }
  return h;
}

}  // namespace hexloom::volmesh::detail

/// Mapping by transfinite interpolation (W. J. Gordon, C. A. Hall, "Construction of curvilinear
/// co-ordinate systems and applications to mesh generation", IJNME 7, 1973), blended with the arc-length
/// fractions of the boundary so biased curves are followed.
#include <fmt/format.h>

#include "detail/structured.hpp"
#include "hexloom/core/error.hpp"

namespace hexloom::surfmesh::detail {

std::vector<Quad> map_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop,
                           const std::array<std::size_t, 4>& c) {
  const std::size_t N = loop.nodes.size();
  const std::size_t n0 = c[1] - c[0], n1 = c[2] - c[1], n2 = c[3] - c[2], n3 = c[0] + N - c[3];
  if (n0 != n2 || n1 != n3 || n0 == 0 || n1 == 0)
    throw MeshError(fmt::format("map surface {}: opposite sides have {}/{} and {}/{} intervals", dom.surface(), n0,
                                n2, n1, n3));
  const std::size_t ni = n0, nj = n1;
  auto at = [&](std::size_t k) { return k % N; };
  std::vector<Vec2> B(ni + 1), T(ni + 1), L(nj + 1), R(nj + 1);
  std::vector<NodeId> Bn(ni + 1), Tn(ni + 1), Ln(nj + 1), Rn(nj + 1);
  for (std::size_t i = 0; i <= ni; ++i) {
    B[i] = loop.uv[at(c[0] + i)], Bn[i] = loop.nodes[at(c[0] + i)];
    T[i] = loop.uv[at(c[2] + ni - i)], Tn[i] = loop.nodes[at(c[2] + ni - i)];
  }
  for (std::size_t j = 0; j <= nj; ++j) {
    R[j] = loop.uv[at(c[1] + j)], Rn[j] = loop.nodes[at(c[1] + j)];
    L[j] = loop.uv[at(c[3] + nj - j)], Ln[j] = loop.nodes[at(c[3] + nj - j)];
  }
  // the unwrapped loop closes up to a period on periodic faces: take the corners from the sides
  auto fractions = [](const std::vector<Vec2>& p) {
    std::vector<double> f(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) f[k] = f[k - 1] + norm(p[k] - p[k - 1]);
    for (double& x : f) x = f.back() > 0 ? x / f.back() : 0;
    return f;
  };
  // Left side: on a periodic face the unwrapped left side may sit one period away from the right one's
  // image; its ends must coincide with B[0] and T[0].
  Vec2 shiftL = B[0] - L[0];
  for (Vec2& p : L) p += shiftL;
  auto fb = fractions(B), ft = fractions(T), fl = fractions(L), fr = fractions(R);
  const Vec2 P00 = B[0], P10 = B[ni], P11 = T[ni], P01 = T[0];
  std::vector<NodeId> grid((ni + 1) * (nj + 1));
  auto g = [&](std::size_t i, std::size_t j) -> NodeId& { return grid[j * (ni + 1) + i]; };
  for (std::size_t i = 0; i <= ni; ++i) g(i, 0) = Bn[i], g(i, nj) = Tn[i];
  for (std::size_t j = 0; j <= nj; ++j) g(0, j) = Ln[j], g(ni, j) = Rn[j];
  for (std::size_t j = 1; j < nj; ++j)
    for (std::size_t i = 1; i < ni; ++i) {
      double xi = static_cast<double>(i) / ni, eta = static_cast<double>(j) / nj;
      for (int it = 0; it < 4; ++it) {
        double x2 = (1 - eta) * fb[i] + eta * ft[i];
        double e2 = (1 - xi) * fl[j] + xi * fr[j];
        xi = x2, eta = e2;
      }
      Vec2 p = B[i] * (1 - eta) + T[i] * eta + L[j] * (1 - xi) + R[j] * xi -
               (P00 * ((1 - xi) * (1 - eta)) + P10 * (xi * (1 - eta)) + P11 * (xi * eta) + P01 * ((1 - xi) * eta));
      g(i, j) = mesh.add_node(dom.to3d(p), GeomRef::surface(dom.surface()));
    }
  std::vector<Quad> quads;
  quads.reserve(ni * nj);
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t i = 0; i < ni; ++i) quads.push_back({g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)});
  return quads;
}

}  // namespace hexloom::surfmesh::detail

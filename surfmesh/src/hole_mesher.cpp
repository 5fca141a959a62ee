/// CUBIT's hole scheme: a polar mapped mesh for faces bounded by two loops (an outer loop and one hole).
/// Both loops carry the same N intervals (interval matching makes them equal); node i of the outer loop
/// is joined to node i + offset of the inner loop by a straight spoke in the surface's 2-D domain, the
/// offset being the one that minimises the twist (the sum of the squared spoke lengths). The R - 1
/// rings between the loops are graded geometrically: a ring at fraction t of the way out has perimeter
/// about L_in + t (L_out - L_in), so steps proportional to it (t = (rho^(k/R) - 1) / (rho - 1), rho =
/// L_out / L_in) keep the radial-to-tangential aspect of the quads the same from the hole to the outer
/// loop (exactly square on a concentric annulus when R = N ln(rho) / 2 pi).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "detail/structured.hpp"
#include "hexloom/core/error.hpp"

namespace hexloom::surfmesh::detail {

std::vector<Quad> hole_loops(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop_a,
                             const BoundaryLoop& loop_b, int rings, HoleLayout* layout) {
  // the outer loop encloses the larger area; both are run counter-clockwise here
  const bool a_outer = std::abs(signed_area(loop_a.uv)) >= std::abs(signed_area(loop_b.uv));
  const BoundaryLoop& Lo = a_outer ? loop_a : loop_b;
  const BoundaryLoop& Li = a_outer ? loop_b : loop_a;
  const std::size_t N = Lo.nodes.size();
  if (Li.nodes.size() != N)
    throw MeshError(fmt::format("hole surface {}: the outer loop has {} intervals and the hole {}; scheme hole needs "
                                "the same count on both loops",
                                dom.surface(), N, Li.nodes.size()));
  if (N < 3)
    throw MeshError(fmt::format("hole surface {}: the loops have {} intervals; scheme hole needs at least 3", dom.surface(), N));
  auto ccw = [N](const BoundaryLoop& L, std::vector<NodeId>& nodes, std::vector<Vec2>& uv) {
    nodes = L.nodes, uv = L.uv;
    if (signed_area(uv) < 0) {
      for (std::size_t k = 0; k < N; ++k) nodes[k] = L.nodes[(N - k) % N], uv[k] = L.uv[(N - k) % N];
    }
  };
  std::vector<NodeId> on, in;
  std::vector<Vec2> ou, iu;
  ccw(Lo, on, ou);
  ccw(Li, in, iu);
  // start the spokes at the outer loop's first geometric vertex (the same rule on every face), and pair
  // them with the inner loop at the offset of least twist
  std::size_t start = 0;
  for (std::size_t k = 0; k < N; ++k)
    if (Lo.vertex[k] != 0) {
      start = k;
      break;
    }
  if (signed_area(Lo.uv) < 0) start = (N - start) % N;  // its index in the counter-clockwise copy
  std::size_t offset = 0;
  double best = 1e300;
  for (std::size_t j = 0; j < N; ++j) {
    double sum = 0;
    for (std::size_t k = 0; k < N; ++k) {
      const Vec2 d = ou[(start + k) % N] - iu[(j + k) % N];
      sum += dot(d, d);
    }
    if (sum < best * (1 - 1e-12)) best = sum, offset = j;
  }
  const double lo = closed_length(ou), li = closed_length(iu);
  const double rho = li > 0 ? lo / li : 1;
  auto t_of = [&](int k) {
    const double s = static_cast<double>(k) / rings;
    return std::abs(rho - 1) < 1e-6 ? s : (std::pow(rho, s) - 1) / (rho - 1);
  };
  // ring r = 0 (the hole) .. rings (the outer loop), spoke k from the start
  std::vector<std::vector<Vec2>> ring_uv(rings + 1, std::vector<Vec2>(N));
  std::vector<std::vector<NodeId>> ring(rings + 1, std::vector<NodeId>(N));
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t o = (start + k) % N, i = (offset + k) % N;
    ring[0][k] = in[i], ring_uv[0][k] = iu[i];
    ring[rings][k] = on[o], ring_uv[rings][k] = ou[o];
    for (int r = 1; r < rings; ++r) ring_uv[r][k] = iu[i] + (ou[o] - iu[i]) * t_of(r);
  }
  if (auto fold = first_folded_ring_quad(ring_uv))
    throw MeshError(fmt::format("hole surface {}: the spokes between its loops cross (ring {} of {}, spoke {} of "
                                "{}): the hole is too far from the middle of the outer loop; use pave",
                                dom.surface(), fold->first + 1, rings, fold->second + 1, N));
  const GeomRef owner = GeomRef::surface(dom.surface());
  for (int r = 1; r < rings; ++r)
    for (std::size_t k = 0; k < N; ++k) ring[r][k] = mesh.add_node(dom.to3d(ring_uv[r][k]), owner);
  std::vector<Quad> quads;
  quads.reserve(static_cast<std::size_t>(rings) * N);
  append_ring_quads(ring, quads);
  if (layout) *layout = {static_cast<int>(N), rings, static_cast<int>(offset), rho};
  return quads;
}

}  // namespace hexloom::surfmesh::detail

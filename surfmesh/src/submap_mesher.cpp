/// Submapping: the boundary of a rectilinear loop is walked in integer (i,j) space (each edge one
/// unit along its logical direction), the enclosed unit cells become quads, and interior nodes are
/// placed by transfinite-style ray interpolation followed by Laplace smoothing (D. R. White,
/// "Automatic quadrilateral and hexahedral meshing of pseudo-cartesian geometries using virtual
/// subdivision", MS thesis, BYU, 1996, describes the integer-space view).
#include <algorithm>
#include <fmt/format.h>
#include <map>

#include "detail/structured.hpp"
#include "hexloom/core/error.hpp"

namespace hexloom::surfmesh::detail {

std::vector<Quad> submap_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop,
                              const std::vector<int>& edge_dir) {
  const std::size_t N = loop.nodes.size();
  static const int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
  std::vector<std::pair<int, int>> ij(N);
  int i = 0, j = 0;
  for (std::size_t k = 0; k < N; ++k) {
    ij[k] = {i, j};
    i += di[edge_dir[k]];
    j += dj[edge_dir[k]];
  }
  if (i != 0 || j != 0)
    throw MeshError(fmt::format("submap surface {}: the logical sides do not close ({} {})", dom.surface(), i, j));
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  for (auto [a, b] : ij) i0 = std::min(i0, a), i1 = std::max(i1, a), j0 = std::min(j0, b), j1 = std::max(j1, b);
  const int W = i1 - i0 + 1, H = j1 - j0 + 1;
  auto key = [&](int a, int b) { return static_cast<std::size_t>(b - j0) * W + (a - i0); };
  std::vector<int> bnode(static_cast<std::size_t>(W) * H, -1);
  for (std::size_t k = 0; k < N; ++k) {
    auto& slot = bnode[key(ij[k].first, ij[k].second)];
    if (slot >= 0)
      throw MeshError(fmt::format("submap surface {}: the loop touches itself in logical space", dom.surface()));
    slot = static_cast<int>(k);
  }
  // inside cells by scanlines over vertical edges
  std::vector<char> inside(static_cast<std::size_t>(W) * H, 0);
  for (int row = j0; row < j1; ++row) {
    std::vector<int> xs;
    for (std::size_t k = 0; k < N; ++k) {
      int d = edge_dir[k];
      if (d != 1 && d != 3) continue;
      int jb = ij[k].second, je = jb + dj[d];
      if (std::min(jb, je) == row) xs.push_back(ij[k].first);
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t t = 0; t + 1 < xs.size(); t += 2)
      for (int c = xs[t]; c < xs[t + 1]; ++c) inside[key(c, row)] = 1;
  }
  // nodes
  std::vector<Vec2> pos(static_cast<std::size_t>(W) * H);
  std::vector<int> used(pos.size(), 0);  // 1 boundary, 2 interior
  for (int b = j0; b < j1; ++b)
    for (int a = i0; a < i1; ++a)
      if (inside[key(a, b)])
        for (auto [x, y] : {std::pair{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}})
          if (!used[key(x, y)]) used[key(x, y)] = bnode[key(x, y)] >= 0 ? 1 : 2;
  for (std::size_t k = 0; k < N; ++k) pos[key(ij[k].first, ij[k].second)] = loop.uv[k];
  // initial interior positions: inverse-distance blend of the boundary nodes hit along the 4 axis rays
  for (int b = j0; b <= j1; ++b)
    for (int a = i0; a <= i1; ++a) {
      if (used[key(a, b)] != 2) continue;
      Vec2 acc;
      double wsum = 0;
      for (int d = 0; d < 4; ++d) {
        int x = a, y = b, steps = 0;
        while (x >= i0 && x <= i1 && y >= j0 && y <= j1 && used[key(x, y)] == 2) x += di[d], y += dj[d], ++steps;
        if (x < i0 || x > i1 || y < j0 || y > j1 || used[key(x, y)] != 1) continue;
        double w = 1.0 / steps;
        acc += pos[key(x, y)] * w;
        wsum += w;
      }
      pos[key(a, b)] = wsum > 0 ? acc * (1.0 / wsum) : Vec2{};
    }
  // Laplace smoothing of interior nodes (Gauss-Seidel)
  for (int it = 0; it < 300; ++it) {
    double moved = 0;
    for (int b = j0; b <= j1; ++b)
      for (int a = i0; a <= i1; ++a) {
        if (used[key(a, b)] != 2) continue;
        Vec2 s;
        int cnt = 0;
        for (int d = 0; d < 4; ++d) {
          int x = a + di[d], y = b + dj[d];
          if (x < i0 || x > i1 || y < j0 || y > j1 || !used[key(x, y)]) continue;
          s += pos[key(x, y)];
          ++cnt;
        }
        if (cnt == 0) continue;
        Vec2 np = s * (1.0 / cnt);
        moved = std::max(moved, norm(np - pos[key(a, b)]));
        pos[key(a, b)] = np;
      }
    if (moved < 1e-9) break;
  }
  std::vector<NodeId> id(pos.size());
  for (std::size_t k = 0; k < N; ++k) id[key(ij[k].first, ij[k].second)] = loop.nodes[k];
  for (int b = j0; b <= j1; ++b)
    for (int a = i0; a <= i1; ++a)
      if (used[key(a, b)] == 2) id[key(a, b)] = mesh.add_node(dom.to3d(pos[key(a, b)]), GeomRef::surface(dom.surface()));
  std::vector<Quad> quads;
  for (int b = j0; b < j1; ++b)
    for (int a = i0; a < i1; ++a)
      if (inside[key(a, b)]) quads.push_back({id[key(a, b)], id[key(a + 1, b)], id[key(a + 1, b + 1)], id[key(a, b + 1)]});
  return quads;
}

}  // namespace hexloom::surfmesh::detail

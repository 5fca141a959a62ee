// The link of a node of a hex gluing (links.hpp). The link of node p has one vertex per edge at p (named by the
// edge's other node), one edge per face at p (joining the face's two edges at p) and one triangle per hex corner at
// p. With straight edges and positive corner Jacobians it must be a sphere at an interior node and a disc at a
// boundary node, without a digon: two distinct faces at p through the same two edges leave p tangent to the same
// plane, so their digon has zero area in the sphere of directions at p while the corners inside it must cover
// positive area.
#include <algorithm>
#include <array>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "links.hpp"

namespace hexloom::hexsearch::detail {

namespace {

constexpr std::array<std::array<int, 4>, 6> kFaces{{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

struct Face {
  std::array<std::uint32_t, 4> key;
  std::uint32_t a, b;             // its two edges at p (their other nodes), a < b
  std::array<std::size_t, 2> tri;  // the hex corners (triangles) it bounds
  int n = 0;
};

struct UnionFind {
  std::vector<std::size_t> up;
  explicit UnionFind(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  }
  void join(std::size_t x, std::size_t y) { up[find(x)] = find(y); }
};

std::string name(std::uint32_t p, LinkState s) {
  const bool bnd = s != LinkState::final_interior;
  return "node " + std::to_string(p) + (bnd ? " (boundary)" : " (interior)");
}

}  // namespace

std::string check_link(std::uint32_t p, const std::vector<std::pair<std::size_t, SHex>>& at_p, LinkState state) {
  const std::size_t nt = at_p.size();
  std::vector<std::array<std::uint32_t, 3>> tri_v(nt);
  std::vector<Face> faces;
  std::vector<std::uint32_t> verts;
  for (std::size_t t = 0; t < nt; ++t) {
    const SHex& h = at_p[t].second;
    int c = -1;
    for (int k = 0; k < 8; ++k)
      if (h[static_cast<std::size_t>(k)] == p) c = k;
    if (c < 0) return "internal: hex " + std::to_string(at_p[t].first) + " has no node " + std::to_string(p);
    int m = 0;
    for (const auto& e : kEdges) {
      if (e[0] == c) tri_v[t][static_cast<std::size_t>(m++)] = h[static_cast<std::size_t>(e[1])];
      if (e[1] == c) tri_v[t][static_cast<std::size_t>(m++)] = h[static_cast<std::size_t>(e[0])];
    }
    for (auto v : tri_v[t]) verts.push_back(v);
    for (const auto& f : kFaces) {
      int at = -1;
      for (int k = 0; k < 4; ++k)
        if (f[static_cast<std::size_t>(k)] == c) at = k;
      if (at < 0) continue;
      std::uint32_t a = h[static_cast<std::size_t>(f[static_cast<std::size_t>((at + 1) & 3)])];
      std::uint32_t b = h[static_cast<std::size_t>(f[static_cast<std::size_t>((at + 3) & 3)])];
      if (a > b) std::swap(a, b);
      std::array<std::uint32_t, 4> key{h[static_cast<std::size_t>(f[0])], h[static_cast<std::size_t>(f[1])],
                                       h[static_cast<std::size_t>(f[2])], h[static_cast<std::size_t>(f[3])]};
      std::sort(key.begin(), key.end());
      auto it = std::find_if(faces.begin(), faces.end(), [&](const Face& g) { return g.key == key; });
      if (it == faces.end()) {
        for (const Face& g : faces)
          if (g.a == a && g.b == b)
            return name(p, state) + ": digon: hexes " + std::to_string(at_p[g.tri[0]].first) + " and " +
                   std::to_string(at_p[t].first) + " share the edges " + std::to_string(p) + "-" + std::to_string(a) +
                   " and " + std::to_string(p) + "-" + std::to_string(b) + " but not the face they span";
        faces.push_back({key, a, b, {t, 0}, 1});
        continue;
      }
      if (it->a != a || it->b != b)
        return name(p, state) + ": hexes " + std::to_string(at_p[it->tri[0]].first) + " and " +
               std::to_string(at_p[t].first) + " have the same four nodes as two different faces at it";
      if (it->n == 2)
        return name(p, state) + ": a face at it is in three hexes (" + std::to_string(at_p[it->tri[0]].first) + ", " +
               std::to_string(at_p[it->tri[1]].first) + ", " + std::to_string(at_p[t].first) + ")";
      it->tri[1] = t;
      it->n = 2;
    }
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const bool strict = state != LinkState::open_partial;

  // the star of each link vertex q (the hexes around the edge p-q): paths and cycles of triangles; a cycle (a closed
  // ring of hexes around p-q) must be all there is, and when the link has to be a disc or a sphere, one piece
  for (auto q : verts) {
    std::vector<std::size_t> ts;
    for (std::size_t t = 0; t < nt; ++t)
      if (std::find(tri_v[t].begin(), tri_v[t].end(), q) != tri_v[t].end()) ts.push_back(t);
    UnionFind uf(nt);
    std::vector<std::size_t> inner(nt, 0);
    for (const Face& g : faces)
      if ((g.a == q || g.b == q) && g.n == 2) uf.join(g.tri[0], g.tri[1]);
    for (const Face& g : faces)
      if ((g.a == q || g.b == q) && g.n == 2) ++inner[uf.find(g.tri[0])];
    std::vector<std::size_t> count(nt, 0);
    std::size_t pieces = 0;
    for (auto t : ts)
      if (count[uf.find(t)]++ == 0) ++pieces;
    bool ring = false;
    for (auto t : ts)
      if (uf.find(t) == t && inner[t] == count[t]) ring = true;
    if (pieces > 1 && ring)
      return name(p, state) + ": its link is not manifold: the hexes around the edge " + std::to_string(p) + "-" +
             std::to_string(q) + " are a closed ring and " + std::to_string(pieces - 1) + " more group(s)";
    if (strict && pieces > 1)
      return name(p, state) + ": its link is not manifold: the hexes around the edge " + std::to_string(p) + "-" +
             std::to_string(q) + " fall into " + std::to_string(pieces) + " groups that share no face";
  }

  // the link's pieces
  UnionFind uf(nt);
  for (const Face& g : faces)
    if (g.n == 2) uf.join(g.tri[0], g.tri[1]);
  std::size_t pieces = 0;
  for (std::size_t t = 0; t < nt; ++t)
    if (uf.find(t) == t) ++pieces;
  std::vector<char> open_piece(nt, 0);
  for (const Face& g : faces)
    if (g.n == 1) open_piece[uf.find(g.tri[0])] = 1;
  if (!strict) {
    for (std::size_t t = 0; t < nt; ++t)
      if (uf.find(t) == t && !open_piece[t])
        return name(p, state) + ": its link is not manifold: a closed piece while it is still on the surface";
    return {};
  }
  if (pieces != 1)
    return name(p, state) + ": its link is not manifold: " + std::to_string(pieces) +
           " pieces (hex groups at it sharing no face)";
  const long chi = static_cast<long>(verts.size()) - static_cast<long>(faces.size()) + static_cast<long>(nt);
  const bool sphere = state == LinkState::final_interior;
  const bool has_boundary = open_piece[uf.find(0)] != 0;
  if (sphere ? (chi != 2 || has_boundary) : (chi != 1 || !has_boundary))
    return name(p, state) + ": its link is not " + (sphere ? "a sphere" : "a disc") + " (Euler characteristic " +
           std::to_string(chi) + (has_boundary ? "" : ", closed") + ")";
  return {};
}

}  // namespace hexloom::hexsearch::detail

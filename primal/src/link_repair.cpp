// Node links (the triangle complex of the hex corners at a node), the defects that make a connectivity
// unrealizable, and their repair by local pillows (see link_repair.hpp).
#include "hexloom/primal/link_repair.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>
#include <span>

#include "detail/corner_energy.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/adjacency.hpp"
#include "hexloom/primal/pillow.hpp"

namespace hexloom::primal {

namespace {

std::uint32_t root(std::vector<std::uint32_t>& p, std::uint32_t i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}

/// One link edge occurrence: triangle `tri` runs from `a` to `b` (dir +1) or from b to a (dir -1), a < b.
struct LinkEdge {
  std::uint32_t a, b, tri;
  int dir;
  std::array<std::uint32_t, 4> face;  ///< sorted nodes of the mesh face (v, a, ., b) of the triangle's hex
};

/// kCornerFace[c][k]: the hex face holding corner c and its columns k and k+1 (mod 3).
constexpr std::array<std::array<int, 3>, 8> make_corner_face() {
  std::array<std::array<int, 3>, 8> t{};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) {
      const int p = detail::kCornerCols[c][k], q = detail::kCornerCols[c][(k + 1) % 3];
      for (int f = 0; f < 6; ++f) {
        int hits = 0;
        for (int i = 0; i < 4; ++i) {
          const int n = hexdesc::face_nodes[f][i];
          hits += n == c || n == p || n == q;
        }
        if (hits == 3) t[c][k] = f;
      }
    }
  return t;
}
constexpr auto kCornerFace = make_corner_face();

/// kCornerFourth[c][k]: the node of face kCornerFace[c][k] that is neither corner c nor its columns k, k+1.
constexpr std::array<std::array<int, 3>, 8> make_corner_fourth() {
  std::array<std::array<int, 3>, 8> t{};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) {
      const int p = detail::kCornerCols[c][k], q = detail::kCornerCols[c][(k + 1) % 3];
      for (int i = 0; i < 4; ++i) {
        const int n = hexdesc::face_nodes[kCornerFace[c][k]][i];
        if (n != c && n != p && n != q) t[c][k] = n;
      }
    }
  return t;
}
constexpr auto kCornerFourth = make_corner_fourth();

/// A quick sufficient test that the link of node v is a sphere with none of analyse()'s defects: every link edge
/// is in exactly two triangles that come from the same mesh face, the triangles are connected through those pairs,
/// and V - E + F = 2. (Then no edge is over-shared; the link is a closed connected surface; a pinched vertex would
/// give its unpinched surface an Euler characteristic above 2, and two triangles on the same three vertices would
/// pair only with each other, a second component.) False does not mean a defect: analyse() decides then.
bool surely_sphere(const std::vector<Hex>& hexes, std::span<const NodeUse> uses) {
  constexpr std::size_t kMax = 16;
  const std::size_t nt = uses.size();
  if (nt < 3 || nt > kMax) return false;
  struct E {
    std::uint64_t key;
    std::uint32_t fourth, tri;
  };
  std::array<E, 3 * kMax> e;
  std::array<std::uint32_t, 3 * kMax> verts;
  std::size_t ne = 0;
  for (std::uint32_t t = 0; t < nt; ++t) {
    const Hex& h = hexes[uses[t].hex];
    const int c = uses[t].local;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = h[detail::kCornerCols[c][k]].v, b = h[detail::kCornerCols[c][(k + 1) % 3]].v;
      verts[ne] = a;
      e[ne++] = {a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a), h[kCornerFourth[c][k]].v, t};
    }
  }
  std::sort(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(ne), [](const E& x, const E& y) { return x.key < y.key; });
  std::array<std::uint32_t, kMax> par;
  for (std::uint32_t t = 0; t < nt; ++t) par[t] = t;
  auto find = [&](std::uint32_t i) {
    while (par[i] != i) i = par[i] = par[par[i]];
    return i;
  };
  std::size_t comps = nt;
  for (std::size_t i = 0; i < ne; i += 2) {
    if (i + 1 >= ne || e[i + 1].key != e[i].key || (i + 2 < ne && e[i + 2].key == e[i].key)) return false;
    if (e[i].fourth != e[i + 1].fourth) return false;
    const std::uint32_t a = find(e[i].tri), b = find(e[i + 1].tri);
    if (a != b) {
      par[a] = b;
      --comps;
    }
  }
  if (comps != 1) return false;
  std::sort(verts.begin(), verts.begin() + static_cast<std::ptrdiff_t>(ne));
  const auto nv = static_cast<std::size_t>(std::unique(verts.begin(), verts.begin() + static_cast<std::ptrdiff_t>(ne)) -
                                           verts.begin());
  return nv + nt == ne / 2 + 2;  // V - E + F = 2
}

/// The link of one node and what is wrong with it.
struct NodeLink {
  std::vector<NodeUse> corners;                 ///< triangle i = corner i
  std::vector<std::array<std::uint32_t, 3>> tri;
  std::vector<LinkEdge> edges;                  ///< sorted by (a, b)
  std::vector<std::pair<std::size_t, std::size_t>> groups;  ///< [begin, end) of each distinct link edge
  LinkDefect defect;
  /// Candidate shrink sets (hex ids, sorted) that may remove the defect.
  std::vector<std::vector<std::uint32_t>> candidates;
  // scratch, kept between nodes
  std::vector<std::array<std::uint32_t, 3>> sorted_tri;
  std::vector<std::uint32_t> par, slot_par;
  std::vector<std::uint8_t> has_open, comp_open, slot_open;
  /// (link vertex, fan root, fan open) of every triangle corner
  std::vector<std::array<std::uint32_t, 3>> fans;
};

/// A link edge is manifold when all its occurrences are one mesh face (a boundary face once, an interior
/// face twice).
bool manifold(const std::vector<LinkEdge>& e, const std::pair<std::size_t, std::size_t>& g) {
  const std::size_t c = g.second - g.first;
  return c == 1 || (c == 2 && e[g.first].face == e[g.first + 1].face);
}

void analyse(const HexMesh& m, const MeshAdjacency& adj, NodeId v, NodeLink& L, bool want_candidates) {
  const auto& hexes = m.hexes().raw();
  auto uses = adj.uses(v);
  L.corners.assign(uses.begin(), uses.end());
  L.tri.clear();
  L.edges.clear();
  L.groups.clear();
  L.candidates.clear();
  L.defect = LinkDefect{};
  L.defect.node = v;
  for (std::uint32_t t = 0; t < L.corners.size(); ++t) {
    const Hex& h = hexes[L.corners[t].hex];
    std::array<std::uint32_t, 3> x{};
    for (int k = 0; k < 3; ++k) x[k] = h[detail::kCornerCols[L.corners[t].local][k]].v;
    L.tri.push_back(x);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = x[k], b = x[(k + 1) % 3];
      const auto& f = hexdesc::face_nodes[kCornerFace[L.corners[t].local][k]];
      std::array<std::uint32_t, 4> q{h[f[0]].v, h[f[1]].v, h[f[2]].v, h[f[3]].v};
      std::sort(q.begin(), q.end());
      L.edges.push_back(a < b ? LinkEdge{a, b, t, 1, q} : LinkEdge{b, a, t, -1, q});
    }
  }
  std::sort(L.edges.begin(), L.edges.end(), [](const LinkEdge& p, const LinkEdge& q) {
    return p.a != q.a ? p.a < q.a : p.b != q.b ? p.b < q.b : p.face != q.face ? p.face < q.face : p.tri < q.tri;
  });
  for (std::size_t i = 0; i < L.edges.size();) {
    std::size_t j = i;
    while (j < L.edges.size() && L.edges[j].a == L.edges[i].a && L.edges[j].b == L.edges[i].b) ++j;
    L.groups.emplace_back(i, j);
    i = j;
  }
  const std::size_t nt = L.tri.size();
  // corner doublets: two triangles on the same three vertices
  {
    auto& srt = L.sorted_tri;
    srt = L.tri;
    for (auto& x : srt) std::sort(x.begin(), x.end());
    std::sort(srt.begin(), srt.end());
    for (std::size_t i = 1; i < srt.size(); ++i) L.defect.corner_doublets += srt[i] == srt[i - 1];
  }
  // link components through paired edges; a component is closed when none of its edges is open
  auto& par = L.par;
  par.resize(nt);
  std::iota(par.begin(), par.end(), 0u);
  auto& has_open = L.has_open;
  has_open.assign(nt, 0);
  // Fans around the link vertices: the corners (triangle t, vertex w) of the triangles, slot 3t+k for w = tri[t][k],
  // joined when two triangles at w are paired through a link edge (w, x); a fan is open when one of its triangles
  // has an unpaired edge at w.
  auto& sp = L.slot_par;
  sp.resize(3 * nt);
  std::iota(sp.begin(), sp.end(), 0u);
  auto& so = L.slot_open;
  so.assign(3 * nt, 0);
  auto slot = [&](std::uint32_t t, std::uint32_t w) {
    const auto& x = L.tri[t];
    return 3 * t + (x[0] == w ? 0u : x[1] == w ? 1u : 2u);
  };
  // occurrences of one face are consecutive (sorted by face within a link edge)
  for (const auto& g : L.groups) {
    const std::uint32_t a = L.edges[g.first].a, b = L.edges[g.first].b;
    for (std::size_t i = g.first; i < g.second;) {
      std::size_t j = i + 1;
      while (j < g.second && L.edges[j].face == L.edges[i].face) ++j;
      const std::uint32_t ti = L.edges[i].tri;
      if (j - i == 1) {
        has_open[ti] = 1;
        so[slot(ti, a)] = 1;
        so[slot(ti, b)] = 1;
      }
      for (std::size_t k = i + 1; k < j; ++k) {
        const std::uint32_t tk = L.edges[k].tri;
        par[root(par, tk)] = root(par, ti);
        sp[root(sp, slot(tk, a))] = root(sp, slot(ti, a));
        sp[root(sp, slot(tk, b))] = root(sp, slot(ti, b));
      }
      i = j;
    }
    if (!manifold(L.edges, g)) ++L.defect.over_shared_edges;
  }
  auto& comp_open = L.comp_open;
  comp_open.assign(nt, 0);
  std::size_t ncomp = 0;
  for (std::uint32_t t = 0; t < nt; ++t) {
    if (root(par, t) == t) ++ncomp;
    comp_open[root(par, t)] |= has_open[t];
  }
  bool closed_comp = false;
  for (std::uint32_t t = 0; t < nt; ++t)
    if (root(par, t) == t && !comp_open[t]) closed_comp = true;
  L.defect.split_link = ncomp > 1 && closed_comp;
  // a link vertex w with several fans, one of them closed: a pinched vertex (merged mesh edges)
  auto& fans = L.fans;
  fans.clear();
  for (std::uint32_t sl = 0; sl < 3 * nt; ++sl) so[root(sp, sl)] |= so[sl];
  for (std::uint32_t sl = 0; sl < 3 * nt; ++sl) fans.push_back({L.tri[sl / 3][sl % 3], root(sp, sl), sl});
  std::sort(fans.begin(), fans.end());
  for (std::size_t i = 0; i < fans.size();) {
    std::size_t j = i;
    std::size_t roots = 0;
    bool any_closed = false;
    for (; j < fans.size() && fans[j][0] == fans[i][0]; ++j)
      if (j == i || fans[j][1] != fans[j - 1][1]) {
        ++roots;
        any_closed |= !so[fans[j][1]];
      }
    if (roots >= 2 && any_closed) {
      ++L.defect.pinched_vertices;
      if (want_candidates)
        for (std::size_t k = i; k < j;) {
          std::vector<std::uint32_t> hs;
          std::size_t e = k;
          for (; e < j && fans[e][1] == fans[k][1]; ++e) hs.push_back(L.corners[fans[e][2] / 3].hex);
          L.candidates.push_back(std::move(hs));
          k = e;
        }
    }
    i = j;
  }
  const bool bad = L.defect.over_shared_edges > 0 || L.defect.pinched_vertices > 0 || L.defect.split_link ||
                   L.defect.corner_doublets > 0;
  if (!bad) return;
  for (const NodeUse& u : L.corners) L.defect.hexes.push_back(HexId(u.hex));
  std::sort(L.defect.hexes.begin(), L.defect.hexes.end());
  L.defect.hexes.erase(std::unique(L.defect.hexes.begin(), L.defect.hexes.end()), L.defect.hexes.end());
  if (!want_candidates) return;
  // face doublets: for each over-shared link edge (a, b), the hexes of each mesh face (v, a, ., b)
  for (const auto& g : L.groups) {
    if (manifold(L.edges, g)) continue;
    const std::uint32_t a = L.edges[g.first].a, b = L.edges[g.first].b;
    std::vector<std::pair<std::array<std::uint32_t, 4>, std::uint32_t>> faces;  // sorted face nodes, hex
    for (std::size_t i = g.first; i < g.second; ++i) {
      const std::uint32_t hx = L.corners[L.edges[i].tri].hex;
      const Hex& h = hexes[hx];
      for (const auto& f : hexdesc::face_nodes) {
        std::array<std::uint32_t, 4> q{h[f[0]].v, h[f[1]].v, h[f[2]].v, h[f[3]].v};
        auto has = [&](std::uint32_t n) { return std::find(q.begin(), q.end(), n) != q.end(); };
        if (has(v.v) && has(a) && has(b)) {
          std::sort(q.begin(), q.end());
          faces.emplace_back(q, hx);
        }
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t i = 0; i < faces.size();) {
      std::size_t j = i;
      std::vector<std::uint32_t> hs;
      while (j < faces.size() && faces[j].first == faces[i].first) hs.push_back(faces[j++].second);
      L.candidates.push_back(std::move(hs));
      i = j;
    }
  }
  // corner doublets: each of the two hexes alone
  if (L.defect.corner_doublets > 0)
    for (std::uint32_t t = 0; t < nt; ++t)
      for (std::uint32_t u = t + 1; u < nt; ++u) {
        auto x = L.tri[t], y = L.tri[u];
        std::sort(x.begin(), x.end());
        std::sort(y.begin(), y.end());
        if (x != y) continue;
        L.candidates.push_back({L.corners[t].hex});
        L.candidates.push_back({L.corners[u].hex});
      }
  if (L.defect.split_link)
    for (std::uint32_t t = 0; t < nt; ++t)
      if (root(par, t) == t) {
        std::vector<std::uint32_t> hs;
        for (std::uint32_t s = 0; s < nt; ++s)
          if (root(par, s) == t) hs.push_back(L.corners[s].hex);
        L.candidates.push_back(std::move(hs));
      }
  for (auto& c : L.candidates) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
}

/// Hex pairs meeting improperly (shared nodes neither a common edge nor a common face). O(#hexes).
std::vector<std::pair<HexId, HexId>> improper_pairs(const HexMesh& m, const MeshAdjacency& adj) {
  const auto& hexes = m.hexes().raw();
  auto is_cell = [](int mask) {
    const int c = __builtin_popcount(static_cast<unsigned>(mask));
    if (c <= 1) return true;
    if (c == 2) {
      for (const auto& e : hexdesc::edge_nodes)
        if (mask == ((1 << e[0]) | (1 << e[1]))) return true;
      return false;
    }
    if (c == 4)
      for (const auto& f : hexdesc::face_nodes)
        if (mask == ((1 << f[0]) | (1 << f[1]) | (1 << f[2]) | (1 << f[3]))) return true;
    return false;
  };
  constexpr std::size_t kGrain = 8192;
  const std::size_t nblocks = (hexes.size() + kGrain - 1) / kGrain;
  std::vector<std::vector<std::pair<HexId, HexId>>> found(nblocks);
  parallel::for_each(nblocks, 1, [&](std::size_t blk) {
    auto& out = found[blk];
    // Per other hex g: the corners of h it shares (low byte) and its own corners at them (high byte), from the node
    // uses (which carry g's local corner), gathered in a per-thread array that is all zero between hexes (no sort;
    // the few improper pairs of a hex are sorted by g, the order a sorted scan gave).
    thread_local std::vector<std::uint16_t> masks;
    thread_local std::vector<std::uint32_t> seen, bad;
    if (masks.size() < hexes.size()) masks.assign(hexes.size(), 0);
    const auto hend = static_cast<std::uint32_t>(std::min(hexes.size(), (blk + 1) * kGrain));
    for (auto h = static_cast<std::uint32_t>(blk * kGrain); h < hend; ++h) {
      seen.clear();
      for (int i = 0; i < 8; ++i)
        for (const NodeUse& u : adj.uses(hexes[h][i]))
          if (u.hex > h) {
            std::uint16_t& mk = masks[u.hex];
            if (mk == 0) seen.push_back(u.hex);
            mk = static_cast<std::uint16_t>(mk | (1u << i) | (1u << (8 + u.local)));
          }
      bad.clear();
      for (std::uint32_t g : seen) {
        const int mask = masks[g] & 0xff, gmask = masks[g] >> 8;
        masks[g] = 0;
        if (__builtin_popcount(static_cast<unsigned>(mask)) < 2) continue;
        if (!is_cell(mask) || !is_cell(gmask)) bad.push_back(g);
      }
      std::sort(bad.begin(), bad.end());
      for (std::uint32_t g : bad) out.emplace_back(HexId(h), HexId(g));
    }
  });
  std::vector<std::pair<HexId, HexId>> out;
  for (const auto& f : found) out.insert(out.end(), f.begin(), f.end());
  return out;
}

std::size_t score(const LinkDefect& d) {
  return d.over_shared_edges + d.pinched_vertices + d.corner_doublets + (d.split_link ? 1 : 0);
}
std::size_t score(const LinkReport& r) {
  std::size_t s = r.improper_pairs.size();
  for (const LinkDefect& d : r.defects) s += score(d);
  return s;
}

/// Defect links of every node (with candidate shrink sets when asked); `adj` is m's adjacency.
std::vector<NodeLink> defect_links(const HexMesh& m, const MeshAdjacency& adj, bool want_candidates) {
  // in parallel blocks of nodes, each block's defects in node order, the blocks in order
  constexpr std::size_t kGrain = 8192;
  const std::size_t nn = m.num_nodes(), nb = (nn + kGrain - 1) / kGrain;
  std::vector<std::vector<NodeLink>> found(nb);
  parallel::for_each(nb, 1, [&](std::size_t b) {
    NodeLink L;
    for (std::size_t i = b * kGrain; i < std::min(nn, (b + 1) * kGrain); ++i) {
      const NodeId v(i);
      if (adj.uses(v).empty() || surely_sphere(m.hexes().raw(), adj.uses(v))) continue;
      analyse(m, adj, v, L, want_candidates);
      if (!L.defect.hexes.empty()) found[b].push_back(L);
    }
  });
  std::vector<NodeLink> out;
  for (auto& f : found)
    for (NodeLink& L : f) out.push_back(std::move(L));
  return out;
}

}  // namespace

std::string LinkReport::to_string() const {
  if (empty()) return "every node link is a sphere or a disk, every two hexes meet properly";
  std::string s = fmt::format("{} node{} with a non-manifold link, {} hex pair{} meeting improperly (",
                              defects.size(), defects.size() == 1 ? "" : "s", improper_pairs.size(),
                              improper_pairs.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < defects.size() && i < 8; ++i) {
    const LinkDefect& d = defects[i];
    std::vector<std::string> parts;
    if (d.over_shared_edges) parts.push_back(fmt::format("{} face doublet edge{}", d.over_shared_edges, d.over_shared_edges == 1 ? "" : "s"));
    if (d.corner_doublets) parts.push_back(fmt::format("{} corner doublet{}", d.corner_doublets, d.corner_doublets == 1 ? "" : "s"));
    if (d.pinched_vertices) parts.push_back(fmt::format("{} merged edge{}", d.pinched_vertices, d.pinched_vertices == 1 ? "" : "s"));
    if (d.split_link) parts.push_back("split link");
    s += fmt::format("{}node {}: {}", i ? "; " : "", d.node.v, fmt::join(parts, ", "));
  }
  if (defects.size() > 8) s += "; ...";
  for (std::size_t i = 0; i < improper_pairs.size() && i < 4; ++i)
    s += fmt::format("{}hexes {} and {}", i || !defects.empty() ? "; " : "", improper_pairs[i].first.v,
                     improper_pairs[i].second.v);
  if (improper_pairs.size() > 4) s += "; ...";
  return s + ")";
}

LinkReport find_link_defects(const HexMesh& m) {
  LinkReport r;
  const MeshAdjacency adj(m);
  for (NodeLink& L : defect_links(m, adj, false)) r.defects.push_back(std::move(L.defect));
  r.improper_pairs = improper_pairs(m, adj);
  return r;
}

LinkRepairResult repair_link_defects(HexMesh& m, const LinkRepairOptions& opt) {
  return repair_link_defects(m, MeshAdjacency(m), opt);
}

LinkRepairResult repair_link_defects(HexMesh& m, const MeshAdjacency& adj0, const LinkRepairOptions& opt) {
  LinkRepairResult res;
  std::vector<NodeLink> links = defect_links(m, adj0, true);
  std::vector<std::pair<HexId, HexId>> improper = improper_pairs(m, adj0);
  auto count = [&] {
    std::size_t c = improper.size();
    for (const NodeLink& L : links) c += score(L.defect);
    return c;
  };
  res.defects_before = count();
  PillowOptions po;
  po.smooth = false;
  while ((!links.empty() || !improper.empty()) && static_cast<int>(res.pillows) < opt.max_pillows) {
    std::vector<std::vector<std::uint32_t>> cands;
    for (const NodeLink& L : links) cands.insert(cands.end(), L.candidates.begin(), L.candidates.end());
    for (const auto& [a, b] : improper) {
      cands.push_back({a.v});
      cands.push_back({b.v});
      cands.push_back({a.v, b.v});
    }
    std::sort(cands.begin(), cands.end());
    cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
    const std::size_t current = count();
    std::size_t best_defects = current, best_new = 0;
    std::optional<HexMesh> best;
    std::vector<std::uint32_t> best_set;
    for (const auto& c : cands) {
      HexMesh trial = m;
      std::vector<HexId> s;
      for (std::uint32_t h : c) s.push_back(HexId(h));
      PillowResult pr = pillow(trial, s, po);
      if (pr.status.failed() || !check_valid(trial).empty()) continue;
      const LinkReport rep = find_link_defects(trial);
      const std::size_t d = score(rep);
      log::debug("primal", "link repair candidate {}: {}", fmt::join(c, " "), rep.to_string());
      if (d < best_defects || (best && d == best_defects && pr.new_hexes < best_new)) {
        best_defects = d;
        best_new = pr.new_hexes;
        best = std::move(trial);
        best_set = c;
      }
    }
    if (!best) break;
    const std::size_t nh = m.num_hexes(), nn = m.num_nodes();
    m = std::move(*best);
    ++res.pillows;
    res.new_hexes += m.num_hexes() - nh;
    res.new_nodes += m.num_nodes() - nn;
    res.messages.push_back(fmt::format("pillowed hexes {} ({} new hexes): link defects {} -> {}",
                                       fmt::join(best_set, " "), m.num_hexes() - nh, current, best_defects));
    log::debug("primal", "link repair: {}", res.messages.back());
    const MeshAdjacency adj(m);
    links = defect_links(m, adj, true);
    improper = improper_pairs(m, adj);
  }
  res.defects_after = count();
  if (res.defects_before > 0)
    log::info("primal", "link repair: {} -> {} connectivity defects, {} local pillows, {} new hexes",
              res.defects_before, res.defects_after, res.pillows, res.new_hexes);
  return res;
}

}  // namespace hexloom::primal

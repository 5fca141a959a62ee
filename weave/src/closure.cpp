/// @file closure.cpp
/// Constructive cavity closure by loop contraction and sheet re-insertion (see closure.hpp).
#include "hexloom/weave/closure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "hexloom/core/phases.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "keys.hpp"

namespace hexloom::weave {

namespace {

using U = std::uint32_t;
constexpr U kNo = 0xffffffffu;

std::uint64_t directed(U a, U b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

/// Local indices 0, 1, ... of the nodes of a quad surface in the order of their first use, through a scratch array
/// indexed by node id (per thread, cleared after use): where the nodes' order does not matter this replaces sorting
/// the node ids (the search builds, hashes and checks every child surface; the sorts were a third of its time).
/// One at a time per thread.
class LocalNodes {
 public:
  explicit LocalNodes(const std::vector<CavityQuad>& qs) {
    if (busy()) throw std::logic_error("LocalNodes: one at a time");
    busy() = true;
    corner_.resize(qs.size() * 4);
    for (std::size_t i = 0; i < corner_.size(); ++i) {
      const U v = qs[i / 4][i % 4];
      U& s = slot(v);
      if (s == kNo) {
        s = static_cast<U>(ids_.size());
        ids_.push_back(v);
      }
      corner_[i] = s;
    }
  }
  ~LocalNodes() {
    for (U v : ids_) slot(v) = kNo;
    busy() = false;
  }
  LocalNodes(const LocalNodes&) = delete;
  LocalNodes& operator=(const LocalNodes&) = delete;
  std::size_t size() const { return ids_.size(); }
  U id(U local) const { return ids_[local]; }
  /// The local index of corner k of quad q.
  U at(std::size_t q, std::size_t k) const { return corner_[q * 4 + k]; }

 private:
  /// The scratch entry of node v: cavity nodes and the closure's new nodes are below 2^30, the search's own start at
  /// 2^30 + (the cavity's first new node): two arrays, each about as long as the front has nodes.
  static U& slot(U v) {
    struct Scratch {
      std::vector<U> low, high;
      std::unordered_map<U, U> rest;  // (ids beyond both: not made by the search; kept correct all the same)
    };
    thread_local Scratch sc;
    constexpr U kHigh = 1u << 30, kMax = 1u << 26;
    std::vector<U>& a = v < kHigh ? sc.low : sc.high;
    const U i = v < kHigh ? v : v - kHigh;
    if (i >= kMax) return sc.rest.try_emplace(v, kNo).first->second;
    if (i >= a.size()) a.resize(std::max<std::size_t>(std::size_t{i} + 1, 2 * a.size()), kNo);
    return a[i];
  }
  static bool& busy() {
    thread_local bool b = false;
    return b;
  }
  std::vector<U> ids_, corner_;
};

/// Directed-edge adjacency of a quad surface: neighbour quad and its local edge across every quad edge.
struct Adjacency {
  std::vector<std::array<U, 4>> nb;  ///< nb[q][k]: quad across edge k (nodes k, k+1) of q, kNo if open
  std::vector<std::array<U, 4>> nbk; ///< local edge index in that quad
  std::string error;

  explicit Adjacency(const std::vector<CavityQuad>& qs) {
    if (!by_node(qs)) by_sorted_edges(qs);
  }

 private:
  /// Each node's outgoing edges (CSR over LocalNodes), the twin of edge a -> b found among b's: false (nothing kept)
  /// when an edge is used twice in one direction or is open, for by_sorted_edges to build it and name the first such
  /// edge as before. On a valid surface the twins are unique, so both give the same nb and nbk.
  bool by_node(const std::vector<CavityQuad>& qs) {
    const LocalNodes ln(qs);
    std::vector<U> off(ln.size() + 1, 0), out(qs.size() * 4), to(qs.size() * 4);
    for (std::size_t i = 0; i < out.size(); ++i) ++off[ln.at(i / 4, i % 4) + 1];
    for (std::size_t v = 0; v < ln.size(); ++v) off[v + 1] += off[v];
    {
      std::vector<U> fill(off.begin(), off.end() - 1);
      for (std::size_t i = 0; i < out.size(); ++i) {
        const U a = ln.at(i / 4, i % 4), slot = fill[a]++;
        out[slot] = static_cast<U>(i);                // the directed edge: quad i / 4, local edge i % 4
        to[slot] = ln.at(i / 4, (i % 4 + 1) % 4);  // its end
      }
    }
    for (std::size_t v = 0; v < ln.size(); ++v)
      for (U x = off[v]; x < off[v + 1]; ++x)
        for (U y = off[v]; y < x; ++y)
          if (to[x] == to[y]) return false;  // used twice in the same direction
    nb.assign(qs.size(), {kNo, kNo, kNo, kNo});
    nbk = nb;
    for (U q = 0; q < qs.size(); ++q)
      for (U k = 0; k < 4; ++k) {
        const U a = ln.at(q, k), b = ln.at(q, (k + 1) % 4);
        U twin = kNo;
        for (U x = off[b]; x < off[b + 1] && twin == kNo; ++x)
          if (to[x] == a) twin = out[x];
        if (twin == kNo) return false;  // open
        nb[q][k] = twin / 4;
        nbk[q][k] = twin % 4;
      }
    return true;
  }

  void by_sorted_edges(const std::vector<CavityQuad>& qs) {
    // sorted directed edges (the search builds many small surfaces: a sorted vector beats a hash map here)
    std::vector<std::pair<std::uint64_t, U>> de;
    de.reserve(qs.size() * 4);
    for (U q = 0; q < qs.size(); ++q)
      for (U k = 0; k < 4; ++k) de.push_back({directed(qs[q][k], qs[q][(k + 1) % 4]), q * 4 + k});
    std::sort(de.begin(), de.end());
    for (std::size_t i = 1; i < de.size() && error.empty(); ++i)
      if (de[i].first == de[i - 1].first)
        error = fmt::format("edge {}-{} is used twice in the same direction (not oriented or not manifold)",
                            de[i].first >> 32, de[i].first & 0xffffffffu);
    nb.assign(qs.size(), {kNo, kNo, kNo, kNo});
    nbk = nb;
    for (U q = 0; q < qs.size(); ++q)
      for (U k = 0; k < 4; ++k) {
        const std::uint64_t want = directed(qs[q][(k + 1) % 4], qs[q][k]);
        auto it = std::lower_bound(de.begin(), de.end(), std::pair<std::uint64_t, U>{want, 0});
        if (it == de.end() || it->first != want) {
          if (error.empty()) error = fmt::format("edge {}-{} is open", qs[q][k], qs[q][(k + 1) % 4]);
          continue;
        }
        nb[q][k] = it->second / 4;
        nbk[q][k] = it->second % 4;
      }
  }
};

/// A simple dual loop: quads in order with their entry edge; rails a (left) and b (right) node sequences.
struct LoopCut {
  std::vector<U> quads, entry;
  std::vector<U> rail_a, rail_b;
  std::vector<U> side_a, side_b;  ///< quads on either side
  bool flipped = false;           ///< rails and sides swapped (side a borders rail a either way)

  void flip() {
    std::swap(side_a, side_b);
    std::swap(rail_a, rail_b);
    flipped = !flipped;
  }
};

/// Quads on either side of the loop's ring (flood fill from the quads across each rail); false if the rails do
/// not separate the surface into two non-empty parts.
bool split_sides(const std::vector<CavityQuad>& qs, const Adjacency& adj, LoopCut& L) {
  L.side_a.clear();
  L.side_b.clear();
  std::vector<char> mark(qs.size(), 0);
  for (U r : L.quads) mark[r] = 3;
  bool ok = true;
  for (int side = 1; side <= 2 && ok; ++side) {
    std::vector<U> stack;
    for (std::size_t i = 0; i < L.quads.size(); ++i) {
      U rq = L.quads[i], k = side == 1 ? (L.entry[i] + 1) % 4 : (L.entry[i] + 3) % 4;
      U s = adj.nb[rq][k];
      if (s == kNo) return false;
      if (mark[s] == 0) {
        mark[s] = static_cast<char>(side);
        stack.push_back(s);
      } else if (mark[s] != side) {
        ok = false;
      }
    }
    while (!stack.empty() && ok) {
      U s = stack.back();
      stack.pop_back();
      (side == 1 ? L.side_a : L.side_b).push_back(s);
      for (U k = 0; k < 4; ++k) {
        U t = adj.nb[s][k];
        if (t == kNo) return false;
        if (mark[t] == 0) {
          mark[t] = static_cast<char>(side);
          stack.push_back(t);
        } else if (mark[t] != side && mark[t] != 3) {
          ok = false;
        }
      }
    }
  }
  if (L.flipped) std::swap(L.side_a, L.side_b);
  return ok && !L.side_a.empty() && !L.side_b.empty() &&
         L.side_a.size() + L.side_b.size() + L.quads.size() == qs.size();
}

/// Number of quads that some dual loop of S passes twice (self-intersections of the loops): a cube has none.
std::size_t self_crossings(const std::vector<CavityQuad>& qs, const Adjacency& adj) {
  std::vector<U> loop_of(qs.size() * 2, kNo);
  U id = 0;
  std::size_t out = 0;
  for (U q0 = 0; q0 < qs.size(); ++q0)
    for (U d = 0; d < 2; ++d) {
      if (loop_of[q0 * 2 + d] != kNo) continue;
      U q = q0, e = d;
      for (std::size_t guard = 0; guard <= 2 * qs.size(); ++guard) {
        loop_of[q * 2 + e % 2] = id;
        U x = (e + 2) % 4, nq = adj.nb[q][x], ne = adj.nbk[q][x];
        if (nq == kNo || loop_of[nq * 2 + ne % 2] != kNo) break;
        q = nq;
        e = ne;
      }
      ++id;
    }
  for (U q = 0; q < qs.size(); ++q) out += loop_of[q * 2] == loop_of[q * 2 + 1] ? 1 : 0;
  return out;
}

std::vector<LoopCut> simple_even_loops(const std::vector<CavityQuad>& qs, const Adjacency& adj) {
  std::vector<LoopCut> out;
  std::vector<std::array<char, 2>> seen(qs.size(), {0, 0});
  for (U q0 = 0; q0 < qs.size(); ++q0)
    for (U d = 0; d < 2; ++d) {
      if (seen[q0][d]) continue;
      LoopCut L;
      bool simple = true;
      U q = q0, e = d;
      std::unordered_set<U> inloop;
      while (true) {
        seen[q][e % 2] = 1;
        if (!inloop.insert(q).second) simple = false;  // through a quad twice: self-intersecting
        L.quads.push_back(q);
        L.entry.push_back(e);
        L.rail_a.push_back(qs[q][(e + 1) % 4]);
        L.rail_b.push_back(qs[q][e]);
        U x = (e + 2) % 4;
        U nq = adj.nb[q][x], ne = adj.nbk[q][x];
        if (nq == kNo) {
          simple = false;
          break;
        }
        if (nq == q0 && ne == d) break;
        if (seen[nq][ne % 2]) {  // cannot happen on a consistent surface; be safe
          simple = false;
          break;
        }
        q = nq;
        e = ne;
      }
      if (!simple || L.quads.size() % 2 != 0) continue;
      // rails: simple and disjoint
      std::unordered_set<U> ra(L.rail_a.begin(), L.rail_a.end()), rb(L.rail_b.begin(), L.rail_b.end());
      if (ra.size() != L.rail_a.size() || rb.size() != L.rail_b.size()) continue;
      bool disjoint = true;
      for (U v : L.rail_a) disjoint = disjoint && !rb.count(v);
      if (!disjoint) continue;
      if (!split_sides(qs, adj, L)) continue;
      out.push_back(std::move(L));
    }
  return out;
}

bool is_cube(const std::vector<CavityQuad>& qs) {
  if (qs.size() != 6) return false;
  std::unordered_set<U> n;
  for (const auto& q : qs) n.insert(q.begin(), q.end());
  return n.size() == 8;
}

/// The single hex bounded by a cube surface (validated: 6 quads, 8 nodes, each of valence 3).
CavityHex cube_hex(const std::vector<CavityQuad>& qs) {
  std::unordered_map<U, std::vector<U>> nbr;
  for (const auto& q : qs)
    for (int k = 0; k < 4; ++k) {
      auto& l = nbr[q[k]];
      U w = q[(k + 1) % 4];
      if (std::find(l.begin(), l.end(), w) == l.end()) l.push_back(w);
      auto& m = nbr[w];
      if (std::find(m.begin(), m.end(), q[k]) == m.end()) m.push_back(q[k]);
    }
  const CavityQuad& b = qs[0];
  CavityHex h{};
  const U bottom[4] = {b[0], b[3], b[2], b[1]};  // normal into the hex
  for (int k = 0; k < 4; ++k) {
    h[k] = bottom[k];
    for (U w : nbr[bottom[k]])
      if (std::find(b.begin(), b.end(), w) == b.end()) h[k + 4] = w;
  }
  return h;
}

/// The surface left by contracting loop L of S: the ring removed, rail b identified with rail a, and the nodes
/// inside side b replaced by fresh copies (ids from `ids`). `pillow` gets the sheet that re-inserts the loop: one
/// hex per side-b quad between the parent's quad (outside) and its copy in the child (inside); `made` lists each
/// copy with the node it copies.
std::vector<CavityQuad> contracted(const std::vector<CavityQuad>& S, const LoopCut& L, U& ids,
                                   std::vector<CavityHex>& pillow, std::vector<std::pair<U, U>>& made) {
  std::unordered_map<U, U> inner;
  for (std::size_t i = 0; i < L.rail_b.size(); ++i) inner[L.rail_b[i]] = L.rail_a[i];
  std::vector<CavityQuad> S2;
  S2.reserve(L.side_a.size() + L.side_b.size());
  for (U q : L.side_a) S2.push_back(S[q]);
  pillow.clear();
  made.clear();
  for (U q : L.side_b) {
    CavityQuad m = S[q];
    CavityHex h{};
    for (int c = 0; c < 4; ++c) {
      auto [it, fresh] = inner.emplace(m[c], ids);
      if (fresh) made.push_back({ids++, m[c]});
      h[c] = it->second;
      h[c + 4] = m[c];
      m[c] = it->second;
    }
    pillow.push_back(h);
    S2.push_back(m);
  }
  return S2;
}

/// Number of distinct edge neighbours of every node of S.
std::unordered_map<U, int> valences(const std::vector<CavityQuad>& S) {
  std::unordered_map<U, int> val;
  for (const auto& q : S)
    for (U v : q) ++val[v];  // faces at v = valence on a closed manifold quad surface
  return val;
}

/// What makes `qs` (with its adjacency `adj`) not a closed, oriented, simple quad sphere; empty when it is one.
std::string surface_problem(const std::vector<CavityQuad>& qs, const Adjacency& adj) {
  if (qs.size() < 6) return fmt::format("{} quads (a closed quad sphere has at least 6)", qs.size());
  if (qs.size() % 2) return fmt::format("odd number of quads ({})", qs.size());
  for (const auto& q : qs)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        if (q[i] == q[j]) return fmt::format("a quad repeats node {}", q[i]);
  if (!adj.error.empty()) return adj.error;
  for (U q = 0; q < qs.size(); ++q)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        if (adj.nb[q][i] == adj.nb[q][j]) return fmt::format("two quads share two edges (at node {})", qs[q][i]);
  // node valence (distinct neighbours) and Euler characteristic of one connected component
  const std::size_t edges = qs.size() * 2;  // each undirected edge appears both ways (closed)
  std::size_t nodes = 0;
  bool low = false;  // a node of valence below 3: found again in node order below, to name the first
  {
    const LocalNodes ln(qs);
    std::vector<U> out(ln.size(), 0);
    for (std::size_t i = 0; i < qs.size() * 4; ++i) ++out[ln.at(i / 4, i % 4)];
    nodes = ln.size();
    for (U d : out) low = low || d < 3;
  }
  if (low) {
    std::vector<std::pair<U, U>> dir;  // directed edges
    dir.reserve(qs.size() * 4);
    for (const auto& q : qs)
      for (int k = 0; k < 4; ++k) dir.push_back({q[k], q[(k + 1) % 4]});
    std::sort(dir.begin(), dir.end());
    for (std::size_t i = 0; i < dir.size();) {
      std::size_t j = i;
      while (j < dir.size() && dir[j].first == dir[i].first) ++j;
      if (j - i < 3) return fmt::format("node {} has valence {}", dir[i].first, j - i);
      i = j;
    }
  }
  const long euler = static_cast<long>(nodes) - static_cast<long>(edges) + static_cast<long>(qs.size());
  if (euler != 2) return fmt::format("Euler characteristic {} (not a sphere)", euler);
  std::vector<char> reached(qs.size(), 0);
  std::vector<U> stack{0};
  reached[0] = 1;
  std::size_t count = 0;
  while (!stack.empty()) {
    U s = stack.back();
    stack.pop_back();
    ++count;
    for (U t : adj.nb[s])
      if (!reached[t]) {
        reached[t] = 1;
        stack.push_back(t);
      }
  }
  if (count != qs.size()) return "not connected";
  return {};
}

/// Weisfeiler-Lehman hash of a quad surface's node graph: equal for isomorphic surfaces (collisions are possible
/// and only make the search skip a state).
std::uint64_t surface_hash(const std::vector<CavityQuad>& S, U fixed_below) {
  // (the nodes' local order does not change the hash: every step below is symmetric in it)
  const LocalNodes ln(S);
  const std::size_t nn = ln.size();
  // the directed edges as one array per node (CSR): node i's successors are nbr[off[i] .. off[i+1])
  std::vector<U> off(nn + 1, 0), nbr(S.size() * 4);
  for (std::size_t i = 0; i < nbr.size(); ++i) ++off[ln.at(i / 4, i % 4) + 1];
  for (std::size_t i = 0; i < nn; ++i) off[i + 1] += off[i];
  {
    std::vector<U> fill(off.begin(), off.end() - 1);
    for (std::size_t i = 0; i < nbr.size(); ++i) nbr[fill[ln.at(i / 4, i % 4)]++] = ln.at(i / 4, (i % 4 + 1) % 4);
  }
  std::vector<std::uint64_t> c(nn), c2(nn);
  for (std::size_t i = 0; i < nn; ++i)
    c[i] = 2 * (off[i + 1] - off[i]) + (ln.id(static_cast<U>(i)) < fixed_below ? 1 : 0);  // cavity nodes differ
  auto mix = [](std::uint64_t h, std::uint64_t x) {
    h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  };
  std::vector<std::uint64_t> l;
  for (int round = 0; round < 4; ++round) {
    for (std::size_t v = 0; v < c.size(); ++v) {
      l.clear();
      for (U k = off[v]; k < off[v + 1]; ++k) l.push_back(c[nbr[k]]);
      std::sort(l.begin(), l.end());
      std::uint64_t h = mix(0x51ed27ull, c[v]);
      for (auto x : l) h = mix(h, x);
      c2[v] = h;
    }
    std::swap(c, c2);
  }
  std::sort(c.begin(), c.end());
  std::uint64_t h = S.size();
  for (auto x : c) h = mix(h, x);
  return h;
}

/// One step of the search: how the child surface was obtained from its parent. Every step but a seam adds
/// hexes outside the child surface (so the fill is the hexes of the path plus the final cube); a seam identifies
/// nodes of the hexes added before it.
struct Step {
  enum Kind : std::uint8_t { Contract, Glue, Seam } kind = Contract;
  std::vector<CavityHex> hexes;       ///< Contract: the pillow of side b; Glue: the glued hex (search ids)
  std::vector<std::pair<U, U>> made;  ///< new node, the node it is a copy of
  std::vector<std::pair<U, U>> merge; ///< Seam: removed node, the node it is identified with
};

struct State {
  std::vector<CavityQuad> S;
  int parent = -1;
  Step step;
  int depth = 0;
};

/// Whether `hexes` (all hexes outside surface S so far, seams applied) form a valid complex with S: distinct
/// nodes per hex, no face in more than two of {hexes, S, the outside of the cavity (root quads)}, no two hexes
/// sharing two faces (`outside[i]`: the hex behind root quad i, if any, counts too), every two hexes meeting in a
/// node, an edge or a face of both, no two faces sharing two edges. Seams identify nodes, so two faces that were apart can become one.
bool complex_ok(const std::vector<CavityHex>& hexes, const std::vector<CavityQuad>& S,
                const std::vector<CavityQuad>& root, const std::vector<std::uint32_t>& outside) {
  constexpr U kMark = kNo;  // a use that is no hex: a quad of S, or a root quad with nothing behind it
  struct Use {
    std::array<U, 4> key;  ///< sorted nodes
    U user;                ///< hexes of the path 0.., woven hexes 2^31 + id, kMark
    std::array<U, 4> cyc;  ///< nodes in cyclic order
    bool operator<(const Use& o) const { return key != o.key ? key < o.key : user < o.user; }
  };
  std::vector<Use> uses;
  uses.reserve(root.size() + S.size() + 6 * hexes.size());
  for (std::size_t i = 0; i < root.size(); ++i)
    uses.push_back({face_key(root[i]),
                    i < outside.size() && outside[i] != kNo ? (1u << 31) | outside[i] : kMark, root[i]});
  for (const auto& q : S) uses.push_back({face_key(q), kMark, q});
  for (U h = 0; h < hexes.size(); ++h) {
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (hexes[h][i] == hexes[h][j]) return false;
    for (const auto& fn : hexdesc::face_nodes) {
      std::array<U, 4> c{hexes[h][fn[0]], hexes[h][fn[1]], hexes[h][fn[2]], hexes[h][fn[3]]};
      uses.push_back({face_key(c), h, c});
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<std::uint64_t> pairs;
  std::vector<std::pair<std::uint64_t, U>> edge_face;  // (edge, 4 x distinct face + its edge)
  U nf = 0;
  for (std::size_t i = 0; i < uses.size(); ++nf) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i > 2) return false;
    if (j - i == 2 && uses[i].user != kMark && uses[i + 1].user != kMark)
      pairs.push_back(detail::pair_key(uses[i].user, uses[i + 1].user));
    for (U k = 0; k < 4; ++k)
      edge_face.push_back({detail::pair_key(uses[i].cyc[k], uses[i].cyc[(k + 1) % 4]), nf * 4 + k});
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  if (std::adjacent_find(pairs.begin(), pairs.end()) != pairs.end()) return false;  // two hexes share two faces
  // The two checks below visit, for each element, the others that share a node (or an edge) with it through the runs
  // of a sorted (key, element) list, with a stamp per element, instead of listing every pair and sorting the list:
  // the same pairs, each checked once. [run_begin[x], run_end[x]) is the run of entry x's key.
  auto runs = [](const auto& sorted, std::vector<U>& run_begin, std::vector<U>& run_end) {
    for (std::size_t i = 0; i < sorted.size();) {
      std::size_t j = i;
      while (j < sorted.size() && sorted[j].first == sorted[i].first) ++j;
      for (std::size_t x = i; x < j; ++x) {
        run_begin[sorted[x].second] = static_cast<U>(i);
        run_end[sorted[x].second] = static_cast<U>(j);
      }
      i = j;
    }
  };
  // every two hexes meet in one node, an edge of both or a face of both (anything else has no embedding)
  {
    std::vector<std::pair<U, U>> node_hex;  // (node, 8 x hex + corner)
    node_hex.reserve(hexes.size() * 8);
    for (U h = 0; h < hexes.size(); ++h)
      for (U c = 0; c < 8; ++c) node_hex.push_back({hexes[h][c], h * 8 + c});
    std::sort(node_hex.begin(), node_hex.end());
    std::vector<U> rb(node_hex.size()), re(node_hex.size()), seen(hexes.size(), kNo);
    runs(node_hex, rb, re);
    for (U h = 0; h < hexes.size(); ++h)
      for (U c = 0; c < 8; ++c)
        for (U x = rb[h * 8 + c]; x < re[h * 8 + c]; ++x) {
          const U g = node_hex[x].second / 8;
          if (g <= h || seen[g] == h) continue;
          seen[g] = h;
          if (!detail::hexes_meet_properly(hexes[h], hexes[g])) return false;
        }
  }
  // no two faces share two edges (a face's four edges are distinct: its nodes are, for hexes and quads alike)
  std::sort(edge_face.begin(), edge_face.end());
  std::vector<U> rb(edge_face.size()), re(edge_face.size()), seen(nf, kNo);
  runs(edge_face, rb, re);
  for (U f = 0; f < nf; ++f)
    for (U k = 0; k < 4; ++k)
      for (U x = rb[f * 4 + k]; x < re[f * 4 + k]; ++x) {
        const U g = edge_face[x].second / 4;
        if (g == f) continue;
        if (seen[g] == f) return false;
        seen[g] = f;
      }
  return true;
}

/// The hexes added on the path from the root to state `si`, then by `next` (a step not stored yet), with each
/// seam's identifications applied to the hexes added before it.
std::vector<CavityHex> path_hexes(const std::vector<State>& states, int si, const Step* next) {
  std::vector<CavityHex> out;
  std::unordered_map<U, U> merged;
  auto take = [&](const Step& st) {
    for (const auto& [gone, kept] : st.merge) merged[gone] = kept;
    for (CavityHex h : st.hexes) {
      for (U& v : h)
        for (auto it = merged.find(v); it != merged.end(); it = merged.find(v)) v = it->second;
      out.push_back(h);
    }
  };
  if (next) take(*next);
  for (int i = si; i >= 0; i = states[i].parent) take(states[i].step);
  return out;
}

/// The hexes of the path to one state (seams applied) with a node -> hex index and the state's quads, so that the
/// complex of each child can be checked near what the child's step changes instead of as a whole.
///
/// Why that is enough: the parent's complex passed complex_ok. A child changes it only where its step acts: the
/// parent quads it drops, the quads it adds, the hexes it adds and, for a seam, the hexes holding the two nodes it
/// identifies. Every violation the child can have that its parent had not (a face used three times, two hexes
/// sharing two faces, two hexes meeting improperly, two faces sharing two edges) pairs such a changed element
/// with one that shares a node of it in the set A of the changed elements' nodes (after the identification). So
/// the check of the hexes touching A, the root quads touching A and the child's quads touching A finds exactly the new
/// violations; a check of a subset never finds one that is not there. (The child's quads that do not touch A are left
/// out too: each is a quad of the parent that shares no node with a changed element.)
struct PathIndex {
  std::vector<CavityHex> hexes;            ///< the path's hexes, seams applied
  std::vector<std::pair<U, U>> by_node;    ///< (node, hex) sorted
  std::vector<CavityQuad> quads;           ///< the state's surface, sorted
  std::vector<U> mark;                     ///< scratch: hex stamps
  U stamp = 0;

  void reset(std::vector<CavityHex> path, const std::vector<CavityQuad>& S) {
    hexes = std::move(path);
    by_node.clear();
    by_node.reserve(hexes.size() * 8);
    for (U h = 0; h < hexes.size(); ++h)
      for (U v : hexes[h]) by_node.push_back({v, h});
    std::sort(by_node.begin(), by_node.end());
    quads = S;
    std::sort(quads.begin(), quads.end());
    mark.assign(hexes.size(), 0);
    stamp = 0;
  }

  /// complex_ok of the child reached from this state by `step` with surface `child`, checked near the change.
  bool child_ok(const std::vector<CavityQuad>& child, const Step& step, const std::vector<CavityQuad>& root,
                const std::vector<std::uint32_t>& outside) {
    std::vector<CavityQuad> cq = child;
    std::sort(cq.begin(), cq.end());
    std::vector<U> A;
    {
      // quads in one of the two surfaces only
      std::size_t i = 0, j = 0;
      auto take = [&](const CavityQuad& q) { A.insert(A.end(), q.begin(), q.end()); };
      while (i < quads.size() || j < cq.size()) {
        if (j == cq.size() || (i < quads.size() && quads[i] < cq[j])) take(quads[i++]);
        else if (i == quads.size() || cq[j] < quads[i]) take(cq[j++]);
        else ++i, ++j;
      }
    }
    for (const CavityHex& h : step.hexes) A.insert(A.end(), h.begin(), h.end());
    for (const auto& [gone, kept] : step.merge) {
      A.push_back(gone);
      A.push_back(kept);
    }
    std::sort(A.begin(), A.end());
    A.erase(std::unique(A.begin(), A.end()), A.end());
    auto resolve = [&](U v) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [gone, kept] : step.merge)
          if (v == gone) v = kept, changed = true;
      }
      return v;
    };
    if (++stamp == 0) {
      std::fill(mark.begin(), mark.end(), 0);
      stamp = 1;
    }
    std::vector<CavityHex> local;
    for (U v : A) {
      auto it = std::lower_bound(by_node.begin(), by_node.end(), std::pair<U, U>{v, 0});
      for (; it != by_node.end() && it->first == v; ++it) {
        if (mark[it->second] == stamp) continue;
        mark[it->second] = stamp;
        CavityHex h = hexes[it->second];
        for (U& x : h) x = resolve(x);
        local.push_back(h);
      }
    }
    for (CavityHex h : step.hexes) {
      for (U& x : h) x = resolve(x);
      local.push_back(h);
    }
    std::vector<CavityQuad> lroot;
    std::vector<std::uint32_t> lout;
    for (std::size_t i = 0; i < root.size(); ++i) {
      bool touches = false;
      for (U v : root[i]) touches = touches || std::binary_search(A.begin(), A.end(), v);
      if (!touches) continue;
      lroot.push_back(root[i]);
      lout.push_back(i < outside.size() ? outside[i] : kNo);
    }
    // the child's quads that touch A (a quad that does not shares no node with what the step changed)
    std::vector<CavityQuad> lchild;
    for (const CavityQuad& q : child) {
      bool touches = false;
      for (U v : q) touches = touches || std::binary_search(A.begin(), A.end(), v);
      if (touches) lchild.push_back(q);
    }
    return complex_ok(local, lchild, lroot, lout);
  }
};

/// Hex glued inside the cavity onto the three faces at valence-3 node v (a flip): the child surface has the
/// hex's other three faces (validated by the caller). False if the three faces do not form a hex corner.
bool corner_glue(const std::vector<CavityQuad>& S, U v, U vnew, std::vector<CavityQuad>& child, CavityHex& hex) {
  std::vector<CavityQuad> fan;  // the faces at v, rotated to start at v
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < S.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (S[i][k] == v) {
        fan.push_back({S[i][k], S[i][(k + 1) % 4], S[i][(k + 2) % 4], S[i][(k + 3) % 4]});
        at.push_back(i);
      }
  if (fan.size() != 3) return false;
  // hex faces at local node 0 (outward): 4 = (0,3,2,1), 0 = (0,1,5,4), 3 = (0,4,7,3)
  CavityHex h{};
  h[0] = v;
  h[3] = fan[0][1];
  h[2] = fan[0][2];
  h[1] = fan[0][3];
  int f0 = -1, f3 = -1;
  for (int j = 1; j < 3; ++j) {
    if (fan[j][1] == h[1]) f0 = j;
    if (fan[j][3] == h[3]) f3 = j;
  }
  if (f0 < 0 || f3 < 0 || f0 == f3) return false;
  h[5] = fan[f0][2];
  h[4] = fan[f0][3];
  if (fan[f3][1] != h[4]) return false;
  h[7] = fan[f3][2];
  h[6] = vnew;
  child.clear();
  for (std::size_t i = 0; i < S.size(); ++i)
    if (std::find(at.begin(), at.end(), i) == at.end()) child.push_back(S[i]);
  for (int f : {1, 2, 5}) {
    const auto& fn = hexdesc::face_nodes[f];
    child.push_back({h[fn[0]], h[fn[3]], h[fn[2]], h[fn[1]]});  // pointing into the hex: away from the cavity
  }
  hex = h;
  return true;
}

/// Hex glued inside the cavity onto one face (quads[i]) or two faces sharing an edge (quads[i], quads[j]); the
/// child surface has the hex's other faces (validated by the caller). False if the two quads share no edge.
bool face_glue(const std::vector<CavityQuad>& S, std::size_t i, std::size_t j, U& ids, std::vector<CavityQuad>& child,
               Step& step) {
  CavityHex h{};
  std::vector<int> keep;  // hex faces that go to the child surface
  if (j == static_cast<std::size_t>(-1)) {
    const CavityQuad& a = S[i];
    h = {a[0], a[3], a[2], a[1], ids, ids + 1, ids + 2, ids + 3};
    for (int k = 0; k < 4; ++k) step.made.push_back({h[k + 4], h[k]});
    ids += 4;
    keep = {0, 1, 2, 3, 5};
  } else {
    // a = hex face 4 (0,3,2,1) ends with the directed edge 1->0; b = hex face 0 (0,1,5,4) starts with 0->1
    const CavityQuad& a = S[i];
    const CavityQuad& b = S[j];
    int ka = -1, kb = -1;
    for (int x = 0; x < 4; ++x)
      for (int y = 0; y < 4; ++y)
        if (a[x] == b[(y + 1) % 4] && a[(x + 1) % 4] == b[y]) ka = x, kb = y;
    if (ka < 0) return false;
    // a's edge ka is (a[ka] -> a[ka+1]) = (h1 -> h0); b's edge kb is (b[kb] -> b[kb+1]) = (h0 -> h1)
    h[1] = a[ka];
    h[0] = a[(ka + 1) % 4];
    h[3] = a[(ka + 2) % 4];
    h[2] = a[(ka + 3) % 4];
    h[5] = b[(kb + 2) % 4];
    h[4] = b[(kb + 3) % 4];
    h[6] = ids;
    h[7] = ids + 1;
    step.made = {{h[6], h[2]}, {h[7], h[3]}};
    ids += 2;
    keep = {1, 2, 3, 5};
  }
  child.clear();
  for (std::size_t k = 0; k < S.size(); ++k)
    if (k != i && k != j) child.push_back(S[k]);
  for (int f : keep) {
    const auto& fn = hexdesc::face_nodes[f];
    child.push_back({h[fn[0]], h[fn[3]], h[fn[2]], h[fn[1]]});  // pointing into the hex: away from the cavity
  }
  step.kind = Step::Glue;
  step.hexes = {h};
  return true;
}

/// Seam of the two quads across edge k of quad i (the paper's seam, done on faces of hexes the search glued):
/// f = (u, v, a, b) and g = (v, u, c, d) are folded onto each other along u-v, so a = d and b = c, and both leave
/// the surface (they become one interior face of the two hexes behind them). A pair of two cavity nodes (ids
/// below `fixed_below`) is never identified: the cavity surface itself cannot change. Unlike a glued hex, a seam
/// reconnects the dual loops through f and g, which is what a loop that crosses itself needs.
bool seam(const std::vector<CavityQuad>& S, const Adjacency& adj, std::size_t i, int k, U fixed_below,
          std::vector<CavityQuad>& child, Step& step) {
  const std::size_t j = adj.nb[i][k];
  if (j == kNo || j == i) return false;
  const CavityQuad& f = S[i];
  const CavityQuad& g = S[j];
  const int kg = static_cast<int>(adj.nbk[i][k]);
  const U a = f[(k + 2) % 4], b = f[(k + 3) % 4];  // f = (u, v, a, b) with u = f[k], v = f[k+1]
  const U c = g[(kg + 2) % 4], d = g[(kg + 3) % 4];  // g = (v, u, c, d)
  step.merge.clear();
  for (auto [x, y] : {std::pair{a, d}, std::pair{b, c}}) {
    if (x == y) return false;
    const bool fx = x < fixed_below, fy = y < fixed_below;
    if (fx && fy) return false;
    if (fx || (!fy && x < y)) step.merge.push_back({y, x});  // y removed, x kept
    else step.merge.push_back({x, y});
  }
  if (step.merge[0].first == step.merge[1].first || step.merge[0].first == step.merge[1].second) return false;
  child.clear();
  for (std::size_t q = 0; q < S.size(); ++q) {
    if (q == i || q == j) continue;
    CavityQuad m = S[q];
    for (U& v : m)
      for (auto [gone, kept] : step.merge)
        if (v == gone) v = kept;
    child.push_back(m);
  }
  step.kind = Step::Seam;
  return true;
}

struct Search {
  const CavityFillOptions& opts;
  const std::vector<std::uint32_t>& outside;  ///< hex behind each cavity quad (kNo: none)
  U search_ids;  ///< ids of nodes made by corner glues during the search
  U fixed_below; ///< ids below this are nodes of the cavity surface
  std::vector<State> states;
  std::size_t examined = 0;
  std::size_t rejected = 0;  ///< complete fills refused by the acceptance test
  std::string last_reason;
  bool budget_hit = false;  ///< stopped at opts.budget or opts.max_seconds
  std::size_t mismatches = 0;  ///< CavityFillOptions::verify_local_checks
  Timer clock{};

  /// Best-first search from S0 down to a cube; returns the state index of a cube accepted by `done`, or -1.
  int run(const std::vector<CavityQuad>& S0, const std::function<bool(int)>& done) {
    using Key = std::pair<std::size_t, std::size_t>;  // (quads, order of discovery)
    std::vector<std::pair<Key, int>> heap;
    auto cmp = [](const auto& x, const auto& y) { return x.first > y.first; };
    std::unordered_set<std::uint64_t> seen;
    states.push_back({S0, -1, {}, 0});
    seen.insert(surface_hash(S0, fixed_below));
    heap.push_back({{S0.size(), 0}, 0});
    std::size_t order = 0;
    PathIndex index;  // the hexes of the state being expanded
    // A child surface that is valid goes on the heap unless an isomorphic one was seen (cubes always: they are other
    // fills). @return whether the child is a valid surface.
    auto offer = [&](State&& st) {
      if (st.S.size() > opts.max_quads) return false;
      const std::uint64_t h = surface_hash(st.S, fixed_below);
      const bool again = seen.count(h) && !is_cube(st.S);
      // (a contraction's answer must say whether the surface is valid, seen or not: it decides the other moves)
      if (again && st.step.kind != Step::Contract) return true;
      Adjacency a(st.S);
      if (!surface_problem(st.S, a).empty()) return false;
      if (again) return true;
      const bool ok = index.child_ok(st.S, st.step, S0, outside);
      if (opts.verify_local_checks && ok != complex_ok(path_hexes(states, st.parent, &st.step), st.S, S0, outside))
        ++mismatches;
      if (!ok) return false;
      seen.insert(h);
      const std::size_t key = st.S.size() + 4 * self_crossings(st.S, a);
      states.push_back(std::move(st));
      heap.push_back({{key, ++order}, static_cast<int>(states.size() - 1)});
      std::push_heap(heap.begin(), heap.end(), cmp);
      return true;
    };
    // progress: the smallest key popped so far and when it was reached (CavityFillOptions::stop_without_progress)
    std::size_t best_key = ~std::size_t{0}, best_at = 0, best_quads = 0;
    phases::Progress progress("weave/closure");
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), cmp);
      const int si = heap.back().second;
      const std::size_t key = heap.back().first.first;
      heap.pop_back();
      if (++examined > opts.budget) {
        last_reason = fmt::format("search budget of {} surfaces exhausted", opts.budget);
        budget_hit = true;
        return -1;
      }
      if (key < best_key) {
        best_key = key;
        best_at = examined;
        best_quads = states[si].S.size();
      } else if (opts.stop_without_progress && !opts.self_crossing &&
                 examined - best_at > std::max<std::size_t>(64, best_at)) {
        last_reason = fmt::format("no progress: the smallest surface ({} quads) was reached after {} surfaces and "
                                  "the next {} brought nothing smaller",
                                  best_quads, best_at, examined - best_at - 1);
        return -1;
      }
      if ((examined & 15) == 0 && progress.due())
        progress.say(fmt::format("cavity of {} quads: {} surfaces examined (budget {}), smallest {} quads", S0.size(),
                                 examined, opts.budget, best_quads));
      if (opts.max_seconds > 0 && (examined & 15) == 0 && clock.seconds() >= opts.max_seconds) {
        last_reason = fmt::format("search time budget of {:.2f} s ran out after {} surfaces", opts.max_seconds, examined);
        budget_hit = true;
        return -1;
      }
      if (is_cube(states[si].S)) {
        if (done(si)) return si;
        ++rejected;
        continue;
      }
      const std::vector<CavityQuad> S = states[si].S;  // copy: states may reallocate
      const int depth = states[si].depth;
      index.reset(path_hexes(states, si, nullptr), S);
      Adjacency adj(S);
      std::vector<LoopCut> loops = simple_even_loops(S, adj);
      std::size_t contractions = 0;
      for (LoopCut& L : loops) {
        if (L.side_b.size() > L.side_a.size()) L.flip();  // pillow the smaller side
        State st;
        st.S = contracted(S, L, search_ids, st.step.hexes, st.step.made);
        st.parent = si;
        st.depth = depth + 1;
        st.step.kind = Step::Contract;
        if (offer(std::move(st))) ++contractions;
      }
      // flips and growing moves only where no loop can be contracted (they multiply the states)
      if (contractions) continue;
      auto val = valences(S);
      for (const auto& [v, c] : val) {
        if (c != 3) continue;
        State st;
        st.step.hexes.resize(1);
        if (!corner_glue(S, v, search_ids, st.S, st.step.hexes[0])) continue;
        st.step.made = {{search_ids, v}};
        ++search_ids;
        st.parent = si;
        st.depth = depth + 1;
        st.step.kind = Step::Glue;
        offer(std::move(st));
      }
      for (std::size_t i = 0; opts.seams && i < S.size(); ++i)
        for (int k = 0; k < 4; ++k) {
          if (adj.nb[i][k] <= i) continue;
          State st;
          if (!seam(S, adj, i, k, fixed_below, st.S, st.step)) continue;
          st.parent = si;
          st.depth = depth + 1;
          offer(std::move(st));
        }
      if (opts.growing_moves && S.size() + 4 <= opts.max_quads) {
        for (std::size_t i = 0; i < S.size(); ++i) {
          State st;
          if (face_glue(S, i, static_cast<std::size_t>(-1), search_ids, st.S, st.step)) {
            st.parent = si;
            st.depth = depth + 1;
            offer(std::move(st));
          }
          for (int k = 0; k < 4; ++k) {
            std::size_t j = adj.nb[i][k];
            if (j <= i) continue;
            State s2;
            if (!face_glue(S, i, j, search_ids, s2.S, s2.step)) continue;
            s2.parent = si;
            s2.depth = depth + 1;
            offer(std::move(s2));
          }
        }
      }
    }
    if (last_reason.empty()) last_reason = "no sequence of loop contractions and flips reaches a single hex";
    return -1;
  }
};

/// The fill of the path from the root to cube state `leaf`: the hexes of every step (seams applied) and the
/// cube's hex. Nodes made by the search get final ids from `first_new` in order of use; `nodes` says which cavity
/// node each copies and at which depth it was made.
std::vector<CavityHex> rebuild(const std::vector<State>& states, int leaf, U first_new, U search_base,
                               std::vector<CavityNode>& nodes, std::size_t& sheets, std::size_t& seams) {
  std::vector<CavityHex> M = path_hexes(states, leaf, nullptr);
  M.push_back(cube_hex(states[leaf].S));
  std::unordered_map<U, std::pair<U, int>> made;  // search id -> (copied node, depth of the parent surface)
  sheets = 0;
  seams = 0;
  for (int i = leaf; i > 0; i = states[i].parent) {
    const Step& st = states[i].step;
    if (st.kind == Step::Contract) ++sheets;
    if (st.kind == Step::Seam) ++seams;
    for (const auto& [vnew, src] : st.made) made[vnew] = {src, states[states[i].parent].depth};
  }
  std::unordered_map<U, U> final_id;
  nodes.clear();
  for (CavityHex& h : M)
    for (U& v : h) {
      if (v < search_base) continue;
      auto [it, fresh] = final_id.emplace(v, first_new + static_cast<U>(nodes.size()));
      if (fresh) {
        // a copy of a copy: follow the sources to a cavity node
        U src = v;
        int depth = 0;
        for (int guard = 0; guard < 100000 && src >= search_base; ++guard) {
          auto m = made.find(src);
          if (m == made.end()) break;
          if (src == v) depth = m->second.second;
          src = m->second.first;
        }
        if (src >= search_base) src = first_new;  // not reached: every search id is recorded in `made`
        nodes.push_back(CavityNode{src, depth, {}});
      }
      v = it->second;
    }
  return M;
}

/// Whether the faces that exactly one hex of `hexes` uses are the cavity `quads` (complex_ok checks the rest:
/// distinct nodes, faces in at most two hexes, contacts).
bool bounded_by(const std::vector<CavityHex>& hexes, const std::vector<CavityQuad>& quads) {
  std::vector<std::array<U, 4>> faces, once, cavity;
  for (const CavityHex& h : hexes)
    for (const auto& fn : hexdesc::face_nodes) faces.push_back(face_key({h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]}));
  std::sort(faces.begin(), faces.end());
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) once.push_back(faces[i]);
    i = j;
  }
  for (const auto& q : quads) cavity.push_back(face_key(q));
  std::sort(cavity.begin(), cavity.end());
  return once == cavity;
}

}  // namespace

std::size_t loop_self_crossings(const std::vector<CavityQuad>& quads) {
  Adjacency adj(quads);
  if (!adj.error.empty()) return 0;
  return self_crossings(quads, adj);
}

std::string check_cavity_surface(const std::vector<CavityQuad>& qs) {
  Adjacency adj(qs);
  return surface_problem(qs, adj);
}

namespace {

/// One search for a fill of `quads` (already checked to be a valid cavity surface).
CavityFill search_fill(const std::vector<CavityQuad>& quads, U first_new_node, const CavityFillOptions& opts,
                       const CavityAccept& accept, const std::vector<std::uint32_t>& outside) {
  CavityFill out;
  const U search_base = first_new_node + (1u << 30);
  Search s{opts, outside, search_base, search_base, {}, 0, 0, {}};
  std::vector<CavityHex> hexes;
  std::vector<CavityNode> nodes;
  std::size_t sheets = 0, seams = 0;
  int leaf = s.run(quads, [&](int si) {
    hexes = rebuild(s.states, si, first_new_node, search_base, nodes, sheets, seams);
    if (!complex_ok(hexes, {}, quads, outside)) {
      s.last_reason = "fills found were not valid complexes (a face in three hexes, two hexes sharing two faces, "
                      "two faces sharing two edges or hexes meeting improperly)";
      return false;
    }
    if (!bounded_by(hexes, quads)) {
      s.last_reason = "fills found were not bounded by the cavity";
      return false;
    }
    return !accept || accept(hexes);
  });
  out.surfaces_examined = s.examined;
  out.budget_exhausted = s.budget_hit;
  out.check_mismatches = s.mismatches;
  out.closed = leaf >= 0;
  if (out.closed) {
    out.hexes = std::move(hexes);
    out.nodes = std::move(nodes);
    out.sheets = sheets;
    out.seams = seams;
  } else if (s.rejected) {
    out.reason = fmt::format("all {} complete fills found were rejected ({})", s.rejected, s.last_reason);
  } else {
    out.reason = s.last_reason;
  }
  return out;
}

}  // namespace

CavityFill fill_cavity(const std::vector<CavityQuad>& quads, std::uint32_t first_new_node,
                       const CavityFillOptions& opts, const CavityAccept& accept,
                       const std::vector<std::uint32_t>& outside) {
  CavityFill out;
  const Timer clock;
  if (quads.size() > opts.max_quads) {
    out.reason = fmt::format("cavity of {} quads is larger than the closure limit of {}", quads.size(), opts.max_quads);
    return out;
  }
  {
    Adjacency adj(quads);
    if (std::string why = surface_problem(quads, adj); !why.empty()) {
      out.reason = "cavity surface: " + why;
      return out;
    }
    if (std::size_t x = self_crossings(quads, adj); x > 0 && !opts.self_crossing) {
      out.reason = fmt::format("{} quads of the cavity are crossed twice by one loop (self-intersecting sheets); "
                               "only seams change that, and no valid seam fill of such a front was found in the "
                               "cases measured, so none is searched (CavityFillOptions::self_crossing)",
                               x);
      return out;
    }
  }
  // The work per surface grows with its size: larger cavities get proportionally fewer surfaces (the budget is
  // for cavities up to 40 quads).
  CavityFillOptions scaled = opts;
  scaled.budget = std::max<std::size_t>(opts.budget * 40 / std::max<std::size_t>(40, quads.size()), 1);
  // The cavity itself first, with a short search when the pillowed search can follow (it is far easier).
  CavityFillOptions direct = scaled;
  if (opts.pillow_fallback) direct.budget = std::max<std::size_t>(scaled.budget / 8, 1);
  out = search_fill(quads, first_new_node, direct, accept, outside);
  if (out.closed || !opts.pillow_fallback) return out;
  if (opts.max_seconds > 0) {
    scaled.max_seconds = opts.max_seconds - clock.seconds();
    if (scaled.max_seconds <= 0) return out;  // out of time: the pillowed search is not tried
  }
  // Pillow the whole cavity (one hex on every quad, its inner face a copy of the quad) and fill the copy. The
  // pillow hexes have one face each on the copy, so no fill hex can take two faces of one hex around it, the
  // constraint that most often leaves no fill of the cavity itself (two faces of a woven hex at a reentrant edge).
  std::unordered_map<U, U> copy;
  std::vector<CavityNode> nodes;
  for (const auto& q : quads)
    for (U v : q)
      if (copy.emplace(v, first_new_node + static_cast<U>(nodes.size())).second) nodes.push_back({v, 0, {}});
  std::vector<CavityQuad> inner;
  std::vector<CavityHex> pillow;
  for (const auto& q : quads) {
    CavityQuad c{copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]]};
    inner.push_back(c);
    pillow.push_back({c[0], c[1], c[2], c[3], q[0], q[1], q[2], q[3]});
  }
  const U inner_first = first_new_node + static_cast<U>(nodes.size());
  CavityAccept inner_accept;
  if (accept)
    inner_accept = [&](const std::vector<CavityHex>& h) {
      std::vector<CavityHex> all = pillow;
      all.insert(all.end(), h.begin(), h.end());
      return accept(all);
    };
  CavityFill in = search_fill(inner, inner_first, scaled, inner_accept, {});
  in.surfaces_examined += out.surfaces_examined;
  in.check_mismatches += out.check_mismatches;
  // (the direct search's budget is the short one chosen above: the pillowed search's end says why the fill failed)
  if (!in.closed) {
    in.reason = fmt::format("{}; after pillowing the cavity: {}", out.reason, in.reason);
    return in;
  }
  for (CavityNode n : in.nodes) {
    n.source = nodes[n.source - first_new_node].source;  // inner sources are copies of cavity nodes
    ++n.depth;
    nodes.push_back(n);
  }
  in.nodes = std::move(nodes);
  in.hexes.insert(in.hexes.begin(), pillow.begin(), pillow.end());
  ++in.sheets;
  in.pillowed = true;
  return in;
}

}  // namespace hexloom::weave

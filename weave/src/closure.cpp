/// @file closure.cpp
/// Constructive cavity closure by loop contraction and sheet re-insertion (see closure.hpp).
#include "hexloom/weave/closure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "hexloom/mesh/numbering.hpp"

namespace hexloom::weave {

namespace {

using U = std::uint32_t;
constexpr U kNo = 0xffffffffu;

std::uint64_t directed(U a, U b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

/// Directed-edge adjacency of a quad surface: neighbour quad and its local edge across every quad edge.
struct Adjacency {
  std::vector<std::array<U, 4>> nb;  ///< nb[q][k]: quad across edge k (nodes k, k+1) of q, kNo if open
  std::vector<std::array<U, 4>> nbk; ///< local edge index in that quad
  std::string error;

  explicit Adjacency(const std::vector<CavityQuad>& qs) {
    std::unordered_map<std::uint64_t, U> de;
    de.reserve(qs.size() * 8);
    for (U q = 0; q < qs.size(); ++q)
      for (U k = 0; k < 4; ++k)
        if (!de.emplace(directed(qs[q][k], qs[q][(k + 1) % 4]), q * 4 + k).second && error.empty())
          error = fmt::format("edge {}-{} is used twice in the same direction (not oriented or not manifold)",
                              qs[q][k], qs[q][(k + 1) % 4]);
    nb.assign(qs.size(), {kNo, kNo, kNo, kNo});
    nbk = nb;
    for (U q = 0; q < qs.size(); ++q)
      for (U k = 0; k < 4; ++k) {
        auto it = de.find(directed(qs[q][(k + 1) % 4], qs[q][k]));
        if (it == de.end()) {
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

/// The surface left by contracting loop L of S: the ring removed, rail b identified with rail a.
std::vector<CavityQuad> contracted(const std::vector<CavityQuad>& S, const LoopCut& L,
                                   std::unordered_map<U, U>& to_a) {
  to_a.clear();
  for (std::size_t i = 0; i < L.rail_b.size(); ++i) to_a[L.rail_b[i]] = L.rail_a[i];
  std::vector<CavityQuad> S2;
  S2.reserve(L.side_a.size() + L.side_b.size());
  for (U q : L.side_a) S2.push_back(S[q]);
  for (U q : L.side_b) {
    CavityQuad m = S[q];
    for (U& v : m)
      if (auto it = to_a.find(v); it != to_a.end()) v = it->second;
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
  std::unordered_map<U, std::vector<U>> nbr;
  std::size_t edges = 0;
  for (const auto& q : qs)
    for (int k = 0; k < 4; ++k) {
      U a = q[k], b = q[(k + 1) % 4];
      if (a < b) ++edges;  // each undirected edge once (it is used in both directions)
      nbr[a].push_back(b);
    }
  for (const auto& [v, l] : nbr)
    if (l.size() < 3) return fmt::format("node {} has valence {}", v, l.size());
  const long euler = static_cast<long>(nbr.size()) - static_cast<long>(edges) + static_cast<long>(qs.size());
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
std::uint64_t surface_hash(const std::vector<CavityQuad>& S) {
  std::unordered_map<U, U> idx;
  for (const auto& q : S)
    for (U v : q) idx.emplace(v, static_cast<U>(idx.size()));
  std::vector<std::vector<U>> nbr(idx.size());
  for (const auto& q : S)
    for (int k = 0; k < 4; ++k) nbr[idx[q[k]]].push_back(idx[q[(k + 1) % 4]]);
  std::vector<std::uint64_t> c(idx.size()), c2(idx.size());
  for (std::size_t v = 0; v < c.size(); ++v) c[v] = nbr[v].size();
  auto mix = [](std::uint64_t h, std::uint64_t x) {
    h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  };
  for (int round = 0; round < 4; ++round) {
    for (std::size_t v = 0; v < c.size(); ++v) {
      std::vector<std::uint64_t> l;
      for (U w : nbr[v]) l.push_back(c[w]);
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

/// One step of the search: how the child surface was obtained from its parent.
struct Step {
  enum Kind : std::uint8_t { Contract, Glue } kind = Contract;
  std::vector<CavityQuad> side_b;   ///< Contract: parent quads of the pillowed side
  std::unordered_map<U, U> to_a;    ///< Contract: rail b -> rail a
  CavityHex hex{};                  ///< Glue: the glued hex (its new nodes are search ids)
  std::vector<std::pair<U, U>> made; ///< Glue: new node, the node it is a copy of
};

struct State {
  std::vector<CavityQuad> S;
  int parent = -1;
  Step step;
  int depth = 0;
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
  step.hex = h;
  return true;
}

struct Search {
  const CavityFillOptions& opts;
  U search_ids;  ///< ids of nodes made by corner glues during the search
  std::vector<State> states;
  std::size_t examined = 0;
  std::size_t rejected = 0;  ///< complete fills refused by the acceptance test
  std::string last_reason;

  /// Best-first search from S0 down to a cube; returns the state index of a cube accepted by `done`, or -1.
  int run(const std::vector<CavityQuad>& S0, const std::function<bool(int)>& done) {
    using Key = std::pair<std::size_t, std::size_t>;  // (quads, order of discovery)
    std::vector<std::pair<Key, int>> heap;
    auto cmp = [](const auto& x, const auto& y) { return x.first > y.first; };
    std::unordered_set<std::uint64_t> seen;
    states.push_back({S0, -1, {}, 0});
    seen.insert(surface_hash(S0));
    heap.push_back({{S0.size(), 0}, 0});
    std::size_t order = 0;
    // A child surface that is valid goes on the heap unless an isomorphic one was seen (cubes always: they are other
    // fills). @return whether the child is a valid surface.
    auto offer = [&](State&& st) {
      if (st.S.size() > opts.max_quads) return false;
      Adjacency a(st.S);
      if (!surface_problem(st.S, a).empty()) return false;
      if (!seen.insert(surface_hash(st.S)).second && !is_cube(st.S)) return true;
      const std::size_t key = st.S.size() + 4 * self_crossings(st.S, a);
      states.push_back(std::move(st));
      heap.push_back({{key, ++order}, static_cast<int>(states.size() - 1)});
      std::push_heap(heap.begin(), heap.end(), cmp);
      return true;
    };
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), cmp);
      const int si = heap.back().second;
      heap.pop_back();
      if (++examined > opts.budget) {
        last_reason = fmt::format("search budget of {} surfaces exhausted", opts.budget);
        return -1;
      }
      if (is_cube(states[si].S)) {
        if (done(si)) return si;
        ++rejected;
        continue;
      }
      const std::vector<CavityQuad> S = states[si].S;  // copy: states may reallocate
      const int depth = states[si].depth;
      Adjacency adj(S);
      std::vector<LoopCut> loops = simple_even_loops(S, adj);
      std::unordered_map<U, U> to_a;
      std::size_t contractions = 0;
      for (LoopCut& L : loops) {
        if (L.side_b.size() > L.side_a.size()) L.flip();  // pillow the smaller side
        State st;
        st.S = contracted(S, L, to_a);
        st.parent = si;
        st.depth = depth + 1;
        st.step.kind = Step::Contract;
        for (U q : L.side_b) st.step.side_b.push_back(S[q]);
        st.step.to_a = to_a;
        if (offer(std::move(st))) ++contractions;
      }
      // flips and growing moves only where no loop can be contracted (they multiply the states)
      if (contractions) continue;
      auto val = valences(S);
      for (const auto& [v, c] : val) {
        if (c != 3) continue;
        State st;
        if (!corner_glue(S, v, search_ids, st.S, st.step.hex)) continue;
        st.step.made = {{search_ids, st.step.hex[0]}};
        ++search_ids;
        st.parent = si;
        st.depth = depth + 1;
        st.step.kind = Step::Glue;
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

/// The hexes of the path from the root to cube state `leaf`, built from the cube outward. New nodes (pillow
/// copies and corner-glue nodes) get ids from `next`; `info` records where each came from.
std::vector<CavityHex> rebuild(const std::vector<State>& states, int leaf, U first_new, U search_base,
                               std::vector<CavityNode>& nodes, std::size_t& sheets) {
  std::vector<int> path;
  for (int i = leaf; i >= 0; i = states[i].parent) path.push_back(i);  // leaf ... root
  std::vector<CavityHex> M{cube_hex(states[leaf].S)};
  std::unordered_map<U, U> final_id;  // search id (corner glue) -> final id
  std::unordered_map<U, CavityNode> made;
  U next = first_new;
  sheets = 0;
  for (std::size_t p = 0; p + 1 < path.size(); ++p) {
    const State& child = states[path[p]];
    const int depth = states[path[p + 1]].depth;  // depth of the parent surface: 0 = the cavity itself
    if (child.step.kind == Step::Glue) {
      M.push_back(child.step.hex);
      for (const auto& [vnew, src] : child.step.made) made[vnew] = CavityNode{src, depth, {}};
      continue;
    }
    ++sheets;
    std::unordered_map<U, U> fresh;
    for (const auto& q : child.step.side_b)
      for (U v : q)
        if (!child.step.to_a.count(v) && !fresh.count(v)) {
          fresh[v] = next;
          made[next] = CavityNode{v, depth, {}};
          ++next;
        }
    for (CavityHex& h : M)
      for (U& v : h)
        if (auto it = fresh.find(v); it != fresh.end()) v = it->second;
    for (const auto& q : child.step.side_b) {
      CavityHex h{};
      for (int c = 0; c < 4; ++c) {
        auto ia = child.step.to_a.find(q[c]);
        h[c] = ia != child.step.to_a.end() ? ia->second : fresh.at(q[c]);
        h[c + 4] = q[c];
      }
      M.push_back(h);
    }
  }
  // corner-glue nodes: give them final ids after the pillow copies
  for (CavityHex& h : M)
    for (U& v : h)
      if (v >= search_base) {
        auto [it, fresh] = final_id.emplace(v, next);
        if (fresh) {
          made[next] = made.at(v);
          ++next;
        }
        v = it->second;
      }
  nodes.assign(next - first_new, {});
  for (U id = first_new; id < next; ++id) {
    CavityNode n = made.at(id);
    // sources must be nodes of the cavity surface: follow copies of copies
    for (int guard = 0; guard < 1000 && n.source >= first_new; ++guard) {
      U src = n.source >= search_base ? final_id.count(n.source) ? final_id.at(n.source) : n.source : n.source;
      auto it = made.find(src);
      if (it == made.end()) break;
      n.source = it->second.source;
    }
    nodes[id - first_new] = n;
  }
  return M;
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

CavityFill fill_cavity(const std::vector<CavityQuad>& quads, std::uint32_t first_new_node,
                       const CavityFillOptions& opts, const CavityAccept& accept) {
  CavityFill out;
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
    if (std::size_t x = self_crossings(quads, adj); x > 0) {
      // contractions remove simple loops only and glued hexes keep every loop's self-crossings
      out.reason = fmt::format("{} quads of the cavity are crossed twice by one loop (self-intersecting sheets); "
                               "loop contraction cannot close it",
                               x);
      return out;
    }
  }
  const U search_base = first_new_node + (1u << 30);
  Search s{opts, search_base, {}, 0, 0, {}};
  std::vector<CavityHex> hexes;
  std::vector<CavityNode> nodes;
  std::size_t sheets = 0;
  int leaf = s.run(quads, [&](int si) {
    hexes = rebuild(s.states, si, first_new_node, search_base, nodes, sheets);
    return !accept || accept(hexes);
  });
  out.surfaces_examined = s.examined;
  out.closed = leaf >= 0;
  if (out.closed) {
    out.hexes = std::move(hexes);
    out.nodes = std::move(nodes);
    out.sheets = sheets;
  } else if (s.rejected) {
    out.reason = fmt::format("all {} complete fills found were rejected by the acceptance test ({})", s.rejected,
                             s.last_reason);
  } else {
    out.reason = s.last_reason;
  }
  return out;
}

}  // namespace hexloom::weave

/// @file random_surfaces.cpp
#include "hexloom/fill/random_surfaces.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "hexloom/core/error.hpp"

namespace hexloom::fill {
namespace {

using Q4 = std::array<std::uint32_t, 4>;

/// Topology-only working copy.
struct Surf {
  std::size_t nodes = 0;
  std::vector<Q4> quads;
};

std::string check(const Surf& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::vector<int> valence(s.nodes, 0);
  for (const Q4& q : s.quads) {
    for (int k = 0; k < 4; ++k)
      for (int j = k + 1; j < 4; ++j)
        if (q[k] == q[j]) return "a quad repeats a node";
    for (int k = 0; k < 4; ++k) {
      if (++directed[{q[k], q[(k + 1) % 4]}] > 1) return "an edge is used twice in one direction";
      ++valence[q[k]];
    }
  }
  for (const auto& [e, n] : directed) {
    (void)n;
    if (!directed.count({e.second, e.first})) return "open edge";
  }
  std::size_t used = 0;
  for (int v : valence) {
    if (v == 0) continue;
    ++used;
    if (v < 3) return "a node in fewer than three quads";
  }
  // no two quads sharing two edges
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> owner;
  for (std::size_t i = 0; i < s.quads.size(); ++i)
    for (int k = 0; k < 4; ++k) owner[{s.quads[i][k], s.quads[i][(k + 1) % 4]}] = i;
  for (std::size_t i = 0; i < s.quads.size(); ++i) {
    std::set<std::size_t> nb;
    for (int k = 0; k < 4; ++k) {
      const std::size_t o = owner.at({s.quads[i][(k + 1) % 4], s.quads[i][k]});
      if (!nb.insert(o).second) return "two quads share two edges";
    }
  }
  const long V = static_cast<long>(used), E = static_cast<long>(directed.size() / 2), F = static_cast<long>(s.quads.size());
  if (V - E + F != 2) return "Euler characteristic is not 2";
  return {};
}

/// The topology of cube_surface(n, 2 / n, (-1, -1, -1)) with its positions.
Surf cube_topology(int n, std::vector<Vec3>& pos) {
  const QuadMesh m = cube_surface(n, 2.0 / n, Vec3{-1, -1, -1});
  pos.assign(m.positions().begin(), m.positions().end());
  Surf s;
  s.nodes = m.num_nodes();
  for (const Quad& q : m.quads()) s.quads.push_back({q[0].v, q[1].v, q[2].v, q[3].v});
  return s;
}

bool try_flip(Surf& s, std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, s.quads.size() - 1);
  const std::size_t ia = pick(rng);
  const int k = static_cast<int>(rng() % 4);
  const Q4 A = s.quads[ia];
  const std::uint32_t u = A[k], v = A[(k + 1) % 4];
  std::size_t ib = s.quads.size();
  int kb = 0;
  for (std::size_t j = 0; j < s.quads.size() && ib == s.quads.size(); ++j)
    for (int m = 0; m < 4; ++m)
      if (s.quads[j][m] == v && s.quads[j][(m + 1) % 4] == u) {
        ib = j;
        kb = m;
        break;
      }
  if (ib == s.quads.size()) return false;
  const Q4 B = s.quads[ib];
  // hexagon v, a1, a2, u, b1, b2
  const std::array<std::uint32_t, 6> h{v, A[(k + 2) % 4], A[(k + 3) % 4], u, B[(kb + 2) % 4], B[(kb + 3) % 4]};
  const int r = 1 + static_cast<int>(rng() % 2);  // diagonal (h[r], h[r + 3])
  Surf t = s;
  t.quads[ia] = {h[r], h[r + 1], h[r + 2], h[(r + 3) % 6]};
  t.quads[ib] = {h[(r + 3) % 6], h[(r + 4) % 6], h[(r + 5) % 6], h[r]};
  if (!check(t).empty()) return false;
  s = std::move(t);
  return true;
}

bool try_collapse(Surf& s, std::vector<Vec3>& pos, std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, s.quads.size() - 1);
  const std::size_t iq = pick(rng);
  const int k = static_cast<int>(rng() % 2);
  const Q4 q = s.quads[iq];
  const std::uint32_t keep = q[k], gone = q[k + 2];
  Surf t;
  t.nodes = s.nodes;
  for (std::size_t j = 0; j < s.quads.size(); ++j) {
    if (j == iq) continue;
    Q4 r = s.quads[j];
    for (auto& n : r)
      if (n == gone) n = keep;
    t.quads.push_back(r);
  }
  if (!check(t).empty()) return false;
  pos[keep] = 0.5 * (pos[keep] + pos[gone]);
  s = std::move(t);
  return true;
}

/// Every quad has a split into two triangles that both face outward (from the sphere's centre).
bool outward(const Surf& s, const std::vector<Vec3>& pos) {
  for (const Q4& q : s.quads) {
    bool some = false;
    for (int d = 0; d < 2 && !some; ++d) {
      const Vec3 &a = pos[q[d]], &b = pos[q[d + 1]], &c = pos[q[(d + 2) % 4]], &e = pos[q[(d + 3) % 4]];
      const Vec3 c1 = (a + b + c) / 3.0, c2 = (a + c + e) / 3.0;
      some = dot(cross(b - a, c - a), c1) > 0 && dot(cross(c - a, e - a), c2) > 0;
    }
    if (!some) return false;
  }
  return true;
}

}  // namespace

QuadMesh cube_surface(int n, double edge, Vec3 origin, bool inward) {
  QuadMesh m;
  std::map<std::array<int, 3>, NodeId> id;
  auto node = [&](int i, int j, int k) {
    auto [it, fresh] = id.try_emplace({i, j, k}, NodeId{});
    if (fresh) it->second = m.add_node(origin + edge * Vec3{double(i), double(j), double(k)});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          auto at = [&](int u, int v) {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[(axis + 1) % 3] = u;
            c[(axis + 2) % 3] = v;
            return node(c[0], c[1], c[2]);
          };
          Quad q{at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
          if ((side == 0) != inward) std::swap(q[1], q[3]);
          m.add_quad(q);
        }
  return m;
}

std::string check_quad_sphere(const QuadMesh& m) {
  Surf s;
  s.nodes = m.num_nodes();
  for (const Quad& q : m.quads()) s.quads.push_back({q[0].v, q[1].v, q[2].v, q[3].v});
  return check(s);
}

namespace {

/// One attempt; false when the smoothing found no outward embedding.
bool attempt(const RandomSurfaceOptions& o, std::uint32_t seed, QuadMesh& out) {
  std::mt19937 rng(seed);
  std::vector<Vec3> pos;
  Surf s = cube_topology(std::max(1, o.cube_intervals), pos);
  for (int i = 0; i < o.flips; ++i) try_flip(s, rng);
  for (int i = 0; i < o.collapses; ++i) {
    if (o.keep_even) {
      Surf keep = s;
      std::vector<Vec3> keep_pos = pos;
      if (!(try_collapse(s, pos, rng) && try_collapse(s, pos, rng))) {
        s = std::move(keep);
        pos = std::move(keep_pos);
      }
    } else {
      try_collapse(s, pos, rng);
    }
  }
  // each node moves to the mean of the centroids of its quads, projected back onto the sphere
  std::vector<std::vector<std::size_t>> quads_of(s.nodes);
  std::vector<bool> used(s.nodes, false);
  for (std::size_t i = 0; i < s.quads.size(); ++i)
    for (std::uint32_t n : s.quads[i]) {
      quads_of[n].push_back(i);
      used[n] = true;
    }
  for (auto& p : pos) p = o.radius * normalized(p);
  bool ok = outward(s, pos);
  for (int it = 0; it < o.smooth_iterations && !(ok && it >= 20); ++it) {
    std::vector<Vec3> next = pos;
    for (std::size_t n = 0; n < s.nodes; ++n) {
      if (!used[n]) continue;
      Vec3 c{0, 0, 0};
      for (std::size_t q : quads_of[n])
        for (std::uint32_t m : s.quads[q]) c += pos[m];
      next[n] = o.radius * normalized(c);
    }
    pos = std::move(next);
    ok = outward(s, pos);
  }
  if (!ok) return false;
  // compact the node ids
  std::vector<NodeId> id(s.nodes);
  out = QuadMesh{};
  for (std::size_t n = 0; n < s.nodes; ++n)
    if (used[n]) id[n] = out.add_node(pos[n]);
  for (const Q4& q : s.quads) out.add_quad({id[q[0]], id[q[1]], id[q[2]], id[q[3]]});
  return true;
}

}  // namespace

QuadMesh random_sphere_quads(const RandomSurfaceOptions& o) {
  // a few deterministic re-draws when the random steps left a mesh the smoothing cannot embed
  QuadMesh out;
  for (std::uint32_t k = 0; k < 16; ++k)
    if (attempt(o, o.seed * 7919u + k * 104729u, out)) return out;
  throw MeshError("random sphere: no outward embedding after smoothing (seed " + std::to_string(o.seed) + ")");
}

}  // namespace hexloom::fill

/// Topological cleanup after paving (FASTQ tridel.f and delem.f; S. Canann, S. Muthukrishnan,
/// B. Phillips, "Topological improvement procedures for quadrilateral finite element meshes", 3rd IMR
/// 1994): doublets (a free node in only two quads: the two quads become one) and diamonds (a quad
/// whose opposite free corners are both 3-valent: collapsed along that diagonal when it lowers the
/// number of irregular nodes), and edge swaps (the edge shared by two quads rotated inside their hexagon when
/// that lowers the sum of |valence - 4| over the four free nodes it touches: this moves a valence-3 or
/// valence-5 node next to its opposite and cancels valence-3/5 pairs one edge apart). Every change is checked
/// for inverted quads before it is made.
#include <algorithm>
#include <cstdlib>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {
namespace {

/// Rotate quad q so that node n is first.
std::array<int, 4> from_node(const PaveMesh& m, int q, int n) {
  auto Q = m.quads[q];
  while (Q[0] != n) std::rotate(Q.begin(), Q.begin() + 1, Q.end());
  return Q;
}

bool remove_doublet(PaveMesh& m, int n) {
  const int q1 = m.nq[n][0], q2 = m.nq[n][1];
  auto A = from_node(m, q1, n), Bq = from_node(m, q2, n);
  // A = (n, a, x, b), Bq = (n, b, y, a)
  if (Bq[1] != A[3] || Bq[3] != A[1]) return false;
  const int a = A[1], x = A[2], b = A[3], y = Bq[2];
  if (x == y) return false;
  if (pf_quad_quality(m.p[a], m.p[x], m.p[b], m.p[y]) <= 0.0) return false;
  m.kill_quad(q1);
  m.kill_quad(q2);
  m.add_quad(a, x, b, y);
  m.dead[n] = 1;
  return true;
}

int irregular(const PaveMesh& m, int n, int val) { return m.fixed[n] ? 0 : (val != 4 ? 1 : 0); }

/// Collapse quad q along the diagonal (Q[i], Q[i+2]); checks shapes first.
bool collapse(PaveMesh& m, int q, int i, bool force) {
  const auto Q = m.quads[q];
  const int v0 = Q[i], v1 = Q[(i + 1) % 4], v2 = Q[(i + 2) % 4], v3 = Q[(i + 3) % 4];
  if (m.fixed[v0] || m.fixed[v2]) return false;
  if (m.fixed[v1] && m.nq[v1].size() < 3) return false;
  if (m.fixed[v3] && m.nq[v3].size() < 3) return false;
  const int a0 = static_cast<int>(m.nq[v0].size()), a2 = static_cast<int>(m.nq[v2].size());
  const int a1 = static_cast<int>(m.nq[v1].size()), a3 = static_cast<int>(m.nq[v3].size());
  if (!force) {
    int before = irregular(m, v0, a0) + irregular(m, v2, a2) + irregular(m, v1, a1) + irregular(m, v3, a3);
    int after = irregular(m, v0, a0 + a2 - 2) + irregular(m, v1, a1 - 1) + irregular(m, v3, a3 - 1);
    if (after >= before) return false;
  }
  // v0 and v2 must not share another quad
  for (int r : m.nq[v0])
    if (r != q)
      for (int u : m.quads[r])
        if (u == v2) return false;
  const Vec2 x = (m.p[v0] + m.p[v2]) * 0.5;
  for (int n : {v0, v2})
    for (int r : m.nq[n]) {
      if (r == q) continue;
      Vec2 v[4];
      for (int c = 0; c < 4; ++c) {
        int u = m.quads[r][c];
        v[c] = (u == v0 || u == v2) ? x : m.p[u];
      }
      if (pf_quad_quality(v[0], v[1], v[2], v[3]) < 0.05) return false;
    }
  m.kill_quad(q);
  m.merge_node(v2, v0);
  m.p[v0] = x;
  return true;
}

int valence_cost(int val) { return std::abs(val - 4); }

/// Rotate the edge (Q[k], Q[k+1]) of quad qa inside the hexagon of its two quads, to whichever of the two other
/// diagonals lowers the irregularity of the four free nodes involved the most; false if neither does, a node is
/// fixed, or the new quads would be worse than `min_quality` and than the old ones.
bool swap_edge(PaveMesh& m, int qa, int k, double min_quality) {
  const auto A = m.quads[qa];
  const int u = A[k], v = A[(k + 1) % 4];
  int qb = -1;
  for (int r : m.nq[u])
    if (r != qa)
      for (int c = 0; c < 4; ++c)
        if (m.quads[r][c] == v && m.quads[r][(c + 1) % 4] == u) qb = r;
  if (qb < 0) return false;
  // A = (u, v, x, y) from k; B = (v, u, z, w); hexagon h = v, x, y, u, z, w (the diagonal h0-h3 is u-v)
  std::array<int, 4> Ar, Br;
  for (int c = 0; c < 4; ++c) Ar[c] = A[(k + c) % 4];
  {
    const auto& B = m.quads[qb];
    int j = 0;
    while (B[j] != v) ++j;
    for (int c = 0; c < 4; ++c) Br[c] = B[(j + c) % 4];
  }
  const std::array<int, 6> h{v, Ar[2], Ar[3], u, Br[2], Br[3]};
  for (int n : h)
    if (m.fixed[n]) return false;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < a; ++b)
      if (h[a] == h[b]) return false;
  auto val = [&](int n) { return static_cast<int>(m.nq[n].size()); };
  const double old_q = std::min(pf_quad_quality(m.p[Ar[0]], m.p[Ar[1]], m.p[Ar[2]], m.p[Ar[3]]),
                                pf_quad_quality(m.p[Br[0]], m.p[Br[1]], m.p[Br[2]], m.p[Br[3]]));
  int best = -1, best_gain = 0;
  double best_q = 0;
  for (int i : {1, 2}) {
    const int g0 = h[i], g1 = h[i + 3];  // the new diagonal
    bool linked = false;                 // already an edge elsewhere: the swap would double it
    for (int r : m.nq[g0])
      for (int c = 0; c < 4; ++c)
        if ((m.quads[r][c] == g0 && (m.quads[r][(c + 1) % 4] == g1 || m.quads[r][(c + 3) % 4] == g1))) linked = true;
    if (linked) continue;
    const int before = valence_cost(val(u)) + valence_cost(val(v)) + valence_cost(val(g0)) + valence_cost(val(g1));
    const int after =
        valence_cost(val(u) - 1) + valence_cost(val(v) - 1) + valence_cost(val(g0) + 1) + valence_cost(val(g1) + 1);
    if (val(u) - 1 < 3 || val(v) - 1 < 3) continue;
    const int gain = before - after;
    if (gain <= 0) continue;
    const double q = std::min(pf_quad_quality(m.p[h[i]], m.p[h[i + 1]], m.p[h[i + 2]], m.p[h[(i + 3) % 6]]),
                              pf_quad_quality(m.p[h[(i + 3) % 6]], m.p[h[(i + 4) % 6]], m.p[h[(i + 5) % 6]], m.p[h[i]]));
    if (q <= 0.0 || (q < min_quality && q < old_q)) continue;
    if (gain > best_gain || (gain == best_gain && q > best_q)) best = i, best_gain = gain, best_q = q;
  }
  if (best < 0) return false;
  const int i = best;
  m.kill_quad(qa);
  m.kill_quad(qb);
  m.add_quad(h[i], h[i + 1], h[i + 2], h[(i + 3) % 6]);
  m.add_quad(h[(i + 3) % 6], h[(i + 4) % 6], h[(i + 5) % 6], h[i]);
  return true;
}

}  // namespace

int swap_edges(PaveMesh& m, double min_quality) {
  int changes = 0;
  for (int pass = 0; pass < 10; ++pass) {
    int c = 0;
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      if (!m.quad_alive[q]) continue;
      for (int k = 0; k < 4; ++k) {
        const int u = m.quads[q][k], v = m.quads[q][(k + 1) % 4];
        if (m.nq[u].size() == 4 && m.nq[v].size() == 4) continue;  // nothing to gain around two regular nodes
        if (swap_edge(m, static_cast<int>(q), k, min_quality)) {
          ++c;
          break;
        }
      }
    }
    changes += c;
    if (c == 0) break;
  }
  return changes;
}

int cleanup_mesh(PaveMesh& m) {
  int changes = 0;
  for (int pass = 0; pass < 10; ++pass) {
    int c = 0;
    for (int n = 0; n < m.num_nodes(); ++n)
      if (!m.dead[n] && !m.fixed[n] && m.nq[n].size() == 2 && remove_doublet(m, n)) ++c;
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      if (!m.quad_alive[q]) continue;
      for (int i = 0; i < 2; ++i) {
        const auto& Q = m.quads[q];
        if (m.nq[Q[i]].size() == 3 && m.nq[Q[i + 2]].size() == 3 && collapse(m, static_cast<int>(q), i, false)) {
          ++c;
          break;
        }
      }
    }
    c += swap_edges(m, 0.3);
    changes += c;
    if (c == 0) break;
  }
  return changes;
}

/// The quads around free node v in counter-clockwise order, and for each its first edge's far node
/// (quad j spans the angle from spoke j to spoke j+1). False if they do not make one closed fan.
bool node_fan(const PaveMesh& m, int v, std::vector<int>& fan, std::vector<int>& spokes) {
  fan.clear();
  spokes.clear();
  const std::size_t k = m.nq[v].size();
  if (k == 0) return false;
  auto at = [&](int q) {
    int i = 0;
    while (m.quads[q][i] != v) ++i;
    return i;
  };
  int q = m.nq[v][0];
  for (std::size_t step = 0; step < k; ++step) {
    const int i = at(q);
    fan.push_back(q);
    spokes.push_back(m.quads[q][(i + 1) % 4]);
    const int next_spoke = m.quads[q][(i + 3) % 4];
    int found = -1;
    for (int r : m.nq[v])
      if (r != q && m.quads[r][(at(r) + 1) % 4] == next_spoke) found = r;
    if (found < 0) return false;
    q = found;
  }
  return q == fan[0];
}

/// The inverse of a diagonal collapse (quad count + 1): a free node v of valence >= 4 is split along two
/// of its edges (to a and b, with at least 2 quads on each side) into v, which keeps the quads on one
/// side, and a new node with the others; the quad (a, v, b, v') fills the opening. Both are placed
/// halfway to the centroid of their side's quads. The split whose quads are best (>= 0.15) is made.
/// @return false if there is none.
bool split_node(PaveMesh& m) {
  struct Best {
    int v = -1, s = 0, t = 0;
    double quality = 0;
    Vec2 x1, x2;
  } best;
  std::vector<int> fan, spokes;
  auto centroid = [&](int q) {
    const auto& Q = m.quads[q];
    return (m.p[Q[0]] + m.p[Q[1]] + m.p[Q[2]] + m.p[Q[3]]) * 0.25;
  };
  for (int v = 0; v < m.num_nodes(); ++v) {
    if (m.dead[v] || m.fixed[v] || m.nq[v].size() < 4 || !node_fan(m, v, fan, spokes)) continue;
    const int k = static_cast<int>(fan.size());
    for (int s = 0; s < k; ++s)
      for (int len = 2; len <= k - 2; ++len) {
        const int t = (s + len) % k;
        const int a = spokes[s], b = spokes[t];
        if (a == b) continue;
        Vec2 c1, c2;
        for (int j = 0; j < k; ++j) ((j - s + k) % k < len ? c1 : c2) += centroid(fan[j]);
        const Vec2 x1 = m.p[v] + (c1 * (1.0 / len) - m.p[v]) * 0.5;
        const Vec2 x2 = m.p[v] + (c2 * (1.0 / (k - len)) - m.p[v]) * 0.5;
        double q = pf_quad_quality(m.p[a], x1, m.p[b], x2);
        for (int j = 0; j < k && q >= 0.15; ++j) q = std::min(q, m.quality_with(fan[j], v, (j - s + k) % k < len ? x1 : x2));
        if (q >= 0.15 && q > best.quality) best = {v, s, t, q, x1, x2};
      }
  }
  if (best.v < 0) return false;
  const int v = best.v;
  node_fan(m, v, fan, spokes);
  const int k = static_cast<int>(fan.size()), len = (best.t - best.s + k) % k;
  const int w = m.add_node(best.x2, false, m.ref[v], m.depth[v], -1);
  for (int j = 0; j < k; ++j) {
    if ((j - best.s + k) % k < len) continue;
    const int r = fan[j];
    for (int& u : m.quads[r])
      if (u == v) u = w;
    auto& l = m.nq[v];
    l.erase(std::remove(l.begin(), l.end(), r), l.end());
    m.nq[w].push_back(r);
  }
  m.p[v] = best.x1;
  m.add_quad(spokes[best.s], v, spokes[best.t], w);
  return true;
}

/// Flip the quad-count parity by one collapse (the one that leaves the fewest irregular nodes), else
/// (no collapse possible: every quad has a boundary node on both diagonals, small faces) by one node split.
bool flip_parity(PaveMesh& m) {
  int best_q = -1, best_i = 0, best_cost = 1 << 30;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    if (!m.quad_alive[q]) continue;
    const auto& Q = m.quads[q];
    for (int i = 0; i < 2; ++i) {
      const int v0 = Q[i], v1 = Q[i + 1], v2 = Q[i + 2], v3 = Q[(i + 3) % 4];
      if (m.fixed[v0] || m.fixed[v2]) continue;
      const int a0 = static_cast<int>(m.nq[v0].size()), a2 = static_cast<int>(m.nq[v2].size());
      const int a1 = static_cast<int>(m.nq[v1].size()), a3 = static_cast<int>(m.nq[v3].size());
      int after = irregular(m, v0, a0 + a2 - 2) + irregular(m, v1, a1 - 1) + irregular(m, v3, a3 - 1);
      int before = irregular(m, v0, a0) + irregular(m, v2, a2) + irregular(m, v1, a1) + irregular(m, v3, a3);
      int cost = after - before;
      if (cost < best_cost) best_cost = cost, best_q = static_cast<int>(q), best_i = i;
    }
  }
  if (best_q >= 0) {
    if (collapse(m, best_q, best_i, true)) return true;
    // the best one was refused on shape: try the others in order
    for (std::size_t q = 0; q < m.quads.size(); ++q)
      if (m.quad_alive[q])
        for (int i = 0; i < 2; ++i)
          if (collapse(m, static_cast<int>(q), i, true)) return true;
  }
  return split_node(m);
}

}  // namespace hexloom::surfmesh::detail

/// Smoothing of the advancing-front paver (FASTQ rowsmo.f, filsmo.f; Blacker & Stephenson 1991).
/// Row smoothing moves the free front nodes of a new row to the isoparametric target (the mean of
/// the parallelogram completions of their quads), kept at the layer thickness from their source node;
/// interior nodes get the length-weighted Laplacian dx = sum d_j |d_j| / sum |d_j|. After the fill a
/// global length-weighted Laplacian runs, then a quality-driven pass (pattern search on the worst
/// scaled Jacobian around each poor node). Every move is guarded: it must not push a quad below the
/// smaller of 0.1 and its current worst.
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {
namespace {

double worst_around(const PaveMesh& m, int n, Vec2 x) {
  double w = 1;
  for (int q : m.nq[n]) w = std::min(w, m.quality_with(q, n, x));
  return w;
}

void neighbours(const PaveMesh& m, int n, std::vector<int>& out) {
  out.clear();
  for (int q : m.nq[n]) {
    const auto& Q = m.quads[q];
    for (int c = 0; c < 4; ++c)
      if (Q[c] == n) {
        for (int u : {Q[(c + 1) % 4], Q[(c + 3) % 4]})
          if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
      }
  }
}

/// A front node moved to y must not make its front edges cross other front edges.
bool front_edges_clear(const PaveMesh& m, int n, Vec2 y) {
  if (!m.on_front(n)) return true;
  const int a = m.prv[n], b = m.nxt[n];
  const double r = std::max(norm(m.p[a] - y), norm(m.p[b] - y)) + 2 * m.cell;
  bool ok = true;
  m.near(y, r, [&](int f) {
    const int g = m.nxt[f];
    if (!ok || f == n || g == n) return;
    if ((f != a && g != a && pf_segments_cross(m.p[a], y, m.p[f], m.p[g])) ||
        (f != b && g != b && pf_segments_cross(y, m.p[b], m.p[f], m.p[g])))
      ok = false;
  });
  return ok;
}

/// Guarded move of n towards x; returns the distance moved.
double guarded_move(PaveMesh& m, int n, Vec2 x) {
  const Vec2 old = m.p[n];
  if (norm(x - old) <= 0) return 0;
  const double floor_q = std::min(0.1, worst_around(m, n, old));
  for (double f : {1.0, 0.5, 0.25}) {
    Vec2 y = old + (x - old) * f;
    if (worst_around(m, n, y) >= floor_q && front_edges_clear(m, n, y)) {
      m.move(n, y);
      return norm(y - old);
    }
  }
  return 0;
}

Vec2 laplacian_target(const PaveMesh& m, int n, std::vector<int>& nb) {
  neighbours(m, n, nb);
  Vec2 acc;
  double ws = 0;
  for (int j : nb) {
    Vec2 d = m.p[j] - m.p[n];
    double w = norm(d);
    acc += d * w;
    ws += w;
  }
  return ws > 0 ? m.p[n] + acc * (1.0 / ws) : m.p[n];
}

Vec2 front_target(const PaveMesh& m, int n) {
  Vec2 t;
  int k = 0;
  for (int q : m.nq[n]) {
    const auto& Q = m.quads[q];
    for (int c = 0; c < 4; ++c)
      if (Q[c] == n) {
        t += m.p[Q[(c + 1) % 4]] + m.p[Q[(c + 3) % 4]] - m.p[Q[(c + 2) % 4]];
        ++k;
      }
  }
  if (k == 0) return m.p[n];
  t = t * (1.0 / k);
  const int F = m.from[n];
  if (F >= 0 && !m.dead[F] && m.thick[n] > 0 && m.edge_count(n) == 3) {
    Vec2 d = t - m.p[F];
    double l = norm(d);
    if (l > 0) t = m.p[F] + d * (m.thick[n] / l);
  }
  return t;
}

}  // namespace

void smooth_local(PaveMesh& m, const std::vector<int>& nodes, int sweeps) {
  std::vector<int> set;
  std::unordered_set<int> seen;
  std::vector<int> nb;
  for (int n : nodes) {
    if (n < 0 || m.dead[n]) continue;
    if (seen.insert(n).second) set.push_back(n);
    neighbours(m, n, nb);
    for (int u : nb)
      if (seen.insert(u).second) set.push_back(u);
  }
  for (int s = 0; s < sweeps; ++s)
    for (int n : set) {
      if (m.fixed[n] || m.dead[n] || m.nq[n].empty()) continue;
      Vec2 t = m.on_front(n) ? front_target(m, n) : laplacian_target(m, n, nb);
      if (m.on_front(n)) t = (m.p[n] + t) * 0.5;
      guarded_move(m, n, t);
    }
}

void smooth_global(PaveMesh& m, int sweeps) {
  std::vector<int> nb;
  double mean = 0;
  int cnt = 0;
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    if (m.quad_alive[q]) {
      const auto& Q = m.quads[q];
      for (int c = 0; c < 4; ++c) mean += norm(m.p[Q[(c + 1) % 4]] - m.p[Q[c]]), ++cnt;
    }
  mean = cnt ? mean / cnt : 1.0;
  for (int s = 0; s < sweeps; ++s) {
    double moved = 0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      if (m.fixed[n] || m.dead[n] || m.nq[n].empty()) continue;
      moved = std::max(moved, guarded_move(m, n, laplacian_target(m, n, nb)));
    }
    if (moved < 0.02 * mean) break;
  }
  // quality-driven pass
  for (int pass = 0; pass < 2; ++pass)
    for (int n = 0; n < m.num_nodes(); ++n) {
      if (m.fixed[n] || m.dead[n] || m.nq[n].empty()) continue;
      double cur = worst_around(m, n, m.p[n]);
      if (cur > 0.6) continue;
      neighbours(m, n, nb);
      double h = 0;
      for (int j : nb) h += norm(m.p[j] - m.p[n]);
      h = 0.2 * h / std::max<std::size_t>(1, nb.size());
      Vec2 x = m.p[n];
      for (int it = 0; it < 30 && h > 1e-9 * mean; ++it) {
        bool improved = false;
        for (Vec2 d : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}, Vec2{0.7, 0.7}, Vec2{-0.7, 0.7},
                       Vec2{0.7, -0.7}, Vec2{-0.7, -0.7}}) {
          double w = worst_around(m, n, x + d * h);
          if (w > cur + 1e-9) {
            cur = w;
            x = x + d * h;
            improved = true;
            break;
          }
        }
        if (!improved) h *= 0.5;
      }
      m.move(n, x);
    }
}

}  // namespace hexloom::surfmesh::detail

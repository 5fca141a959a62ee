/// Closure of the last small loops of the advancing-front paver (FASTQ close2.f, close4.f,
/// close6.f; Blacker & Stephenson 1991). A loop of 2 nodes is already closed (its two edges are one);
/// a loop of 4..10 nodes is filled either without interior nodes (the best split of the polygon into
/// quads by diagonals, found by dynamic programming over sub-chains of even length) or with one centre
/// node joined to every other loop node (6 nodes: 3 quads, 8: 4, 10: 5) or, for 6 nodes, two centre
/// nodes (the 3-1-1-1 fill of close6.f, 4 quads), whichever is better shaped.
#include <algorithm>
#include <functional>
#include <map>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {
namespace {

struct Split {
  double q = -2;
  int k = -1, l = -1;
};

/// Best quad split of the polygon P (counter-clockwise) without interior nodes.
double best_split(const std::vector<Vec2>& P, std::vector<std::array<int, 4>>& out) {
  const int n = static_cast<int>(P.size());
  std::vector<std::vector<Split>> f(n, std::vector<Split>(n));
  for (int len = 1; len < n; len += 2)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      Split& s = f[i][j];
      if (len == 1) {
        s.q = 1;
        continue;
      }
      for (int k = i + 1; k < j; k += 2)
        for (int l = k + 1; l < j; l += 2) {
          double q = pf_quad_quality(P[i], P[k], P[l], P[j]);
          q = std::min({q, f[i][k].q, f[k][l].q, f[l][j].q});
          if (q > s.q) s = {q, k, l};
        }
    }
  std::function<void(int, int)> emit = [&](int i, int j) {
    if (j - i <= 1) return;
    const Split& s = f[i][j];
    out.push_back({i, s.k, s.l, j});
    emit(i, s.k);
    emit(s.k, s.l);
    emit(s.l, j);
  };
  if (f[0][n - 1].q > -2) emit(0, n - 1);
  return f[0][n - 1].q;
}

/// Fan of quads (v[2i+par], v[2i+1+par], v[2i+2+par], c) around a centre; the centre is improved by
/// a small pattern search on the worst quad.
double best_fan(const std::vector<Vec2>& P, int par, Vec2& c) {
  const int n = static_cast<int>(P.size());
  auto worst = [&](Vec2 x) {
    double w = 1;
    for (int i = 0; i < n / 2; ++i) {
      int a = (2 * i + par) % n, b = (a + 1) % n, d = (a + 2) % n;
      w = std::min(w, pf_quad_quality(P[a], P[b], P[d], x));
    }
    return w;
  };
  c = {};
  for (Vec2 x : P) c += x * (1.0 / n);
  double cur = worst(c), h = 0;
  for (int i = 0; i < n; ++i) h += norm(P[(i + 1) % n] - P[i]);
  h *= 0.05;
  for (int it = 0; it < 40 && h > 1e-12; ++it) {
    bool better = false;
    for (Vec2 d : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}}) {
      double w = worst(c + d * h);
      if (w > cur) {
        cur = w;
        c = c + d * h;
        better = true;
        break;
      }
    }
    if (!better) h *= 0.5;
  }
  return cur;
}

/// FASTQ's 3-1-1-1 hexagon (close6.f): two centre nodes between the 3-edge side w0..w3 and the
/// opposite edge w4 w5, four quads. Best rotation; `c` gets the two centre nodes.
double best_two_centres(const std::vector<Vec2>& P, int& rot, std::array<Vec2, 2>& c) {
  double best = -2;
  for (int r = 0; r < 6; ++r) {
    Vec2 w[6];
    for (int i = 0; i < 6; ++i) w[i] = P[(r + i) % 6];
    const Vec2 b1 = w[5] + (w[4] - w[5]) * (1.0 / 3), b2 = w[5] + (w[4] - w[5]) * (2.0 / 3);
    const Vec2 c1 = (w[1] + b1) * 0.5, c2 = (w[2] + b2) * 0.5;
    double q = std::min({pf_quad_quality(w[0], w[1], c1, w[5]), pf_quad_quality(w[1], w[2], c2, c1),
                         pf_quad_quality(w[2], w[3], w[4], c2), pf_quad_quality(c1, c2, w[4], w[5])});
    if (q > best) best = q, rot = r, c = {c1, c2};
  }
  return best;
}

}  // namespace

double closure_quality(const std::vector<Vec2>& P) {
  const int n = static_cast<int>(P.size());
  if (n == 2) return 1;
  if (n % 2 != 0 || n > 16) return -2;
  std::vector<std::array<int, 4>> split;
  double q = best_split(P, split);
  if (n >= 6 && n <= 10)
    for (int t = 0; t < 2; ++t) {
      Vec2 c;
      q = std::max(q, best_fan(P, t, c));
    }
  if (n == 6) {
    int r = 0;
    std::array<Vec2, 2> c;
    q = std::max(q, best_two_centres(P, r, c));
  }
  return q;
}

bool close_loop(PaveMesh& m, int id, double min_quality, PaveFrontStats& st) {
  std::vector<int> v = m.loop_nodes(id);
  const int n = static_cast<int>(v.size());
  auto finish = [&]() {
    for (int x : v) m.loop_of[x] = -1;
    m.kill_loop(id);
    ++st.closures;
  };
  if (n == 2) {
    finish();
    return true;
  }
  if (n % 2 != 0 || n > 16) return false;
  std::vector<Vec2> P;
  for (int x : v) P.push_back(m.p[x]);
  std::vector<std::array<int, 4>> split;
  const double qs = best_split(P, split);
  double qf = -2;
  int par = 0;
  Vec2 centre;
  if (n >= 6 && n <= 10) {
    for (int t = 0; t < 2; ++t) {
      Vec2 c;
      double q = best_fan(P, t, c);
      if (q > qf) qf = q, par = t, centre = c;
    }
  }
  // prefer the split (no new irregular node) unless the fan is clearly better
  if (qs >= min_quality && qs + 0.15 >= qf) {
    for (const auto& q : split) m.add_quad(v[q[0]], v[q[1]], v[q[2]], v[q[3]]);
    finish();
    return true;
  }
  if (n == 6) {
    int r = 0;
    std::array<Vec2, 2> c2;
    const double q2 = best_two_centres(P, r, c2);
    if (q2 >= min_quality && q2 > qf + 0.1 && q2 > qs) {
      double ref = 0;
      int dep = 0;
      for (int x : v) ref += m.ref[x] / n, dep = std::max(dep, m.depth[x]);
      const int a = m.add_node(c2[0], false, ref, dep + 1, -1), b = m.add_node(c2[1], false, ref, dep + 1, -1);
      int w[6];
      for (int i = 0; i < 6; ++i) w[i] = v[(r + i) % 6];
      m.add_quad(w[0], w[1], a, w[5]);
      m.add_quad(w[1], w[2], b, a);
      m.add_quad(w[2], w[3], w[4], b);
      m.add_quad(a, b, w[4], w[5]);
      finish();
      return true;
    }
  }
  if (qf >= min_quality) {
    double r = 0;
    int dep = 0;
    for (int x : v) r += m.ref[x] / n, dep = std::max(dep, m.depth[x]);
    const int c = m.add_node(centre, false, r, dep + 1, -1);
    for (int i = 0; i < n / 2; ++i) {
      int a = (2 * i + par) % n, b = (a + 1) % n, d = (a + 2) % n;
      m.add_quad(v[a], v[b], v[d], c);
    }
    finish();
    return true;
  }
  return false;
}

bool reopen_and_close(PaveMesh& m, int id, PaveFrontStats& st) {
  for (int round = 0; round < 3; ++round) {
    if (!m.loops[id].alive) return true;
    std::vector<int> v = m.loop_nodes(id);
    const int n = static_cast<int>(v.size());
    if (n > 16) return false;
    // candidate: a quad (v_{i+1}, v_i, y, x) behind front edge v_i -> v_{i+1} with free, interior x and y
    double best = -3;
    int best_i = -1, best_q = -1, bx = -1, by = -1;
    for (int i = 0; i < n; ++i) {
      const int u = v[i], w = v[(i + 1) % n];
      for (int q : m.nq[u]) {
        auto Q = m.quads[q];
        int c = 0;
        while (Q[c] != w) ++c;
        if (Q[(c + 1) % 4] != u) continue;
        const int y = Q[(c + 2) % 4], x = Q[(c + 3) % 4];
        if (m.fixed[x] || m.fixed[y] || m.on_front(x) || m.on_front(y)) continue;
        std::vector<Vec2> P;
        for (int j = 0; j <= i; ++j) P.push_back(m.p[v[j]]);
        P.push_back(m.p[y]);
        P.push_back(m.p[x]);
        for (int j = i + 1; j < n; ++j) P.push_back(m.p[v[j]]);
        const double qq = P.size() <= 16 ? closure_quality(P) : -2;
        if (qq > best) best = qq, best_i = i, best_q = q, bx = x, by = y;
      }
    }
    if (best_q < 0) return false;
    const int u = v[best_i], w = v[(best_i + 1) % n];
    m.kill_quad(best_q);
    m.nxt[u] = by;
    m.prv[by] = u;
    m.nxt[by] = bx;
    m.prv[bx] = by;
    m.nxt[bx] = w;
    m.prv[w] = bx;
    m.loops[id].head = u;
    m.relabel(id);
    for (int z : {bx, by})
      if (m.key_of(m.p[z]) != m.cell_of[z]) m.grid_insert(z);
    if (best >= 0.2 && close_loop(m, id, 0.2, st)) return true;
  }
  return false;
}

}  // namespace hexloom::surfmesh::detail

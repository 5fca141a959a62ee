/// Intersection detection and joining of fronts (FASTQ pcross.f, colaps.f, sew2.f; Blacker &
/// Stephenson 1991). Facing front edges (a,b) and (c,d) closer than a factor of the local size are
/// joined by the quad (a,b,c,d): two loops merge into one of n1 + n2 nodes, or one loop splits into
/// two, taken only when both parts are even (so every loop stays closable with quads). Candidates
/// come from the front grid, so the search is local.
#include <algorithm>
#include <cmath>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {
namespace {

struct Candidate {
  double score;
  int a, c;
};

bool new_edge_crosses(const PaveMesh& m, int u, int v) {
  const Vec2 x0 = m.p[u], x1 = m.p[v];
  bool crossed = false;
  m.near((x0 + x1) * 0.5, 0.5 * norm(x1 - x0) + 2 * m.cell, [&](int f) {
    int g = m.nxt[f];
    if (crossed || f == u || f == v || g == u || g == v) return;
    if (pf_segments_cross(x0, x1, m.p[f], m.p[g])) crossed = true;
  });
  return crossed;
}

}  // namespace

bool join_fronts(PaveMesh& m, const std::vector<int>& nodes, double factor, const PaveFrontOptions& opt,
                 PaveFrontStats& st, std::vector<int>& new_loops) {
  (void)opt;
  std::vector<Candidate> cand;
  for (int a : nodes) {
    if (m.dead[a] || !m.on_front(a)) continue;
    const int b = m.nxt[a];
    const Vec2 pa = m.p[a], pb = m.p[b];
    const double lab = norm(pb - pa);
    const double h0 = std::max(lab, m.ref[a]);
    m.near((pa + pb) * 0.5, factor * h0 * 1.5 + m.cell, [&](int c) {
      const int d = m.nxt[c];
      if (c == a || c == b || d == a || d == b) return;
      const Vec2 pc = m.p[c], pd = m.p[d];
      const double lcd = norm(pd - pc);
      if (lab <= 0 || lcd <= 0) return;
      if (dot(pb - pa, pd - pc) / (lab * lcd) > -0.5) return;
      if (cross(pb - pa, pc - pa) <= 0 || cross(pb - pa, pd - pa) <= 0) return;
      if (cross(pd - pc, pa - pc) <= 0 || cross(pd - pc, pb - pc) <= 0) return;
      const double dist = 0.5 * (norm(pc - pb) + norm(pa - pd));
      const double h = std::max(0.5 * (lab + lcd), 0.5 * (m.ref[a] + m.ref[c]));
      if (dist > factor * h) return;
      const double q = pf_quad_quality(pa, pb, pc, pd);
      if (q < 0.25) return;
      cand.push_back({dist / h - 0.5 * q, a, c});
    });
  }
  std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
  int tried = 0;
  for (const Candidate& k : cand) {
    if (++tried > 16) break;
    const int a = k.a, b = m.nxt[a], c = k.c, d = m.nxt[c];
    if (!m.on_front(a) || !m.on_front(c)) continue;
    const int la = m.loop_of[a], lc = m.loop_of[c];
    if (la == lc) {
      // split: [b..c] and [d..a] must both be even with at least 4 nodes
      int cnt = 0;
      bool found = false;
      for (int n = b; cnt <= m.loops[la].size; n = m.nxt[n]) {
        ++cnt;
        if (n == c) {
          found = true;
          break;
        }
        if (n == a) break;
      }
      if (!found) continue;
      const int other = m.loops[la].size - cnt;
      if (cnt % 2 != 0 || cnt < 4 || other < 4) continue;
      // a part small enough to be closed next must be closable
      auto part_ok = [&](int from, int to, int count) {
        if (count > 6) return true;
        std::vector<Vec2> P;
        for (int n = from;; n = m.nxt[n]) {
          P.push_back(m.p[n]);
          if (n == to) break;
        }
        return closure_quality(P) >= 0.2;
      };
      if (!part_ok(b, c, cnt) || !part_ok(d, a, other)) continue;
    }
    if (new_edge_crosses(m, b, c) || new_edge_crosses(m, d, a)) continue;
    m.add_quad(a, b, c, d);
    m.nxt[a] = d;
    m.prv[d] = a;
    m.nxt[c] = b;
    m.prv[b] = c;
    if (la == lc) {
      m.loops[la].head = b;
      m.relabel(la);
      const int nl = m.make_loop(d);
      new_loops.push_back(la);
      new_loops.push_back(nl);
      ++st.splits;
    } else {
      const int keep = m.loops[la].size >= m.loops[lc].size ? la : lc, gone = keep == la ? lc : la;
      m.loops[keep].size += m.loops[gone].size;
      // relabel the nodes of the absorbed loop only
      int start = gone == lc ? d : b, stop = gone == lc ? c : a;
      for (int n = start;; n = m.nxt[n]) {
        m.loop_of[n] = keep;
        if (n == stop) break;
      }
      m.kill_loop(gone);
      new_loops.push_back(keep);
      ++st.joins;
    }
    return true;
  }
  return false;
}

}  // namespace hexloom::surfmesh::detail

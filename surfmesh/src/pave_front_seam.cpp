/// Seams of the advancing-front paver (FASTQ pinch.f; Blacker & Stephenson 1991): at a small front
/// angle at N1 the neighbours N0 and N2 are merged, so the two front edges become one and N1 leaves
/// the front (front -2). Fixed nodes never move; two fixed neighbours are never merged; N1 itself may be
/// fixed only with PaveFrontOptions::seam_fixed (its front edge to a fixed neighbour is then a boundary
/// edge that the merged quads cover).
#include <algorithm>
#include <numbers>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {
namespace {

bool share_quad(const PaveMesh& m, int a, int b) {
  for (int q : m.nq[a])
    for (int v : m.quads[q])
      if (v == b) return true;
  return false;
}

/// Quality of every quad around `gone` and `keep` once `gone` is merged into `keep` placed at x.
double merged_quality(const PaveMesh& m, int gone, int keep, Vec2 x) {
  double w = 1;
  for (int n : {gone, keep})
    for (int q : m.nq[n]) {
      Vec2 v[4];
      for (int c = 0; c < 4; ++c) {
        int u = m.quads[q][c];
        v[c] = (u == gone || u == keep) ? x : m.p[u];
      }
      w = std::min(w, pf_quad_quality(v[0], v[1], v[2], v[3]));
    }
  return w;
}

}  // namespace

int seam_small_angles(PaveMesh& m, std::vector<int> nodes, const PaveFrontOptions& opt, std::vector<int>& new_loops) {
  (void)new_loops;
  const double limit = opt.seam_angle * std::numbers::pi / 180.0;
  int count = 0;
  for (std::size_t it = 0; it < nodes.size() && it < 100000; ++it) {
    const int n1 = nodes[it];
    if (m.dead[n1] || !m.on_front(n1)) continue;
    const int id = m.loop_of[n1];
    if (m.loops[id].size < 4) continue;
    const double th = m.angle(n1);
    const double lim = m.edge_count(n1) >= 5 ? 1.6 * limit : limit;
    if (th >= lim || (m.fixed[n1] && !opt.seam_fixed)) continue;
    const int n0 = m.prv[n1], n2 = m.nxt[n1];
    if (m.fixed[n0] && m.fixed[n2]) continue;
    if (share_quad(m, n0, n2)) continue;
    const int keep = m.fixed[n2] ? n2 : n0, gone = keep == n0 ? n2 : n0;
    // the kept node goes to the midpoint when both are free and its new front edges cross nothing
    Vec2 x = m.p[keep];
    if (!m.fixed[keep]) {
      const Vec2 mid = (m.p[n0] + m.p[n2]) * 0.5;
      const int a = gone == n2 ? m.prv[n0] : m.prv[n0];
      const int b = gone == n2 ? m.nxt[n2] : m.nxt[n2];
      bool ok = true;
      m.near(mid, std::max(norm(m.p[a] - mid), norm(m.p[b] - mid)) + 2 * m.cell, [&](int f) {
        const int g = m.nxt[f];
        for (int u : {n0, n1, n2}) if (f == u || g == u) return;
        if (!ok) return;
        if ((f != a && g != a && pf_segments_cross(m.p[a], mid, m.p[f], m.p[g])) ||
            (f != b && g != b && pf_segments_cross(mid, m.p[b], m.p[f], m.p[g])))
          ok = false;
      });
      if (ok) x = mid;
    }
    if (merged_quality(m, gone, keep, x) < 0.05) continue;
    // relink the front without n1 and gone
    if (gone == n2) {
      const int n3 = m.nxt[n2];
      m.nxt[n0] = n3;
      m.prv[n3] = n0;
    } else {
      const int nm = m.prv[n0];
      m.nxt[nm] = n2;
      m.prv[n2] = nm;
    }
    m.loop_of[n1] = -1;
    m.merge_node(gone, keep);
    m.move(keep, x);
    m.loops[id].head = keep;
    m.loops[id].size -= 2;
    ++count;
    if (m.loops[id].size <= 2) {
      // the last two edges coincide: the loop is closed
      int a = m.loops[id].head, b = m.nxt[a];
      m.loop_of[a] = m.loop_of[b] = -1;
      m.kill_loop(id);
      continue;
    }
    nodes.push_back(keep);
    nodes.push_back(m.prv[keep]);
    nodes.push_back(m.nxt[keep]);
  }
  return count;
}

}  // namespace hexloom::surfmesh::detail

/// Driver of the advancing-front paver (T. D. Blacker, M. B. Stephenson, IJNME 32:811-847, 1991;
/// structure of FASTQ's paving.f): link every boundary loop into a front, then take the loops in turn
/// and add rows (with tucks, wedges, seams and joins of facing fronts) until every loop is small
/// enough to be closed; then smooth, clean up, fix the quad-count parity, smooth again and check.
#include "detail/pave_front.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <unordered_map>

namespace hexloom::surfmesh::detail {
namespace {

bool point_in_loop(const PaveMesh& m, int id, Vec2 x) {
  bool in = false;
  int n = m.loops[id].head;
  do {
    Vec2 a = m.p[n], b = m.p[m.nxt[n]];
    if ((a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    n = m.nxt[n];
  } while (n != m.loops[id].head);
  return in;
}

bool closable(const PaveMesh& m, int id) {
  if (m.loop_area(id) <= 0) return false;
  for (std::size_t o = 0; o < m.loops.size(); ++o) {
    if (static_cast<int>(o) == id || !m.loops[o].alive) continue;
    if (point_in_loop(m, id, m.p[m.loops[o].head])) return false;
  }
  return true;
}

struct EdgeKey {
  std::size_t operator()(const std::pair<int, int>& e) const noexcept {
    return std::hash<long long>()((static_cast<long long>(e.first) << 32) ^ e.second);
  }
};

}  // namespace

PaveFrontResult pave_front(const std::vector<std::vector<Vec2>>& loops, const PaveFrontOptions& opt) {
  PaveMesh m;
  std::size_t B = 0;
  double sum_edge = 0, area = 0;
  for (const auto& L : loops) {
    const std::size_t N = L.size();
    if (N < 2) throw PaveFailure("a loop has fewer than 2 nodes");
    for (std::size_t i = 0; i < N; ++i) {
      double e0 = norm(L[i] - L[(i + N - 1) % N]), e1 = norm(L[(i + 1) % N] - L[i]);
      m.add_node(L[i], true, 0.5 * (e0 + e1), 0, -1);
      sum_edge += e1;
      area += 0.5 * cross(L[i], L[(i + 1) % N]);
    }
    B += N;
  }
  if (B % 2 != 0) throw PaveFailure(fmt::format("the boundary has an odd number of nodes ({})", B));
  const double mean_edge = sum_edge / static_cast<double>(B);
  m.cell = std::max(1e-12, mean_edge);
  {
    int base = 0;
    for (const auto& L : loops) {
      const int N = static_cast<int>(L.size());
      for (int i = 0; i < N; ++i) {
        m.nxt[base + i] = base + (i + 1) % N;
        m.prv[base + i] = base + (i + N - 1) % N;
      }
      m.make_loop(base);
      base += N;
    }
  }
  for (int n = 0; n < m.num_nodes(); ++n) m.grid_insert(n);
  PaveFrontResult res;
  PaveFrontStats& st = res.stats;
  const std::size_t max_quads = static_cast<std::size_t>(20.0 * std::abs(area) / (mean_edge * mean_edge)) + 20 * B + 1000;
  std::deque<int> queue;
  std::vector<char> queued;
  std::vector<int> cursor;
  auto enqueue = [&](int id) {
    if (queued.size() < m.loops.size()) queued.resize(m.loops.size(), 0), cursor.resize(m.loops.size(), -1);
    if (!queued[id]) queued[id] = 1, queue.push_back(id);
  };
  for (std::size_t l = 0; l < m.loops.size(); ++l) enqueue(static_cast<int>(l));
  std::vector<int> touched, new_loops, front_nodes;
  while (!queue.empty()) {
    const int id = queue.front();
    queue.pop_front();
    queued[id] = 0;
    if (!m.loops[id].alive) continue;
    if (m.quads.size() > max_quads)
      throw PaveFailure(fmt::format("no convergence after {} quads ({} rows)", m.quads.size(), st.rows));
    const int size = m.loops[id].size;
    if (size <= 10 && closable(m, id)) {
      if (close_loop(m, id, size <= 6 ? 0.02 : 0.35, st)) continue;
      if (size <= 4) throw PaveFailure(fmt::format("a {}-node loop cannot be closed with a valid quad", size));
    }
    bool requeue = true;
    for (int r = 0; r < 4; ++r) {
      if (!m.loops[id].alive) {
        requeue = false;
        break;
      }
      if (m.loops[id].size <= 6 && closable(m, id)) break;
      touched.clear();
      new_loops.clear();
      if (!add_row(m, id, cursor[id], opt, st, touched)) {
        front_nodes = m.loop_nodes(id);
        bool joined = false;
        for (double f : {opt.join_factor, 2 * opt.join_factor, 3 * opt.join_factor})
          if ((joined = join_fronts(m, front_nodes, f, opt, st, new_loops))) break;
        if (!joined) {
          Vec2 x = m.p[m.loops[id].head];
          throw PaveFailure(fmt::format("no row can be added to a {}-node front near ({:.4g}, {:.4g})",
                                        m.loops[id].size, x.x, x.y));
        }
        for (int l : new_loops) enqueue(l);
        requeue = false;
        break;
      }
      smooth_local(m, touched, 2);
      st.seams += seam_small_angles(m, touched, opt, new_loops);
      front_nodes.clear();
      for (int n : touched)
        if (!m.dead[n] && m.on_front(n)) front_nodes.push_back(n);
      bool joined = false;
      while (join_fronts(m, front_nodes, opt.join_factor, opt, st, new_loops)) {
        joined = true;
        std::erase_if(front_nodes, [&](int n) { return !m.on_front(n); });
      }
      if (joined) {
        for (int l : new_loops) enqueue(l);
        requeue = false;
        break;
      }
    }
    if (requeue && m.loops[id].alive) enqueue(id);
  }
  // smoothing, cleanup, parity, smoothing
  smooth_global(m, opt.smooth_sweeps);
  if (opt.cleanup) st.cleanups = cleanup_mesh(m);
  std::size_t nquads = 0;
  for (char a : m.quad_alive) nquads += a ? 1 : 0;
  if (nquads % 2 != (B / 2) % 2) {
    if (!flip_parity(m)) throw PaveFailure("the quad count parity cannot be matched");
    ++st.cleanups;
  }
  smooth_global(m, opt.smooth_sweeps);
  // checks: shapes, and a conforming mesh whose boundary is exactly the loops
  double worst = 1;
  std::unordered_map<std::pair<int, int>, int, EdgeKey> edges;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    if (!m.quad_alive[q]) continue;
    worst = std::min(worst, m.quad_quality(static_cast<int>(q)));
    const auto& Q = m.quads[q];
    for (int c = 0; c < 4; ++c) ++edges[{Q[c], Q[(c + 1) % 4]}];
  }
  if (worst < opt.accept_quality)
    throw PaveFailure(fmt::format("the paved mesh has a quad of scaled Jacobian {:.3f} (2-D)", worst));
  for (const auto& [e, k] : edges) {
    const bool twin = edges.count({e.second, e.first}) != 0;
    if (k != 1) throw PaveFailure("a quad edge is used twice in the same direction");
    if (!twin && !(m.fixed[e.first] && m.fixed[e.second]))
      throw PaveFailure("the paved mesh has a free edge inside the face");
  }
  {
    int base = 0;
    for (const auto& L : loops) {
      const int N = static_cast<int>(L.size());
      for (int i = 0; i < N; ++i) {
        int a = base + i, b = base + (i + 1) % N;
        if (!edges.count({a, b}) || edges.count({b, a}))
          throw PaveFailure("the paved mesh does not conform to the boundary");
      }
      base += N;
    }
  }
  std::size_t boundary_edges = 0;
  for (const auto& [e, k] : edges)
    if (!edges.count({e.second, e.first})) ++boundary_edges;
  if (boundary_edges != B) throw PaveFailure("the paved mesh has extra boundary edges");
  // compact
  std::vector<int> remap(m.num_nodes(), -1);
  for (std::size_t i = 0; i < B; ++i) {
    remap[i] = static_cast<int>(i);
    res.points.push_back(m.p[i]);
  }
  for (int n = static_cast<int>(B); n < m.num_nodes(); ++n)
    if (!m.dead[n] && !m.nq[n].empty()) {
      remap[n] = static_cast<int>(res.points.size());
      res.points.push_back(m.p[n]);
    }
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    if (m.quad_alive[q]) {
      const auto& Q = m.quads[q];
      res.quads.push_back({remap[Q[0]], remap[Q[1]], remap[Q[2]], remap[Q[3]]});
    }
  return res;
}

}  // namespace hexloom::surfmesh::detail

/// Driver of the advancing-front paver (T. D. Blacker, M. B. Stephenson, IJNME 32:811-847, 1991;
/// structure of FASTQ's paving.f): link every boundary loop into a front, then take the loops in turn
/// and add rows (with tucks, wedges, seams and joins of facing fronts) until every loop is small
/// enough to be closed; then smooth, clean up, fix the quad-count parity, smooth again and check.
#include "detail/pave_front.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <fmt/format.h>
#include <unordered_map>

namespace hexloom::surfmesh::detail {
namespace {

bool closable(const PaveMesh& m, int id) {
  if (m.loop_area(id) <= 0) return false;
  for (std::size_t o = 0; o < m.loops.size(); ++o) {
    if (static_cast<int>(o) == id || !m.loops[o].alive) continue;
    if (point_in_loop(m, id, m.p[m.loops[o].head])) return false;
  }
  return true;
}

/// Debugging aid: with HEXLOOM_PAVE_DUMP=<file> the working mesh and fronts are written there on failure.
[[noreturn]] void fail(const PaveMesh& m, const std::string& msg) {
  if (const char* path = std::getenv("HEXLOOM_PAVE_DUMP")) {
    if (std::FILE* f = std::fopen(path, "w")) {
      for (int n = 0; n < m.num_nodes(); ++n) std::fprintf(f, "N %.9g %.9g\n", m.p[n].x, m.p[n].y);
      for (std::size_t q = 0; q < m.quads.size(); ++q)
        if (m.quad_alive[q])
          std::fprintf(f, "Q %d %d %d %d\n", m.quads[q][0], m.quads[q][1], m.quads[q][2], m.quads[q][3]);
      for (std::size_t l = 0; l < m.loops.size(); ++l)
        if (m.loops[l].alive) {
          std::fprintf(f, "F");
          for (int n : m.loop_nodes(static_cast<int>(l))) std::fprintf(f, " %d", n);
          std::fprintf(f, "\n");
        }
      std::fprintf(f, "M %s\n", msg.c_str());
      std::fclose(f);
    }
  }
  throw PaveFailure(msg);
}

/// Debugging aid (HEXLOOM_PAVE_TRACE): true if two front edges cross (quadratic; small cases only).
bool fronts_cross(const PaveMesh& m) {
  std::vector<int> f;
  for (std::size_t l = 0; l < m.loops.size(); ++l)
    if (m.loops[l].alive)
      for (int n : m.loop_nodes(static_cast<int>(l))) f.push_back(n);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j) {
      int a = f[i], b = m.nxt[a], c = f[j], d = m.nxt[c];
      if (a == c || a == d || b == c || b == d) continue;
      if (pf_segments_cross(m.p[a], m.p[b], m.p[c], m.p[d])) return true;
    }
  return false;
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
    if (N < 2) fail(m, "a loop has fewer than 2 nodes");
    for (std::size_t i = 0; i < N; ++i) {
      double e0 = norm(L[i] - L[(i + N - 1) % N]), e1 = norm(L[(i + 1) % N] - L[i]);
      m.add_node(L[i], true, 0.5 * (e0 + e1), 0, -1);
      sum_edge += e1;
      area += 0.5 * cross(L[i], L[(i + 1) % N]);
    }
    B += N;
  }
  if (B % 2 != 0) fail(m, fmt::format("the boundary has an odd number of nodes ({})", B));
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
  const std::size_t expected = static_cast<std::size_t>(std::abs(area) / (mean_edge * mean_edge)) + 1;
  const std::size_t max_quads = static_cast<std::size_t>(opt.quad_budget_factor * static_cast<double>(expected)) + 4 * B + 100;
  std::size_t next_area_check = expected + expected / 4 + 4 * B;
  double last_covered = -1;
  double next_progress_cpu = thread_cpu_seconds() + opt.progress_seconds;
  std::deque<int> queue;
  std::vector<char> queued;
  std::vector<int> cursor;
  std::vector<char> is_hole;  // the loop still bounds a hole of the face (it may grow outwards)
  auto enqueue = [&](int id) {
    if (is_hole.size() < m.loops.size()) {
      const std::size_t old = is_hole.size();
      is_hole.resize(m.loops.size(), 0);
      for (std::size_t l = old; l < m.loops.size(); ++l)
        is_hole[l] = m.loops[l].alive && m.loop_area(static_cast<int>(l)) < 0;
    }
    if (queued.size() < m.loops.size()) queued.resize(m.loops.size(), 0), cursor.resize(m.loops.size(), -1);
    if (!queued[id]) queued[id] = 1, queue.push_back(id);
  };
  for (std::size_t l = 0; l < m.loops.size(); ++l) enqueue(static_cast<int>(l));
  std::vector<int> touched, new_loops, front_nodes;
  int blocked_rounds = 0;
  while (!queue.empty()) {
    const int id = queue.front();
    queue.pop_front();
    queued[id] = 0;
    if (!m.loops[id].alive) continue;
    if (m.quads.size() > max_quads)
      fail(m, fmt::format("no convergence after {} quads ({} rows; about {} expected)", m.quads.size(), st.rows, expected));
    if (m.quads.size() >= next_area_check) {
      // a front that only adds and removes rows (the area its live quads cover stops growing) or runs over the paved
      // part (they cover more than the face) fails here, long before the quad budget ends the run (a 25-hole plate:
      // 10,000 quads made, 1.8 s, where 1,300 fill the face; a filleted shaft's end face covered 6 times over)
      next_area_check += expected / 4 + 1;
      double covered = 0;
      for (std::size_t q = 0; q < m.quads.size(); ++q)
        if (m.quad_alive[q]) {
          const auto& Q = m.quads[q];
          for (int c = 0; c < 4; ++c) covered += 0.5 * cross(m.p[Q[c]], m.p[Q[(c + 1) % 4]]);
        }
      if (covered > 1.05 * std::abs(area))
        fail(m, fmt::format("the fronts overlap: {} quads made, the live ones cover {:.0f} % of the face ({} rows; about {} "
                            "quads expected)",
                            m.quads.size(), 100 * covered / std::abs(area), st.rows, expected));
      if (covered <= last_covered + 1e-9 * std::abs(area))
        fail(m, fmt::format("no progress: {} quads made, the live ones cover {:.1f} % of the face and no more ({} rows; "
                            "about {} quads expected)",
                            m.quads.size(), 100 * covered / std::abs(area), st.rows, expected));
      last_covered = covered;
    }
    if (thread_cpu_seconds() > opt.cpu_deadline)
      fail(m, fmt::format("the time budget ran out after {} quads ({} rows; about {} expected)", m.quads.size(), st.rows,
                          expected));
    if (opt.progress && thread_cpu_seconds() > next_progress_cpu) {
      opt.progress(m.quads.size(), expected);
      next_progress_cpu = thread_cpu_seconds() + opt.progress_seconds;
    }
    const int size = m.loops[id].size;
    if (size <= 16 && closable(m, id)) {
      if (close_loop(m, id, size <= 6 ? 0.2 : size <= 10 ? 0.35 : 0.45, st)) continue;
      if (size <= 6 && reopen_and_close(m, id, st)) continue;
      if (size <= 6 && close_loop(m, id, 0.02, st)) continue;
      if (size <= 6) fail(m, fmt::format("a {}-node loop cannot be closed with valid quads", size));
    }
    static const bool trace = std::getenv("HEXLOOM_PAVE_TRACE") != nullptr &&
                              std::string(std::getenv("HEXLOOM_PAVE_TRACE")) == "all";
    auto step = [&](const char* what) {
      if (!trace) return;
      if (fronts_cross(m)) fail(m, fmt::format("fronts cross after {}", what));
      double qa = 0;
      for (std::size_t q = 0; q < m.quads.size(); ++q)
        if (m.quad_alive[q]) {
          const auto& Q = m.quads[q];
          for (int c = 0; c < 4; ++c) qa += 0.5 * cross(m.p[Q[c]], m.p[Q[(c + 1) % 4]]);
        }
      if (qa > area * (1 + 1e-9)) fail(m, fmt::format("quads cover more than the face after {}", what));
      for (std::size_t l = 0; l < m.loops.size(); ++l)
        if (m.loops[l].alive && l < is_hole.size() && !is_hole[l] && m.loop_area(static_cast<int>(l)) <= 0)
          fail(m, fmt::format("a loop turned inside out after {}", what));
    };
    step("close");
    bool requeue = true;
    bool progress = false;
    for (int r = 0; r < 4; ++r) {
      if (!m.loops[id].alive) {
        requeue = false;
        break;
      }
      if (m.loops[id].size <= 6 && closable(m, id)) break;
      touched.clear();
      new_loops.clear();
      bool row_ok = add_row(m, id, cursor[id], opt, st, touched);
      if (!row_ok) {
        // sharp nodes block rows: seam them and try again
        PaveFrontOptions wide = opt;
        wide.seam_angle = 1.5 * opt.seam_angle;
        const int seams = seam_small_angles(m, m.loop_nodes(id), wide, new_loops);
        st.seams += seams;
        if (seams > 0 && m.loops[id].alive) {
          if (m.loops[id].size <= 16 && closable(m, id)) break;
          row_ok = add_row(m, id, cursor[id], opt, st, touched);
        }
        if (!m.loops[id].alive) {
          requeue = false;
          progress = true;
          break;
        }
      }
      if (!row_ok) {
        // blocked: join facing fronts near this loop, else let the other loops move first
        front_nodes = m.loop_nodes(id);
        const bool stuck = blocked_rounds > static_cast<int>(queue.size()) + 1;
        bool joined = join_fronts(m, front_nodes, opt.join_factor, opt, st, new_loops) ||
                      join_fronts(m, front_nodes, 1.5 * opt.join_factor, opt, st, new_loops) ||
                      (stuck && join_fronts(m, front_nodes, 2.0 * opt.join_factor, opt, st, new_loops));
        if (joined) {
          for (int l : new_loops) enqueue(l);
          requeue = false;
          progress = true;
        } else if (m.loops[id].size <= 16 && closable(m, id) && reopen_and_close(m, id, st)) {
          requeue = false;
          progress = true;
        } else if (stuck && [&] {
                     // last resort: a sharp fold at a boundary node (a coarse boundary next to a fine one)
                     PaveFrontOptions last = opt;
                     last.seam_angle = 1.5 * opt.seam_angle;
                     last.seam_fixed = true;
                     const int seams = seam_small_angles(m, m.loop_nodes(id), last, new_loops);
                     st.seams += seams;
                     return seams > 0;
                   }()) {
          progress = true;
          requeue = m.loops[id].alive;
        } else if (stuck) {
          Vec2 x = m.p[m.loops[id].head];
          fail(m, fmt::format("no row can be added to a {}-node front near ({:.4g}, {:.4g})", m.loops[id].size, x.x,
                              x.y));
        }
        break;
      }
      progress = true;
      step("row");
      if (!is_hole[id] && m.loops[id].alive && m.loops[id].size <= 64 && m.loop_area(id) <= 0)
        fail(m, "a front loop turned inside out");
      smooth_local(m, touched, opt.row_smooth_sweeps);
      step("smooth");
      st.seams += seam_small_angles(m, touched, opt, new_loops);
      step("seam");
      front_nodes.clear();
      for (int n : touched)
        if (!m.dead[n] && m.on_front(n)) front_nodes.push_back(n);
      bool joined = false;
      for (int j = 0; j < 8 && join_fronts(m, front_nodes, opt.join_factor, opt, st, new_loops); ++j) {
        joined = true;
        std::erase_if(front_nodes, [&](int n) { return !m.on_front(n); });
      }
      step("join");
      if (joined) {
        for (int l : new_loops) enqueue(l);
        requeue = false;
        break;
      }
    }
    step("blocked");
    blocked_rounds = progress ? 0 : blocked_rounds + 1;
    if (requeue && m.loops[id].alive) enqueue(id);
  }
  // smoothing, cleanup, parity, smoothing
  smooth_global(m, opt.smooth_sweeps);
  if (opt.cleanup) st.cleanups = cleanup_mesh(m);
  std::size_t nquads = 0;
  for (char a : m.quad_alive) nquads += a ? 1 : 0;
  if (opt.match_parity && nquads % 2 != (B / 2) % 2) {
    if (!flip_parity(m)) fail(m, "the quad count parity cannot be matched");
    ++st.cleanups;
  }
  smooth_global(m, opt.smooth_sweeps / 2);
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
    fail(m, fmt::format("the paved mesh has a quad of scaled Jacobian {:.3f} (2-D)", worst));
  for (const auto& [e, k] : edges) {
    const bool twin = edges.count({e.second, e.first}) != 0;
    if (k != 1) fail(m, "a quad edge is used twice in the same direction");
    if (!twin && !(m.fixed[e.first] && m.fixed[e.second]))
      fail(m, "the paved mesh has a free edge inside the face");
  }
  {
    int base = 0;
    for (const auto& L : loops) {
      const int N = static_cast<int>(L.size());
      for (int i = 0; i < N; ++i) {
        int a = base + i, b = base + (i + 1) % N;
        if (!edges.count({a, b}) || edges.count({b, a}))
          fail(m, "the paved mesh does not conform to the boundary");
      }
      base += N;
    }
  }
  std::size_t boundary_edges = 0;
  for (const auto& [e, k] : edges)
    if (!edges.count({e.second, e.first})) ++boundary_edges;
  if (boundary_edges != B) fail(m, "the paved mesh has extra boundary edges");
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

// Worst-element optimisation (see worst.hpp).
#include "hexloom/primal/worst.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/corner_energy.hpp"
#include "detail/smooth_run.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::primal {

namespace {

double hex_sj(const std::vector<Vec3>& x, const Hex& h) {
  quality::HexCoords p;
  for (int c = 0; c < 8; ++c) p[c] = x[h[c].idx()];
  return quality::hex_scaled_jacobian(p);
}

// The hexes around one node during its ascent: the node moves, the others stay. A hex's scaled Jacobian is the
// smallest of its 8 corner frames and its centre frame (Verdict, as quality::hex_scaled_jacobian computes them); the
// node is in 4 corner frames and the centre one, so the other 4 corners are measured once (`fixed`) and each trial
// position costs 5 frames per hex.
struct Around {
  std::span<const NodeUse> uses;
  std::vector<double> fixed;  ///< per use: the smallest of the 4 corners without the node
};

// The smallest scaled Jacobian of the hexes around a node and a smooth lower bound of it (soft-min), whose
// gradient gives the ascent direction when several hexes are nearly as bad.
struct Local {
  static constexpr double kMeanWeight = 0.25;  ///< a little of the mean, so that the other hexes are not sacrificed
  double min = 1.0;
  double soft = 1.0;
  double mean = 1.0;
  Vec3 grad{};  ///< gradient of soft_score() with respect to the node's position (with want_grad)
  /// what a move must raise
  [[nodiscard]] double score() const { return min + kMeanWeight * mean; }
  /// its smooth version, whose gradient is the ascent direction
  [[nodiscard]] double soft_score() const { return soft + kMeanWeight * mean; }
};

// Scaled Jacobian of the frame with columns a, b, c (0 when a column has no length), and with `g` its gradient
// with respect to the columns.
double scaled_frame(const Vec3& a, const Vec3& b, const Vec3& c, Vec3* g) {
  const double la = norm(a), lb = norm(b), lc = norm(c);
  if (la == 0 || lb == 0 || lc == 0) {
    if (g) g[0] = g[1] = g[2] = Vec3{};
    return 0;
  }
  const double l = la * lb * lc, f = dot(a, cross(b, c)) / l;
  if (g) {
    g[0] = cross(b, c) / l - a * (f / (la * la));
    g[1] = cross(c, a) / l - b * (f / (lb * lb));
    g[2] = cross(a, b) / l - c * (f / (lc * lc));
  }
  return f;
}

// Verdict's centre frame (quality/src/metrics.cpp) and the coefficient of each node in its three columns.
void centre_frame(const Vec3* p, Vec3 col[3]) {
  col[0] = ((p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7])) * 0.25;
  col[1] = ((p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5])) * 0.25;
  col[2] = ((p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3])) * 0.25;
}
constexpr double kCentreCoef[8][3] = {{-0.25, -0.25, -0.25}, {0.25, -0.25, -0.25}, {0.25, 0.25, -0.25},
                                      {-0.25, 0.25, -0.25},  {-0.25, -0.25, 0.25}, {0.25, -0.25, 0.25},
                                      {0.25, 0.25, 0.25},    {-0.25, 0.25, 0.25}};

double corner_sj(const Vec3* p, int c, Vec3* g) {
  const Vec3& o = p[c];
  return scaled_frame(p[detail::kCornerCols[c][0]] - o, p[detail::kCornerCols[c][1]] - o,
                      p[detail::kCornerCols[c][2]] - o, g);
}

Around around(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses) {
  Around a;
  a.uses = uses;
  a.fixed.reserve(uses.size());
  for (const NodeUse& u : uses) {
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = x[hexes[u.hex][c].idx()];
    bool moves[8] = {};
    for (const detail::Involve& inv : detail::kInvolve[u.local]) moves[inv.corner] = true;
    double lo = std::numeric_limits<double>::max();
    for (int c = 0; c < 8; ++c)
      if (!moves[c]) lo = std::min(lo, corner_sj(p, c, nullptr));
    a.fixed.push_back(lo);
  }
  return a;
}

// The local quality with the node at x[node]; with want_grad also the gradient of its soft score: the soft-min's
// weights times the gradient of each hex's smallest frame (a hex whose smallest frame is a fixed corner does not
// change), plus kMeanWeight / n of each.
Local local_quality(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, const Around& a, bool want_grad) {
  constexpr double k = 40.0;
  thread_local std::vector<double> sj;  // every hex around the node
  thread_local std::vector<Vec3> dsj;   // the gradient of each one's scaled Jacobian
  sj.clear();
  dsj.clear();
  Local r;
  r.min = std::numeric_limits<double>::max();
  r.mean = 0;
  for (std::size_t k_use = 0; k_use < a.uses.size(); ++k_use) {
    const NodeUse& u = a.uses[k_use];
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = x[hexes[u.hex][c].idx()];
    // the frames the node is in: the centre (f = 0) and its 4 corners
    Vec3 col[3];
    centre_frame(p, col);
    double v[5];
    v[0] = scaled_frame(col[0], col[1], col[2], nullptr);
    double q = std::min(v[0], a.fixed[k_use]);
    for (int f = 1; f < 5; ++f) {
      v[f] = corner_sj(p, detail::kInvolve[u.local][f - 1].corner, nullptr);
      q = std::min(q, v[f]);
    }
    sj.push_back(q);
    r.min = std::min(r.min, q);
    r.mean += q;
    if (!want_grad) continue;
    // the gradient of the hex's soft-min over its frames (the fixed corners count with no gradient): where two
    // frames are about as bad, the direction raises both
    Vec3 d{}, g[3];
    double wsum = std::exp(-k * (a.fixed[k_use] - q));
    for (int f = 0; f < 5; ++f) {
      const double w = std::exp(-k * (v[f] - q));
      wsum += w;
      if (w < 1e-9) continue;
      Vec3 df{};
      if (f == 0) {
        scaled_frame(col[0], col[1], col[2], g);
        for (int j = 0; j < 3; ++j) df += g[j] * kCentreCoef[u.local][j];
      } else {
        const detail::Involve& inv = detail::kInvolve[u.local][f - 1];
        corner_sj(p, inv.corner, g);
        df = inv.role < 0 ? -(g[0] + g[1] + g[2]) : g[inv.role];
      }
      d += df * w;
    }
    dsj.push_back(d / wsum);
  }
  const double n = a.uses.empty() ? 1.0 : static_cast<double>(a.uses.size());
  r.mean = a.uses.empty() ? 1.0 : r.mean / n;
  double s = 0;
  for (const double q : sj) s += std::exp(-k * (q - r.min));
  r.soft = r.min - std::log(s) / k;
  if (want_grad)
    for (std::size_t j = 0; j < sj.size(); ++j)
      r.grad += dsj[j] * (std::exp(-k * (sj[j] - r.min)) / s + Local::kMeanWeight / n);
  return r;
}

}  // namespace

SmoothResult improve_worst(HexMesh& m, const WorstOptions& opt) {
  phases::Scope phase("worst-element pass");
  const InversionCount before = count_inverted(m);
  detail::SmoothRun run(m, opt.boundary, before);
  SmoothResult& r = run.result;
  if (before.inverted > 0) return run.abandon();
  const MeshAdjacency& adj = run.adj;
  const auto& mob = run.mob;
  auto& x = m.positions().raw();
  const auto& hexes = m.hexes().raw();
  std::vector<double> sj(hexes.size());
  for (std::size_t h = 0; h < hexes.size(); ++h) sj[h] = hex_sj(x, hexes[h]);
  std::vector<std::uint8_t> mark(x.size(), 0);
  // A node's ascent reads only the positions of the nodes of its hexes (and the projector, a function of the
  // position): when it moved nothing and none of those nodes moved since, it would move nothing again, and is
  // skipped. Nodes are moved in rounds (below); moved_at[i] is the round of node i's last accepted move, failed_at[i]
  // that of its last ascent that moved nothing (0: none).
  std::uint32_t round = 0;
  std::vector<std::uint32_t> moved_at(x.size(), 0), failed_at(x.size(), 0);
  auto unchanged_since_failure = [&](std::uint32_t i) {
    if (failed_at[i] == 0) return false;
    for (const NodeUse& u : adj.uses(NodeId{i}))
      for (NodeId k : hexes[u.hex])
        if (moved_at[k.idx()] > failed_at[i]) return false;
    return true;
  };
  // One node's ascent (it writes x[i], the scaled Jacobians of its hexes and its own stamps only).
  auto ascend = [&](std::uint32_t i) {
    const NodeId n{i};
    const auto uses = adj.uses(n);
    double h = 0;
    const auto nb = adj.neighbors(n);
    for (NodeId j : nb) h += distance(x[i], x[j.idx()]);
    if (nb.empty() || !(h > 0)) {
      failed_at[i] = round;
      return false;
    }
    h /= static_cast<double>(nb.size());
    const Around ar = around(x, hexes, uses);
    Local cur = local_quality(x, hexes, ar, true);
    double step = 0.1 * h;
    bool any = false;
    for (int it = 0; it < opt.iterations && step > 1e-4 * h; ++it) {
      // along the gradient of the soft score at the current position (kept while steps are refused)
      const Vec3 x0 = x[i];
      const double gn = norm(cur.grad);
      if (!(gn > 0)) break;
      Vec3 cand = x0 + cur.grad * (step / gn);
      if (mob[i] == detail::kSliding) {
        auto q = opt.boundary.projector(n, cand);
        if (!q) break;
        cand = *q;
      }
      x[i] = cand;
      const Local next = local_quality(x, hexes, ar, true);
      if (next.min >= cur.min && next.score() > cur.score() + 1e-9) {
        cur = next;
        any = true;
        step = std::min(step * 1.5, 0.3 * h);
      } else {
        x[i] = x0;
        step *= 0.4;
      }
    }
    if (any) {
      moved_at[i] = round;
      for (const NodeUse& u : uses) sj[u.hex] = hex_sj(x, hexes[u.hex]);
    } else {
      failed_at[i] = round;
    }
    return any;
  };
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> colour(x.size(), kNone), seen;
  for (; r.passes < opt.max_passes; ++r.passes) {
    if (opt.max_seconds > 0 && run.timer.seconds() > opt.max_seconds) {
      r.budget_hit = true;
      break;
    }
    // the free nodes of the hexes below the target, worst first (sj is kept up to date after every move)
    std::vector<std::pair<double, std::uint32_t>> todo;
    std::fill(mark.begin(), mark.end(), 0);
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      if (sj[h] >= opt.target) continue;
      for (int c = 0; c < 8; ++c) {
        const std::uint32_t i = hexes[h][c].v;
        if (mob[i] == detail::kFixed || mark[i]) continue;
        mark[i] = 1;
        double lo = 1.0;
        for (const NodeUse& u : adj.uses(NodeId{i})) lo = std::min(lo, sj[u.hex]);
        todo.emplace_back(lo, i);
      }
    }
    if (todo.empty()) break;
    std::sort(todo.begin(), todo.end());
    // Colours, worst first: a node takes the first colour that no node of its hexes has, so the nodes of one colour
    // share no hex and their ascents are independent. The colours are moved one after the other (a round each); in
    // a colour, the free nodes in parallel blocks and the sliding ones (whose projector may not be thread-safe) one
    // by one: the same result for any number of threads.
    std::vector<std::uint32_t> nodes;
    std::size_t skipped = 0;
    for (const auto& [lo, i] : todo) {
      if (unchanged_since_failure(i)) {
        ++skipped;
        continue;
      }
      nodes.push_back(i);
    }
    std::uint32_t ncol = 0;
    for (const std::uint32_t i : nodes) {
      for (const NodeUse& u : adj.uses(NodeId{i}))
        for (NodeId k : hexes[u.hex])
          if (colour[k.idx()] != kNone) seen[colour[k.idx()]] = i;
      std::uint32_t c = 0;
      while (c < ncol && seen[c] == i) ++c;
      if (c == ncol) {
        ++ncol;
        seen.push_back(kNone);
      }
      colour[i] = c;
    }
    std::vector<std::uint32_t> off(ncol + 1, 0), order(nodes.size());
    for (const std::uint32_t i : nodes) ++off[colour[i] + 1];
    for (std::uint32_t c = 0; c < ncol; ++c) off[c + 1] += off[c];
    {
      std::vector<std::uint32_t> fill(off.begin(), off.end() - 1);
      for (const std::uint32_t i : nodes) order[fill[colour[i]]++] = i;  // worst first within a colour
    }
    for (const std::uint32_t i : nodes) colour[i] = kNone;
    std::size_t moved = 0;
    constexpr std::size_t kGrain = 64;
    for (std::uint32_t c = 0; c < ncol; ++c) {
      ++round;
      const std::uint32_t* cn = order.data() + off[c];
      const std::size_t cnt = off[c + 1] - off[c], nb = (cnt + kGrain - 1) / kGrain;
      std::vector<std::size_t> part(nb, 0);
      parallel::for_blocks(cnt, kGrain, [&](std::size_t s, std::size_t e) {
        std::size_t k = 0;
        for (std::size_t j = s; j < e; ++j)
          if (mob[cn[j]] == detail::kFree) k += ascend(cn[j]) ? 1 : 0;
        part[s / kGrain] = k;
      });
      for (const std::size_t k : part) moved += k;
      for (std::size_t j = 0; j < cnt; ++j)
        if (mob[cn[j]] == detail::kSliding) moved += ascend(cn[j]) ? 1 : 0;
    }
    r.moved_nodes += moved;
    log::debug("primal", "worst-element pass {}: {} nodes, {} skipped (nothing moved around them since they failed), "
               "{} colours, {} moved", r.passes, todo.size(), skipped, ncol, moved);
    if (moved == 0) {
      ++r.passes;
      break;
    }
  }
  run.finish(m);
  log::info("primal", "worst-element optimisation: {} passes, {} node moves, min scaled Jacobian {:.4f} -> {:.4f} ({:.2f} s)",
            r.passes, r.moved_nodes, r.min_sj_before, r.min_sj_after, r.seconds);
  return r;
}

}  // namespace hexloom::primal

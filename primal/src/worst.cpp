// Worst-element optimisation (see worst.hpp).
#include "hexloom/primal/worst.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/smooth_run.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::primal {

namespace {

double hex_sj(const std::vector<Vec3>& x, const Hex& h) {
  quality::HexCoords p;
  for (int c = 0; c < 8; ++c) p[c] = x[h[c].idx()];
  return quality::hex_scaled_jacobian(p);
}

// The smallest scaled Jacobian of the hexes around a node and a smooth lower bound of it (soft-min), whose
// gradient gives the ascent direction when several hexes are nearly as bad.
struct Local {
  static constexpr double kMeanWeight = 0.25;  ///< a little of the mean, so that the other hexes are not sacrificed
  double min = 1.0;
  double soft = 1.0;
  double mean = 1.0;
  /// what a move must raise
  [[nodiscard]] double score() const { return min + kMeanWeight * mean; }
  /// its smooth version, whose gradient is the ascent direction
  [[nodiscard]] double soft_score() const { return soft + kMeanWeight * mean; }
};
Local local_quality(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses) {
  constexpr double k = 40.0;
  thread_local std::vector<double> sj;  // every hex around the node (a fixed buffer of 64 left the others out)
  sj.clear();
  Local r;
  r.min = std::numeric_limits<double>::max();
  r.mean = 0;
  for (const NodeUse& u : uses) {
    const double q = hex_sj(x, hexes[u.hex]);
    sj.push_back(q);
    r.min = std::min(r.min, q);
    r.mean += q;
  }
  r.mean = uses.empty() ? 1.0 : r.mean / static_cast<double>(uses.size());
  double s = 0;
  for (const double q : sj) s += std::exp(-k * (q - r.min));
  r.soft = r.min - std::log(s) / k;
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
  // skipped. `tick` counts the ascents; moved_at[i] is the tick of node i's last accepted move, failed_at[i] that of
  // its last ascent that moved nothing (0: none).
  std::uint64_t tick = 0;
  std::vector<std::uint64_t> moved_at(x.size(), 0), failed_at(x.size(), 0);
  auto unchanged_since_failure = [&](std::uint32_t i) {
    if (failed_at[i] == 0) return false;
    for (const NodeUse& u : adj.uses(NodeId{i}))
      for (NodeId k : hexes[u.hex])
        if (moved_at[k.idx()] > failed_at[i]) return false;
    return true;
  };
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
    std::size_t moved = 0, skipped = 0;
    for (const auto& [lo, i] : todo) {
      if (unchanged_since_failure(i)) {
        ++skipped;
        continue;
      }
      ++tick;
      const NodeId n{i};
      const auto uses = adj.uses(n);
      double h = 0;
      const auto nb = adj.neighbors(n);
      for (NodeId j : nb) h += distance(x[i], x[j.idx()]);
      if (nb.empty() || !(h > 0)) {
        failed_at[i] = tick;
        continue;
      }
      h /= static_cast<double>(nb.size());
      Local cur = local_quality(x, hexes, uses);
      double step = 0.1 * h;
      bool any = false;
      for (int it = 0; it < opt.iterations && step > 1e-4 * h; ++it) {
        // numerical gradient of the soft-min
        const Vec3 x0 = x[i];
        const double d = 1e-4 * h;
        Vec3 g{};
        for (int a = 0; a < 3; ++a) {
          Vec3 e{};
          e[a] = d;
          x[i] = x0 + e;
          const double fp = local_quality(x, hexes, uses).soft_score();
          x[i] = x0 - e;
          const double fm = local_quality(x, hexes, uses).soft_score();
          g[a] = (fp - fm) / (2 * d);
        }
        x[i] = x0;
        const double gn = norm(g);
        if (!(gn > 0)) break;
        Vec3 cand = x0 + g * (step / gn);
        if (mob[i] == detail::kSliding) {
          auto q = opt.boundary.projector(n, cand);
          if (!q) break;
          cand = *q;
        }
        x[i] = cand;
        const Local next = local_quality(x, hexes, uses);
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
        ++moved;
        moved_at[i] = tick;
        for (const NodeUse& u : uses) sj[u.hex] = hex_sj(x, hexes[u.hex]);
      } else {
        failed_at[i] = tick;
      }
    }
    r.moved_nodes += moved;
    log::debug("primal", "worst-element pass {}: {} nodes, {} skipped (nothing moved around them since they failed), {} moved",
               r.passes, todo.size(), skipped, moved);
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

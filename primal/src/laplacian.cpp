// Laplacian smoothing: each free node moves to the (optionally length-weighted) average of its edge
// neighbours; the "smart" variant keeps a move only when the local minimum corner scaled Jacobian
// does not drop (CUBIT's Smart Laplacian; Freitag, "On combining Laplacian and optimization-based
// mesh smoothing techniques", 1997).
#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/corner_energy.hpp"
#include "detail/smooth_run.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/primal/smooth.hpp"

namespace hexloom::primal {

namespace {
double local_min_corner_sj(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses) {
  double m = std::numeric_limits<double>::max();
  for (const NodeUse& u : uses) {
    const Hex& h = hexes[u.hex];
    for (int c = 0; c < 8; ++c) {
      const Vec3& p = x[h[c].idx()];
      Vec3 a = x[h[detail::kCornerCols[c][0]].idx()] - p, b = x[h[detail::kCornerCols[c][1]].idx()] - p,
           d = x[h[detail::kCornerCols[c][2]].idx()] - p;
      double l = norm(a) * norm(b) * norm(d);
      m = std::min(m, l > 0 ? dot(a, cross(b, d)) / l : -1.0);
    }
  }
  return m;
}
}  // namespace

SmoothResult smooth_laplacian(HexMesh& m, const LaplacianOptions& opt) {
  detail::SmoothRun run(m, opt.boundary);
  SmoothResult& r = run.result;
  const MeshAdjacency& adj = run.adj;
  const auto& mob = run.mob;
  auto& x = m.positions().raw();
  const auto& hexes = m.hexes().raw();
  for (; r.passes < opt.max_sweeps; ++r.passes) {
    std::size_t moves = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (mob[i] == detail::kFixed) continue;
      NodeId n(i);
      auto nb = adj.neighbors(n);
      if (nb.empty()) continue;
      Vec3 avg{};
      double wsum = 0;
      for (NodeId j : nb) {
        double w = opt.length_weighted ? distance(x[i], x[j.idx()]) : 1.0;
        avg += x[j.idx()] * w;
        wsum += w;
      }
      if (!(wsum > 0)) continue;
      avg = avg / wsum;
      const Vec3 x0 = x[i];
      Vec3 cand = x0 + (avg - x0) * opt.relaxation;
      if (mob[i] == detail::kSliding) {
        auto q = opt.boundary.projector(n, cand);
        if (!q) continue;
        cand = *q;
      }
      double q0 = opt.smart ? local_min_corner_sj(x, hexes, adj.uses(n)) : 0;
      x[i] = cand;
      if (opt.smart && local_min_corner_sj(x, hexes, adj.uses(n)) < q0) {
        x[i] = x0;
        continue;
      }
      if (distance(cand, x0) > 0) ++moves;
    }
    r.moved_nodes += moves;
    if (moves == 0) {
      ++r.passes;
      break;
    }
  }
  run.finish(m);
  log::info("primal", "smooth laplacian: {} sweeps, min scaled Jacobian {:.4f} -> {:.4f} ({:.2f} s)", r.passes,
            r.min_sj_before, r.min_sj_after, r.seconds);
  return r;
}

}  // namespace hexloom::primal

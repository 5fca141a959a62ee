// Global foldover-free untangling (Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free
// maps in 50 lines of code", SIGGRAPH 2021): all free nodes of the tangled region move together, L-BFGS on
// the regularised corner energy at fixed eps, then eps is lowered by the paper's rule. Node-by-node
// Gauss-Seidel stalls on coupled defects (a fan of thin hexes around an edge of high valence, where every
// node move that helps one corner hurts another); the global step moves the whole fan at once.
#include "detail/untangle_global.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "detail/corner_energy.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"

namespace hexloom::primal::detail {

namespace {

/// The optimisation problem: free nodes (variables), hexes touching them (terms).
struct Problem {
  std::vector<std::uint32_t> var_node;  ///< variable -> node
  std::vector<int> node_var;            ///< node -> variable or -1
  std::vector<std::uint32_t> hexes;     ///< hexes with at least one free node
  std::vector<double> inv_s, inv_h2;    ///< per term: reciprocals of the hex's target corner volume and edge^2
  /// per term: does corner c (bit c) have a free node (the others cannot change and stay out of D_min)
  std::vector<std::uint8_t> movable;
  /// variable i's gradient is the sum of the term slots use_slot[use_off[i] .. use_off[i+1]) (slot = 8 term + local)
  std::vector<std::uint32_t> use_off, use_slot;
};

constexpr std::size_t kGrain = 64;  ///< hexes per block of the energy loop (fixed: the same sums for any threads)

/// Scratch of the energy evaluation: the gradient of each hex with respect to its 8 nodes, block minima of D.
struct Work {
  std::vector<Vec3> slot;
  std::vector<double> block_dmin;
};

/// Energy over the region's hexes at `x`; with `grad`, its gradient with respect to the variables; with `dmin`, the
/// smallest corner det / target volume among the corners that have a free node. The hexes are cut into fixed blocks
/// computed in parallel and added in block order, and each variable's gradient is gathered from its hexes in the order
/// of the adjacency: the result is the same, bit for bit, for any number of threads.
double energy(const Problem& pb, Work& w, const std::vector<Vec3>& x, const std::vector<Hex>& hexes,
              const EnergyParams& p, std::vector<Vec3>* grad, double* dmin) {
  const std::size_t nh = pb.hexes.size(), nb = (nh + kGrain - 1) / kGrain;
  if (grad) w.slot.resize(8 * nh);
  w.block_dmin.assign(nb, std::numeric_limits<double>::max());
  const double e = parallel::sum_blocks(nh, kGrain, [&](std::size_t b, std::size_t end) {
    double eb = 0, dm = std::numeric_limits<double>::max();
    Vec3 P[8], a[3], g[3];
    for (std::size_t i = b; i < end; ++i) {
      const Hex& hx = hexes[pb.hexes[i]];
      for (int l = 0; l < 8; ++l) P[l] = x[hx[l].idx()];
      Vec3* gs = grad ? &w.slot[8 * i] : nullptr;
      if (gs)
        for (int l = 0; l < 8; ++l) gs[l] = Vec3{};
      for (int c = 0; c < 8; ++c) {
        for (int k = 0; k < 3; ++k) a[k] = P[kCornerCols[c][k]] - P[c];
        eb += corner_energy_inv(a, pb.inv_s[i], pb.inv_h2[i], p, gs ? g : nullptr);
        if (dmin && (pb.movable[i] >> c & 1)) dm = std::min(dm, dot(a[0], cross(a[1], a[2])) * pb.inv_s[i]);
        if (gs) {
          gs[c] -= g[0] + g[1] + g[2];
          for (int k = 0; k < 3; ++k) gs[kCornerCols[c][k]] += g[k];
        }
      }
    }
    w.block_dmin[b / kGrain] = dm;
    return eb;
  });
  if (grad)
    parallel::for_each(pb.var_node.size(), 256, [&](std::size_t v) {
      Vec3 s{};
      for (std::uint32_t k = pb.use_off[v]; k < pb.use_off[v + 1]; ++k) s += w.slot[pb.use_slot[k]];
      (*grad)[v] = s;
    });
  if (dmin) {
    double dm = std::numeric_limits<double>::max();
    for (double d : w.block_dmin) dm = std::min(dm, d);
    *dmin = dm;
  }
  return e;
}

double dotv(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += dot(a[i], b[i]);
  return s;
}

/// L-BFGS (two-loop recursion, memory m) with a backtracking Armijo line search at fixed eps.
/// @return iterations run.
int lbfgs(const Problem& pb, Work& w, std::vector<Vec3>& x, const std::vector<Hex>& hexes, const EnergyParams& p,
          int max_iter, int memory, double step_cap, long& evals) {
  const std::size_t nv = pb.var_node.size();
  std::vector<Vec3> g(nv), gn(nv), d(nv), x0(nv);
  std::deque<std::vector<Vec3>> S, Y;
  std::deque<double> rho;
  double e = energy(pb, w, x, hexes, p, &g, nullptr);
  ++evals;
  int it = 0;
  for (; it < max_iter && evals > 0; ++it) {
    const double gg = dotv(g, g);
    if (!(gg > 0) || !std::isfinite(gg)) break;
    // two-loop recursion: d = -H g
    for (std::size_t i = 0; i < nv; ++i) d[i] = -g[i];
    std::vector<double> alpha(S.size());
    for (int j = static_cast<int>(S.size()) - 1; j >= 0; --j) {
      alpha[j] = rho[j] * dotv(S[j], d);
      for (std::size_t i = 0; i < nv; ++i) d[i] -= Y[j][i] * alpha[j];
    }
    if (!S.empty()) {
      const double gamma = dotv(S.back(), Y.back()) / dotv(Y.back(), Y.back());
      for (auto& v : d) v *= gamma;
    } else {
      // first step: gradient direction scaled to a fraction of the local size
      double gmax = 0;
      for (const auto& v : g) gmax = std::max(gmax, norm(v));
      for (auto& v : d) v *= step_cap / std::max(gmax, 1e-300);
    }
    for (std::size_t j = 0; j < S.size(); ++j) {
      const double beta = rho[j] * dotv(Y[j], d);
      for (std::size_t i = 0; i < nv; ++i) d[i] += S[j][i] * (alpha[j] - beta);
    }
    double gd = dotv(g, d);
    if (!(gd < 0)) {  // not a descent direction: restart with steepest descent
      S.clear();
      Y.clear();
      rho.clear();
      double gmax = 0;
      for (const auto& v : g) gmax = std::max(gmax, norm(v));
      for (std::size_t i = 0; i < nv; ++i) d[i] = -g[i] * (step_cap / std::max(gmax, 1e-300));
      gd = dotv(g, d);
    }
    // no node moves more than step_cap in one step
    double dmax = 0;
    for (const auto& v : d) dmax = std::max(dmax, norm(v));
    double tau = dmax > step_cap ? step_cap / dmax : 1.0;
    for (std::size_t i = 0; i < nv; ++i) x0[i] = x[pb.var_node[i]];
    double en = e;
    bool ok = false;
    for (int ls = 0; ls < 30; ++ls, tau *= 0.5) {
      for (std::size_t i = 0; i < nv; ++i) x[pb.var_node[i]] = x0[i] + d[i] * tau;
      en = energy(pb, w, x, hexes, p, &gn, nullptr);
      --evals;
      if (std::isfinite(en) && en <= e + 1e-4 * tau * gd) {
        ok = true;
        break;
      }
    }
    if (!ok) {
      for (std::size_t i = 0; i < nv; ++i) x[pb.var_node[i]] = x0[i];
      break;
    }
    std::vector<Vec3> s(nv), y(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      s[i] = x[pb.var_node[i]] - x0[i];
      y[i] = gn[i] - g[i];
    }
    const double sy = dotv(s, y);
    if (sy > 1e-16 * std::sqrt(dotv(s, s) * dotv(y, y))) {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      rho.push_back(1.0 / sy);
      if (static_cast<int>(S.size()) > memory) {
        S.pop_front();
        Y.pop_front();
        rho.pop_front();
      }
    }
    const double de = e - en;
    g.swap(gn);
    e = en;
    if (de <= 1e-12 * std::abs(e)) break;
  }
  return it + 1;
}

}  // namespace

GlobalUntangleResult untangle_global(HexMesh& m, const MeshAdjacency& adj, const std::vector<std::uint8_t>& mob,
                                     const HexTargets& t, const GlobalUntangleOptions& opt) {
  GlobalUntangleResult r;
  auto& x = m.positions().raw();
  const auto& hexes = m.hexes().raw();
  // Region: nodes of hexes with a corner below target, grown by `rings` node rings; only free nodes move.
  std::vector<std::uint8_t> in(x.size(), 0);
  for (std::size_t h = 0; h < hexes.size(); ++h)
    if (hex_min_corner_D(x, hexes[h], t.s[h]) < opt.target_min_det)
      for (NodeId n : hexes[h]) in[n.idx()] = 1;
  for (int ring = 0; ring < opt.rings; ++ring) {
    std::vector<std::uint8_t> grown = in;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (in[i])
        for (NodeId j : adj.neighbors(NodeId(i))) grown[j.idx()] = 1;
    in.swap(grown);
  }
  Problem pb;
  pb.node_var.assign(x.size(), -1);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (in[i] && mob[i] == kFree) {
      pb.node_var[i] = static_cast<int>(pb.var_node.size());
      pb.var_node.push_back(static_cast<std::uint32_t>(i));
    }
  if (pb.var_node.empty()) return r;
  if (pb.var_node.size() > opt.max_free_nodes) {
    log::debug("primal", "global untangle skipped: {} free nodes (limit {})", pb.var_node.size(), opt.max_free_nodes);
    return r;
  }
  std::vector<std::uint8_t> hin(hexes.size(), 0);
  for (std::uint32_t n : pb.var_node)
    for (const NodeUse& u : adj.uses(NodeId(n))) hin[u.hex] = 1;
  for (std::size_t h = 0; h < hexes.size(); ++h)
    if (hin[h]) pb.hexes.push_back(static_cast<std::uint32_t>(h));
  const std::size_t nh = pb.hexes.size();
  pb.inv_s.resize(nh);
  pb.inv_h2.resize(nh);
  pb.movable.assign(nh, 0);
  std::vector<std::uint32_t> term(hexes.size(), 0);
  for (std::size_t i = 0; i < nh; ++i) {
    const std::uint32_t h = pb.hexes[i];
    term[h] = static_cast<std::uint32_t>(i);
    pb.inv_s[i] = 1.0 / t.s[h];
    pb.inv_h2[i] = 1.0 / t.h2[h];
    for (int c = 0; c < 8; ++c) {
      bool free = pb.node_var[hexes[h][c].idx()] >= 0;
      for (int k = 0; k < 3; ++k) free = free || pb.node_var[hexes[h][kCornerCols[c][k]].idx()] >= 0;
      if (free) pb.movable[i] |= static_cast<std::uint8_t>(1u << c);
    }
  }
  pb.use_off.assign(1, 0);
  for (std::uint32_t n : pb.var_node) {
    for (const NodeUse& u : adj.uses(NodeId(n))) pb.use_slot.push_back(8 * term[u.hex] + u.local);
    pb.use_off.push_back(static_cast<std::uint32_t>(pb.use_slot.size()));
  }
  Work w;
  r.free_nodes = pb.var_node.size();
  r.hexes = pb.hexes.size();

  double hmean = 0;
  for (std::uint32_t h : pb.hexes) hmean += std::sqrt(t.h2[h]);
  hmean /= static_cast<double>(pb.hexes.size());

  EnergyParams p{ShapeEnergy::MeanRatio, opt.theta, 1.0};
  double dmin = 0;
  double e_prev = energy(pb, w, x, hexes, p, nullptr, &dmin);
  r.dmin_before = dmin;
  p.eps = dmin > 0 ? opt.eps_min : std::sqrt(opt.eps_min * opt.eps_min + 0.04 * dmin * dmin);
  e_prev = energy(pb, w, x, hexes, p, nullptr, &dmin);
  // work budget in energy evaluations of the region (each is 8 corners per hex)
  long evals = std::min(opt.max_evaluations, static_cast<long>(opt.work_budget / std::max<double>(
                                                 8.0 * static_cast<double>(pb.hexes.size()), 1.0)));
  double best_dmin = dmin;
  int stalled = 0;
  for (; r.outer < opt.max_outer && evals > 0; ++r.outer) {
    r.iterations += lbfgs(pb, w, x, hexes, p, opt.max_inner, opt.memory, opt.step_cap * hmean, evals);
    const double e = energy(pb, w, x, hexes, p, nullptr, &dmin);
    if (dmin > opt.target_min_det) {  // untangled: the shape smoother takes over
      ++r.outer;
      break;
    }
    // no progress on the worst corner for a while at the smallest eps: no valid embedding nearby
    stalled = dmin > best_dmin + 1e-3 * std::abs(best_dmin) ? 0 : stalled + 1;
    best_dmin = std::max(best_dmin, dmin);
    if (stalled >= opt.stall_outer) {
      ++r.outer;
      break;
    }
    // Garanzha et al.'s rule: eps shrinks as fast as the energy decrease allows
    const double sigma = std::max(1.0 - e / e_prev, 0.1);
    const double mu = (1.0 - sigma) * chi(dmin, p.eps);
    log::debug("primal", "global untangle outer {}: eps {:.3e}, min corner det {:.3e}, energy {:.6g}", r.outer, p.eps,
               dmin, e);
    p.eps = dmin < mu ? std::max(2.0 * std::sqrt(mu * (mu - dmin)), opt.eps_min) : opt.eps_min;
    e_prev = energy(pb, w, x, hexes, p, nullptr, &dmin);
  }
  energy(pb, w, x, hexes, p, nullptr, &dmin);
  r.dmin_after = dmin;
  return r;
}

}  // namespace hexloom::primal::detail

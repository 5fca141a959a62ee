// Untangling and shape smoothing (Knupp 2000/2001; Garanzha et al., "Foldover-free maps in 50 lines
// of code", SIGGRAPH 2021). Node-by-node Gauss-Seidel with a Newton step on the regularised
// corner-tet energy; see smooth.hpp and smoothing-notes.md §2-3.
#include "hexloom/primal/smooth.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/corner_energy.hpp"
#include "detail/smooth_run.hpp"
#include "detail/untangle_global.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::primal {

namespace detail {

HexTargets hex_targets(const HexMesh& m) {
  HexTargets t;
  t.s.resize(m.num_hexes());
  t.h2.resize(m.num_hexes());
  const auto& x = m.positions().raw();
  std::vector<double> len(m.num_hexes());
  const double total = parallel::sum_blocks(m.num_hexes(), 4096, [&](std::size_t b, std::size_t e) {
    double part = 0;
    for (std::size_t h = b; h < e; ++h) {
      const Hex& hx = m.hexes().raw()[h];
      double sum = 0;
      for (const auto& ed : hexdesc::edge_nodes) sum += distance(x[hx[ed[0]].idx()], x[hx[ed[1]].idx()]);
      len[h] = sum / 12.0;
      part += len[h];
    }
    return part;
  });
  // Collapsed hexes (e.g. unplaced nodes on one point) get a floor of 5 % of the mean size.
  const double floor_len = std::max(0.05 * total / std::max<std::size_t>(m.num_hexes(), 1), 1e-300);
  for (std::size_t h = 0; h < m.num_hexes(); ++h) {
    double l = std::max(len[h], floor_len);
    t.h2[h] = l * l;
    t.s[h] = l * l * l;
  }
  return t;
}

namespace {
inline void corner_cols(const std::vector<Vec3>& x, const Hex& h, int c, Vec3 a[3]) {
  const Vec3& apex = x[h[c].idx()];
  for (int k = 0; k < 3; ++k) a[k] = x[h[kCornerCols[c][k]].idx()] - apex;
}
}  // namespace

double hex_min_corner_D(const std::vector<Vec3>& x, const Hex& h, double s) {
  double dmin = std::numeric_limits<double>::max();
  Vec3 a[3];
  for (int c = 0; c < 8; ++c) {
    corner_cols(x, h, c, a);
    dmin = std::min(dmin, dot(a[0], cross(a[1], a[2])) / s);
  }
  return dmin;
}

double hex_energy(const std::vector<Vec3>& x, const Hex& h, double s, double h2, const EnergyParams& p) {
  double e = 0;
  Vec3 a[3];
  for (int c = 0; c < 8; ++c) {
    corner_cols(x, h, c, a);
    e += corner_energy(a, s, h2, p, nullptr);
  }
  return e;
}

double node_energy(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses,
                   const HexTargets& t, const EnergyParams& p, Vec3* grad) {
  double e = 0;
  if (grad) *grad = Vec3{};
  Vec3 a[3], g[3];
  for (const NodeUse& u : uses) {
    const Hex& h = hexes[u.hex];
    for (const Involve& inv : kInvolve[u.local]) {
      corner_cols(x, h, inv.corner, a);
      e += corner_energy(a, t.s[u.hex], t.h2[u.hex], p, grad ? g : nullptr);
      if (grad) {
        if (inv.role < 0) *grad -= g[0] + g[1] + g[2];
        else *grad += g[inv.role];
      }
    }
  }
  return e;
}

double node_energy_hessian(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses,
                           const HexTargets& t, const EnergyParams& p, Vec3& grad, Sym3& H) {
  double e = 0;
  grad = Vec3{};
  H = Sym3{};
  Vec3 a[3], g;
  for (const NodeUse& u : uses) {
    const Hex& h = hexes[u.hex];
    for (const Involve& inv : kInvolve[u.local]) {
      corner_cols(x, h, inv.corner, a);
      e += corner_energy_node(a, inv.role, t.s[u.hex], t.h2[u.hex], p, g, H);
      grad += g;
    }
  }
  return e;
}

std::vector<std::uint8_t> node_mobility(const HexMesh& m, const MeshAdjacency& adj, const BoundaryOptions& b) {
  if (b.mode == BoundaryMode::Slide && !b.projector)
    throw Error("smooth: boundary mode Slide needs a projector");
  std::vector<std::uint8_t> mob(m.num_nodes(), kFree);
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (adj.on_boundary(n)) mob[n.idx()] = b.mode == BoundaryMode::Slide ? kSliding : kFixed;
  for (NodeId n : b.fixed_nodes)
    if (n.idx() < mob.size()) mob[n.idx()] = kFixed;
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (adj.uses(n).empty()) mob[n.idx()] = kFixed;  // orphan nodes
  return mob;
}

namespace {
// Solve (H + mu I) d = -g for symmetric H by Cholesky, raising mu until positive definite.
bool newton_dir(double H[3][3], const Vec3& g, Vec3& d) {
  double tr = std::abs(H[0][0]) + std::abs(H[1][1]) + std::abs(H[2][2]);
  if (!(tr > 0) || !std::isfinite(tr)) return false;
  double mu = 0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    double a00 = H[0][0] + mu, a11 = H[1][1] + mu, a22 = H[2][2] + mu;
    double l00 = a00 > 0 ? std::sqrt(a00) : -1;
    if (l00 > 0) {
      double l10 = H[1][0] / l00, l20 = H[2][0] / l00;
      double t11 = a11 - l10 * l10;
      if (t11 > 0) {
        double l11 = std::sqrt(t11);
        double l21 = (H[2][1] - l20 * l10) / l11;
        double t22 = a22 - l20 * l20 - l21 * l21;
        if (t22 > 1e-14 * tr) {
          double l22 = std::sqrt(t22);
          // forward: L y = -g ; back: L^T d = y
          double y0 = -g.x / l00, y1 = (-g.y - l10 * y0) / l11, y2 = (-g.z - l20 * y0 - l21 * y1) / l22;
          d.z = y2 / l22;
          d.y = (y1 - l21 * d.z) / l11;
          d.x = (y0 - l10 * d.y - l20 * d.z) / l00;
          return true;
        }
      }
    }
    mu = mu == 0 ? 1e-6 * tr : mu * 10;
  }
  return false;
}
}  // namespace

namespace {
// Minimum scaled Jacobian over the corners that involve the node (the only ones its move changes).
double node_corner_sj(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses) {
  double m = std::numeric_limits<double>::max();
  Vec3 a[3];
  for (const NodeUse& u : uses)
    for (const Involve& inv : kInvolve[u.local]) {
      corner_cols(x, hexes[u.hex], inv.corner, a);
      double l = norm(a[0]) * norm(a[1]) * norm(a[2]);
      m = std::min(m, l > 0 ? dot(a[0], cross(a[1], a[2])) / l : -1.0);
    }
  return m;
}
}  // namespace

namespace {
// Tangent basis of a sliding node: the directions the projector keeps (eigenvectors of the symmetrised
// projection Jacobian with eigenvalue > 1/2; surface: 2, curve: 1). Mesquite projects the gradient the
// same way (smoothing-notes.md §3, "boundary nodes that slide"). @return the number of directions.
int tangent_basis(NodeId n, const Vec3& x0, double hloc, const Projector& proj, Vec3 t[3]) {
  const double delta = 1e-3 * hloc;
  auto p0 = proj(n, x0);
  if (!p0) return 0;
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) {
    Vec3 e{};
    (k == 0 ? e.x : k == 1 ? e.y : e.z) = delta;
    auto pk = proj(n, x0 + e);
    if (!pk) return 0;
    Vec3 c = (*pk - *p0) / delta;
    J.col(k) << c.x, c.y, c.z;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (J + J.transpose()));
  int dof = 0;
  for (int k = 2; k >= 0; --k)
    if (es.eigenvalues()(k) > 0.5) {
      const auto v = es.eigenvectors().col(k);
      t[dof++] = Vec3{v(0), v(1), v(2)};
    }
  return dof;
}
}  // namespace

double relax_node(std::vector<Vec3>& x, const std::vector<Hex>& hexes, const MeshAdjacency& adj, NodeId n,
                  bool sliding, const Projector& proj, const HexTargets& t, const EnergyParams& p) {
  auto uses = adj.uses(n);
  const Vec3 x0 = x[n.idx()];
  double hloc = 0;
  auto nb = adj.neighbors(n);
  for (NodeId j : nb) hloc += distance(x0, x[j.idx()]);
  hloc = nb.empty() ? 0 : hloc / nb.size();
  if (!(hloc > 0) && !uses.empty()) hloc = std::sqrt(t.h2[uses[0].hex]);  // all neighbours on this node
  if (!(hloc > 0)) return 0;
  Vec3 g0;
  Sym3 Hs;
  const double e0 = node_energy_hessian(x, hexes, uses, t, p, g0, Hs);
  if (!std::isfinite(e0) || !std::isfinite(norm(g0))) return 0;
  Vec3 d;
  if (sliding) {
    // Newton step restricted to the tangent space, then projection back (below).
    Vec3 tb[3];
    const int dof = tangent_basis(n, x0, hloc, proj, tb);
    if (dof == 0) return 0;
    Eigen::MatrixXd T(3, dof);
    for (int k = 0; k < dof; ++k) T.col(k) << tb[k].x, tb[k].y, tb[k].z;
    Eigen::Matrix3d H;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) H(r, c) = Hs.m[r][c];
    const Eigen::Vector3d g(g0.x, g0.y, g0.z);
    const Eigen::VectorXd gt = T.transpose() * g;
    const double gtn = gt.norm();
    if (!(gtn > 0)) return 0;
    Eigen::MatrixXd Ht = T.transpose() * H * T;
    const double tr = std::max(Ht.diagonal().cwiseAbs().sum(), 1e-300);
    Eigen::VectorXd st;
    for (double mu = 0; mu < 1e6 * tr; mu = mu == 0 ? 1e-6 * tr : mu * 10) {
      Eigen::LLT<Eigen::MatrixXd> llt(Ht + mu * Eigen::MatrixXd::Identity(dof, dof));
      if (llt.info() != Eigen::Success) continue;
      st = -llt.solve(gt);
      if (st.dot(gt) < 0) break;
      st.resize(0);
    }
    if (st.size() == 0) st = gt * (-0.1 * hloc / gtn);
    const Eigen::Vector3d dv = T * st;
    d = Vec3{dv(0), dv(1), dv(2)};
  } else {
    const double gn = norm(g0);
    if (!(gn > 0)) return 0;
    double H[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) H[r][c] = Hs.m[r][c];
    if (!newton_dir(H, g0, d) || dot(d, g0) >= 0) d = g0 * (-0.1 * hloc / gn);
  }
  const double dn = norm(d), cap = 0.5 * hloc;
  if (dn > cap) d *= cap / dn;
  const double sj_floor = p.sj_guard > 0 ? std::min(node_corner_sj(x, hexes, uses), p.sj_guard) : 0;
  double tau = 1.0;
  for (int it = 0; it < 8; ++it, tau *= 0.5) {
    Vec3 cand = x0 + d * tau;
    if (sliding) {
      auto q = proj(n, cand);
      if (!q) return 0;
      cand = *q;
    }
    x[n.idx()] = cand;
    double e = node_energy(x, hexes, uses, t, p, nullptr);
    if (std::isfinite(e) && e < e0 && (p.sj_guard <= 0 || node_corner_sj(x, hexes, uses) >= sj_floor))
      return distance(cand, x0);
  }
  x[n.idx()] = x0;
  return 0;
}

}  // namespace detail

InversionCount count_inverted(const HexMesh& m) {
  // per block of hexes in parallel; min and count do not depend on the order
  constexpr std::size_t kGrain = 8192;
  const std::size_t nh = m.num_hexes(), nb = (nh + kGrain - 1) / kGrain;
  std::vector<InversionCount> part(nb);
  parallel::for_each(nb, 1, [&](std::size_t b) {
    InversionCount& r = part[b];
    quality::HexCoords c;
    for (std::size_t h = b * kGrain; h < std::min(nh, (b + 1) * kGrain); ++h) {
      const Hex& hx = m.hexes().raw()[h];
      for (int i = 0; i < 8; ++i) c[i] = m.position(hx[i]);
      const double sj = quality::hex_scaled_jacobian(c);
      r.min_sj = std::min(r.min_sj, sj);
      if (sj <= 0) ++r.inverted;
    }
  });
  InversionCount r;
  for (const InversionCount& p : part) {
    r.min_sj = std::min(r.min_sj, p.min_sj);
    r.inverted += p.inverted;
  }
  if (nh == 0) r.min_sj = 0;
  return r;
}

namespace {
using detail::EnergyParams;

// The movable nodes coloured so that no two nodes of one colour are in a common hex (greedy, in node order): a
// node's move reads and changes only the corners of its own hexes, so the nodes of one colour can move in any
// order, or at once on several threads, with the same result.
struct Colouring {
  std::vector<std::uint32_t> off;    // colour c: nodes[off[c] .. off[c+1]), ascending
  std::vector<std::uint32_t> nodes;
};
Colouring colour_nodes(const HexMesh& m, const MeshAdjacency& adj, const std::vector<std::uint8_t>& mob) {
  constexpr std::uint32_t kNone = 0xffffffffu;
  const std::size_t nn = m.num_nodes();
  const auto& hexes = m.hexes().raw();
  std::vector<std::uint32_t> colour(nn, kNone), mark;
  std::uint32_t ncol = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    if (mob[i] == detail::kFixed) continue;
    const auto stamp = static_cast<std::uint32_t>(i);
    for (const NodeUse& u : adj.uses(NodeId(i)))
      for (NodeId k : hexes[u.hex])
        if (colour[k.idx()] != kNone) mark[colour[k.idx()]] = stamp;
    std::uint32_t c = 0;
    while (c < ncol && mark[c] == stamp) ++c;
    if (c == ncol) {
      ++ncol;
      mark.push_back(kNone);
    }
    colour[i] = c;
  }
  Colouring out;
  out.off.assign(ncol + 1, 0);
  for (std::uint32_t c : colour)
    if (c != kNone) ++out.off[c + 1];
  for (std::uint32_t c = 0; c < ncol; ++c) out.off[c + 1] += out.off[c];
  out.nodes.resize(out.off.back());
  std::vector<std::uint32_t> fill(out.off.begin(), out.off.end() - 1);
  for (std::size_t i = 0; i < nn; ++i)
    if (colour[i] != kNone) out.nodes[fill[colour[i]]++] = static_cast<std::uint32_t>(i);
  return out;
}

// Gauss-Seidel sweeps over the active free nodes with culling (Mesquite-style): a node that barely
// moves is dropped until a neighbour moves. One colour after the other (colour_nodes); the free nodes of a colour
// move in parallel blocks, the sliding ones (whose projector may not be thread-safe) one by one: the same result
// for any number of threads. Returns moves accepted.
std::size_t sweep(HexMesh& m, const MeshAdjacency& adj, const std::vector<std::uint8_t>& mob, const Colouring& col,
                  std::vector<std::uint8_t>& active, const BoundaryOptions& b, const detail::HexTargets& t,
                  const EnergyParams& p, double cull) {
  auto& x = m.positions().raw();
  const auto& hexes = m.hexes().raw();
  std::vector<std::uint8_t> big(active.size(), 0);  // moved by more than `cull` of the local size
  auto relax = [&](std::uint32_t i) {
    const NodeId n(i);
    const double moved = detail::relax_node(x, hexes, adj, n, mob[i] == detail::kSliding, b.projector, t, p);
    double hloc = 0;
    auto nb = adj.neighbors(n);
    for (NodeId j : nb) hloc += distance(x[i], x[j.idx()]);
    hloc /= std::max<std::size_t>(nb.size(), 1);
    if (moved > cull * hloc) big[i] = 1;
    return moved > 0;
  };
  constexpr std::size_t kGrain = 256;
  std::size_t moves = 0;
  for (std::size_t c = 0; c + 1 < col.off.size(); ++c) {
    const std::uint32_t* nodes = col.nodes.data() + col.off[c];
    const std::size_t n = col.off[c + 1] - col.off[c], nb = (n + kGrain - 1) / kGrain;
    std::vector<std::size_t> part(nb, 0);
    parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
      std::size_t k = 0;
      for (std::size_t j = s; j < e; ++j)
        if (active[nodes[j]] && mob[nodes[j]] == detail::kFree) k += relax(nodes[j]);
      part[s / kGrain] = k;
    });
    for (std::size_t k : part) moves += k;
    for (std::size_t j = 0; j < n; ++j)
      if (active[nodes[j]] && mob[nodes[j]] == detail::kSliding) moves += relax(nodes[j]);
  }
  // next sweep: the nodes that moved much and their neighbours
  std::vector<std::uint8_t> next(active.size(), 0);
  parallel::for_blocks(next.size(), 8192, [&](std::size_t s, std::size_t e) {
    for (std::size_t i = s; i < e; ++i) {
      bool on = big[i] != 0;
      for (NodeId j : adj.neighbors(NodeId(i))) on = on || big[j.idx()] != 0;
      next[i] = on ? 1 : 0;
    }
  });
  active.swap(next);
  return moves;
}

double total_energy(const HexMesh& m, const detail::HexTargets& t, const EnergyParams& p) {
  const auto& x = m.positions().raw();
  return parallel::sum_blocks(m.num_hexes(), 4096, [&](std::size_t b, std::size_t e) {
    double s = 0;
    for (std::size_t h = b; h < e; ++h) s += detail::hex_energy(x, m.hexes().raw()[h], t.s[h], t.h2[h], p);
    return s;
  });
}
}  // namespace

SmoothResult untangle(HexMesh& m, const UntangleOptions& opt) {
  phases::Scope phase("untangle");
  detail::SmoothRun run(m, opt.boundary);
  SmoothResult& r = run.result;
  const MeshAdjacency& adj = run.adj;
  const auto& mob = run.mob;
  auto t = detail::hex_targets(m);
  const auto& hexes = m.hexes().raw();
  EnergyParams p{ShapeEnergy::MeanRatio, opt.theta, 1.0};
  std::size_t best_bad = std::numeric_limits<std::size_t>::max();
  int since_best = 0, resets = 0;
  Colouring col;  // built by the first sweep
  const Timer clock;
  phases::Progress progress("untangle");
  auto out_of_time = [&] {
    if (opt.max_seconds > 0 && clock.seconds() >= opt.max_seconds) r.budget_hit = true;
    return r.budget_hit;
  };
  // A corner whose four nodes are all fixed never changes: a hex with such a corner at det <= 0 (a woven hex with two
  // faces on the boundary) stays inverted, so it is left out of the passes' goal (they stop when every other hex is
  // untangled instead of running all their passes).
  std::vector<std::uint8_t> frozen(hexes.size(), 0);
  {
    const auto& x = m.positions().raw();
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      const Hex& hx = hexes[h];
      for (int c = 0; c < 8 && !frozen[h]; ++c) {
        bool fixed = mob[hx[c].idx()] == detail::kFixed;
        for (int k = 0; k < 3; ++k) fixed = fixed && mob[hx[detail::kCornerCols[c][k]].idx()] == detail::kFixed;
        if (!fixed) continue;
        Vec3 a[3];
        for (int k = 0; k < 3; ++k) a[k] = x[hx[detail::kCornerCols[c][k]].idx()] - x[hx[c].idx()];
        if (dot(a[0], cross(a[1], a[2])) <= 0) frozen[h] = 1;
      }
      r.frozen_inverted += frozen[h];
    }
  }
  // Node-by-node passes (with Laplacian resets of stalled regions); returns when untangled or out of passes.
  auto local_passes = [&](int max_passes) {
    best_bad = std::numeric_limits<std::size_t>::max();
    since_best = 0;
    resets = 0;
    for (int pass = 0; pass < max_passes; ++pass, ++r.passes) {
      if (out_of_time()) break;
      auto& x = m.positions().raw();
      double dmin = std::numeric_limits<double>::max();
      std::vector<std::uint8_t> active(x.size(), 0), tangled(x.size(), 0);
      std::size_t bad = 0;
      for (std::size_t h = 0; h < hexes.size(); ++h) {
        if (frozen[h]) continue;
        double d = detail::hex_min_corner_D(x, hexes[h], t.s[h]);
        dmin = std::min(dmin, d);
        if (d < opt.target_min_det) {
          ++bad;
          for (NodeId n : hexes[h]) {  // the bad hex and one ring of hexes around its nodes
            if (d <= 0) tangled[n.idx()] = 1;
            for (const NodeUse& u : adj.uses(n))
              for (NodeId k : hexes[u.hex]) active[k.idx()] = 1;
          }
        }
      }
      if (bad == 0 && count_inverted(m).inverted == r.frozen_inverted) break;
      // Stall: fewer than 10 % of the bad hexes fixed over the last stall_passes passes.
      if (since_best == 0) best_bad = bad;
      if (++since_best > opt.stall_passes && bad > 0.9 * static_cast<double>(best_bad) && resets >= opt.laplacian_resets) {
        // every reset used and no progress since: the passes that are left would repeat this window
        r.gave_up = true;
        log::debug("primal", "untangle pass {}: {} bad hexes, no progress in {} passes after {} Laplacian resets; "
                   "the passes stop", r.passes, bad, opt.stall_passes, resets);
        break;
      }
      if (since_best > opt.stall_passes && bad > 0.9 * static_cast<double>(best_bad) && resets < opt.laplacian_resets) {
        // Stalled: reset the tangled region (inverted hexes plus two rings) by plain Laplacian iterations
        // with everything around it fixed, then untangle again from there.
        ++resets;
        since_best = 0;
        for (int ring = 0; ring < 2; ++ring) {
          std::vector<std::uint8_t> grown = tangled;
          for (std::size_t i = 0; i < x.size(); ++i)
            if (tangled[i])
              for (NodeId j : adj.neighbors(NodeId(i))) grown[j.idx()] = 1;
          tangled.swap(grown);
        }
        for (int it = 0; it < 100; ++it)
          for (std::size_t i = 0; i < x.size(); ++i) {
            if (!tangled[i] || mob[i] != detail::kFree) continue;
            auto nb = adj.neighbors(NodeId(i));
            Vec3 avg{};
            for (NodeId j : nb) avg += x[j.idx()];
            x[i] = avg / static_cast<double>(nb.size());
          }
        log::debug("primal", "untangle pass {}: stalled with {} bad hexes, Laplacian reset of the tangled region",
                   r.passes, bad);
        continue;
      }
      if (progress.due())
        progress.say(fmt::format("pass {}, {} hexes below the target, min corner det {:.3e}", r.passes, bad, dmin));
      if (since_best > opt.stall_passes) since_best = 0;  // new window
      p.eps = dmin < 0 ? std::sqrt(opt.eps0 * opt.eps0 + 0.04 * dmin * dmin) : opt.eps0;
      log::debug("primal", "untangle pass {}: {} hexes below target, min corner det {:.3e}, eps {:.2e}", r.passes, bad,
                 dmin, p.eps);
      if (col.off.empty()) col = colour_nodes(m, adj, mob);
      for (int s = 0; s < opt.sweeps_per_pass; ++s) {
        std::vector<std::uint8_t> act = active;
        r.moved_nodes += sweep(m, adj, mob, col, act, opt.boundary, t, p, 0.0);
      }
    }
  };
  // Node-by-node passes first. With `global`, small tangles (the weave's placements, <= 2000 free nodes)
  // are also untangled by the global phase from the start, larger ones only when the passes fail (as a
  // fallback from their result); the better state (fewer inverted hexes, then higher min SJ) is kept.
  const auto start = m.positions().raw();
  local_passes(opt.max_passes);
  if (opt.global && !out_of_time()) {
    const InversionCount a = count_inverted(m);
    const auto passes_result = m.positions().raw();
    detail::GlobalUntangleOptions go;
    go.rings = opt.global_rings;
    go.theta = opt.theta;
    go.target_min_det = opt.target_min_det;
    go.max_free_nodes = 2000;
    // When the passes have untangled the mesh, the run from the start is only a try for a better state (kept when it
    // ends with a higher min SJ): it gets the smaller budget (on a paved sphere at 0.35 the full one was 1.4 s of
    // L-BFGS that ended tangled, against 0.1 s of passes)
    // So it is too when a hex has an inverted corner of fixed nodes only: then no run can untangle every hex.
    const bool only_try = a.inverted == 0 || r.frozen_inverted > 0;
    go.work_budget = only_try ? opt.global_try_budget : opt.global_work_budget;
    detail::GlobalUntangleResult g;
    if (go.work_budget > 0) {
      m.positions().raw() = start;
      g = detail::untangle_global(m, adj, mob, t, go);
    }
    if (g.free_nodes == 0) {
      go.work_budget = r.frozen_inverted > 0 ? opt.global_try_budget : opt.global_work_budget;
      m.positions().raw() = passes_result;
      if (a.inverted > 0) {
        go.max_free_nodes = 20000;
        g = detail::untangle_global(m, adj, mob, t, go);
      }
    }
    if (g.free_nodes > 0) {
      log::debug("primal", "global untangle: {} free nodes, {} hexes, {} eps updates, {} L-BFGS iterations, min "
                 "corner det {:.3e} -> {:.3e}",
                 g.free_nodes, g.hexes, g.outer, g.iterations, g.dmin_before, g.dmin_after);
      if (!out_of_time()) local_passes(opt.max_passes);
      const InversionCount b = count_inverted(m);
      if (b.inverted > a.inverted || (b.inverted == a.inverted && b.min_sj < a.min_sj))
        m.positions().raw() = passes_result;
    }
  }
  run.finish(m);
  std::string why;
  if (r.budget_hit) why += fmt::format(", stopped at the time budget of {:.1f} s", opt.max_seconds);
  if (r.frozen_inverted > 0)
    why += fmt::format(", {} hexes with an inverted corner of fixed nodes only stay inverted", r.frozen_inverted);
  if (r.gave_up && !r.success) why += fmt::format(", gave up: no progress in {} passes after every reset", opt.stall_passes);
  log::info("primal", "untangle: {} -> {} inverted hexes in {} passes, min scaled Jacobian {:.4f} -> {:.4f} ({:.2f} s{})",
            r.inverted_before, r.inverted_after, r.passes, r.min_sj_before, r.min_sj_after, r.seconds, why);
  return r;
}

namespace {
/// What smooth_shape needs to know of the mesh before it moves anything, from one parallel pass over the hexes
/// (after the targets): the smallest corner determinant over target volume, the inversion count and minimum
/// scaled Jacobian, the hexes that are not perfect cubes (scaled Jacobian below 1 - 1e-9) and the energy (added
/// in the same blocks and order as total_energy: the same value bit for bit).
struct SmoothStart {
  double dmin = std::numeric_limits<double>::max();
  InversionCount quality;
  std::vector<std::uint8_t> imperfect;
  std::size_t imperfect_count = 0;
  double energy = 0;
};
SmoothStart smooth_start(const HexMesh& m, const detail::HexTargets& t, const EnergyParams& p) {
  constexpr std::size_t kGrain = 4096;
  const std::size_t nh = m.num_hexes(), nb = (nh + kGrain - 1) / kGrain;
  SmoothStart st;
  st.imperfect.assign(nh, 0);
  struct Part {
    double dmin = std::numeric_limits<double>::max();
    InversionCount q;
    std::size_t imperfect = 0;
  };
  std::vector<Part> part(nb);
  const auto& x = m.positions().raw();
  st.energy = parallel::sum_blocks(nh, kGrain, [&](std::size_t b, std::size_t e) {
    Part& pt = part[b / kGrain];
    quality::HexCoords c;
    double en = 0;
    for (std::size_t h = b; h < e; ++h) {
      const Hex& hx = m.hexes().raw()[h];
      pt.dmin = std::min(pt.dmin, detail::hex_min_corner_D(x, hx, t.s[h]));
      for (int i = 0; i < 8; ++i) c[i] = x[hx[i].idx()];
      const double sj = quality::hex_scaled_jacobian(c);
      pt.q.min_sj = std::min(pt.q.min_sj, sj);
      if (sj <= 0) ++pt.q.inverted;
      if (sj < 1.0 - 1e-9) {
        st.imperfect[h] = 1;
        ++pt.imperfect;
      }
      en += detail::hex_energy(x, hx, t.s[h], t.h2[h], p);
    }
    return en;
  });
  for (const Part& pt : part) {
    st.dmin = std::min(st.dmin, pt.dmin);
    st.quality.min_sj = std::min(st.quality.min_sj, pt.q.min_sj);
    st.quality.inverted += pt.q.inverted;
    st.imperfect_count += pt.imperfect;
  }
  if (nh == 0) st.quality.min_sj = 0;
  return st;
}
}  // namespace

SmoothResult smooth_shape(HexMesh& m, const SmoothOptions& opt) {
  if (opt.boundary.mode == BoundaryMode::Slide && !opt.boundary.projector)
    throw Error("smooth: boundary mode Slide needs a projector");
  phases::Scope phase("smooth");
  Timer timer;
  EnergyParams p{opt.energy, opt.theta, 1e-12, opt.sj_guard};
  auto t = detail::hex_targets(m);
  SmoothStart st = smooth_start(m, t, p);
  auto log_result = [&](const SmoothResult& r) {
    log::info("primal", "smooth {}: {} sweeps, energy {:.6g} -> {:.6g}, min scaled Jacobian {:.4f} -> {:.4f} ({:.2f} s)",
              opt.energy == ShapeEnergy::ConditionNumber ? "condition number" : "mean ratio", r.passes,
              r.energy_before, r.energy_after, r.min_sj_before, r.min_sj_after, r.seconds);
  };
  if (m.num_hexes() > 0 && st.dmin > 0 && st.imperfect_count == 0) {
    // Every hex is a perfect cube: the energy is at its minimum around every node, no sweep would move a node (the
    // sweep below starts from the nodes of imperfect hexes only). One pass, nothing moved, no adjacency built.
    SmoothResult r;
    r.inverted_before = r.inverted_after = st.quality.inverted;
    r.min_sj_before = r.min_sj_after = st.quality.min_sj;
    r.success = st.quality.inverted == 0;
    r.passes = 1;
    r.energy_before = r.energy_after = st.energy;
    r.seconds = timer.seconds();
    log_result(r);
    return r;
  }
  detail::SmoothRun run(m, opt.boundary, st.quality);
  SmoothResult& r = run.result;
  // Any non-positive corner makes the barrier infinite: untangle first.
  bool untangled = false;
  if (m.num_hexes() > 0 && st.dmin <= 0) {
    untangled = true;
    if (!opt.untangle_first) return run.abandon();
    UntangleOptions uo = opt.untangle;
    uo.boundary = opt.boundary;
    auto u = untangle(m, uo);
    r.budget_hit = u.budget_hit;
    if (!u.success) {
      run.finish(m);
      log::warn("primal", "smooth: untangling failed, {} inverted hexes remain; shape smoothing skipped",
                u.inverted_after);
      return r;
    }
    // the nodes moved: targets, energy and the imperfect hexes again
    t = detail::hex_targets(m);
    const InversionCount keep = st.quality;
    st = smooth_start(m, t, p);
    st.quality = keep;
  }
  const MeshAdjacency& adj = run.adj;
  const auto& mob = run.mob;
  r.energy_before = st.energy;
  double e_prev = r.energy_before;
  // Start from the nodes of imperfect hexes only: around a node whose hexes are all cubes the energy is
  // already at its minimum (a mapped brick costs one quality pass, no sweep).
  std::vector<std::uint8_t> active(m.num_nodes(), 0);
  for (std::size_t h = 0; h < m.num_hexes(); ++h)
    if (st.imperfect[h])
      for (NodeId n : m.hexes().raw()[h]) active[n.idx()] = 1;
  std::size_t total_moves = 0;
  const Colouring col = colour_nodes(m, adj, mob);
  // Past max_sweeps, sweeps go on while a hex is still inverted (its centre Jacobian, which the corner barrier does not
  // see, e.g. after an untangling that left one) and the energy still drops, up to max_sweeps + extra_sweeps_inverted.
  const int most = opt.max_sweeps + std::max(opt.extra_sweeps_inverted, 0);
  for (; r.passes < most; ++r.passes) {
    if (r.passes >= opt.max_sweeps && count_inverted(m).inverted == 0) break;
    std::size_t moves = sweep(m, adj, mob, col, active, opt.boundary, t, p, opt.cull_tolerance);
    r.moved_nodes += moves;
    total_moves += moves;
    // nothing moved: the energy is the one before, bit for bit
    double e = moves == 0 ? e_prev : total_energy(m, t, p);
    log::debug("primal", "smooth sweep {}: {} node moves, energy {:.6g}", r.passes, moves, e);
    bool converged = moves == 0 || (e_prev - e) < opt.rel_tolerance * std::abs(e_prev);
    e_prev = e;
    if (converged) {
      ++r.passes;
      break;
    }
  }
  r.energy_after = e_prev;
  if (total_moves == 0 && !untangled) {
    // no node moved since the quality before was measured
    r.inverted_after = r.inverted_before;
    r.min_sj_after = r.min_sj_before;
    r.success = r.inverted_after == 0;
  } else {
    run.finish(m);
  }
  r.seconds = timer.seconds();
  log_result(r);
  return r;
}

}  // namespace hexloom::primal

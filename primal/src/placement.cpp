// Initial interior-node placement for connectivity-only hex meshes (see placement.hpp; layered front
// offset + harmonic fill, smoothing-notes.md §5, then untangling/smoothing, §2-3).
#include "hexloom/primal/placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <optional>

#include "detail/front_offset.hpp"
#include "detail/laplace_solve.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/primal/adjacency.hpp"
#include "hexloom/primal/smooth.hpp"

namespace hexloom::primal {

namespace {
std::vector<int> layers_of(const MeshAdjacency& adj, std::size_t nn, std::size_t k) {
  std::vector<int> layer(nn, -1);
  std::deque<NodeId> q;
  for (std::size_t i = 0; i < std::min(k, nn); ++i) {
    layer[i] = 0;
    q.push_back(NodeId(i));
  }
  while (!q.empty()) {
    NodeId n = q.front();
    q.pop_front();
    for (NodeId j : adj.neighbors(n))
      if (layer[j.idx()] < 0) {
        layer[j.idx()] = layer[n.idx()] + 1;
        q.push_back(j);
      }
  }
  return layer;
}
}  // namespace

std::vector<int> node_layers(const HexMesh& m, std::size_t k) { return layers_of(MeshAdjacency(m), m.num_nodes(), k); }

PlacementResult place_interior_nodes(HexMesh& m, std::size_t k, const PlacementOptions& opt) {
  phases::Scope phase("placement");
  PlacementResult res;
  if (k > m.num_nodes())
    throw MeshError(fmt::format("place interior nodes: {} boundary nodes but the mesh has {} nodes", k, m.num_nodes()));
  std::optional<MeshAdjacency> adj_own(std::in_place, m);
  if (opt.repair_links) {
    phases::Scope p("placement/link check");
    res.links = repair_link_defects(m, *adj_own);
    if (res.links.defects_after > 0)
      log::warn("primal", "placement: this connectivity has no valid embedding (no placement can make every corner "
                "Jacobian positive): {}", find_link_defects(m).to_string());
    if (res.links.pillows > 0) adj_own.emplace(m);  // the repair added hexes
  }
  const std::size_t nn = m.num_nodes();
  const MeshAdjacency& adj = *adj_own;
  res.faces = adj.faces();
  for (const HexFace& f : adj.boundary_faces())
    for (NodeId n : m.face_nodes(f.hex, f.face))
      if (n.idx() >= k)
        throw MeshError(fmt::format("place interior nodes: node {} of boundary face {} of hex {} is not among the {} "
                                    "fixed boundary nodes",
                                    n.v, f.face + 1, f.hex.v, k));
  std::vector<int> layer = layers_of(adj, nn, k);
  for (int l : layer) res.max_layer = std::max(res.max_layer, l);

  // Inward normals, weights and local edge length of every boundary node.
  std::vector<std::vector<Vec3>> normals(k);
  std::vector<std::vector<double>> weights(k);
  std::vector<double> hsum(k, 0), hcnt(k, 0);
  for (const HexFace& f : adj.boundary_faces()) {
    Quad q = m.face_nodes(f.hex, f.face);
    Vec3 p[4];
    for (int i = 0; i < 4; ++i) p[i] = m.position(q[i]);
    Vec3 area = cross(p[2] - p[0], p[3] - p[1]) * 0.5;
    double a = norm(area);
    if (!(a > 0)) continue;
    Vec3 inward = -area / a;
    for (int i = 0; i < 4; ++i) {
      std::size_t b = q[i].idx();
      normals[b].push_back(inward);
      weights[b].push_back(a);
      hsum[b] += distance(p[i], p[(i + 1) % 4]) + distance(p[i], p[(i + 3) % 4]);
      hcnt[b] += 2;
    }
  }
  std::vector<Vec3> offset(k);
  for (std::size_t b = 0; b < k; ++b)
    if (hcnt[b] > 0) offset[b] = detail::front_offset(normals[b], weights[b], opt.offset_scale * hsum[b] / hcnt[b]);

  // Layer 1: average of the offsets proposed by the boundary neighbours. Only a boundary node with a single
  // interior neighbour knows where that neighbour goes (straight inward); at concave edges and corners a
  // boundary node has several and proposes nothing. Layer-1 nodes without proposals join the harmonic fill.
  auto& x = m.positions().raw();
  std::vector<int> interior_nbrs(k, 0);
  for (std::size_t b = 0; b < k; ++b)
    for (NodeId j : adj.neighbors(NodeId(b))) interior_nbrs[b] += j.idx() >= k;
  for (std::size_t i = k; i < nn; ++i) {
    if (layer[i] != 1) continue;
    Vec3 s{};
    int c = 0;
    for (NodeId b : adj.neighbors(NodeId(i)))
      if (b.idx() < k && interior_nbrs[b.idx()] == 1) {
        s += x[b.idx()] + offset[b.idx()];
        ++c;
      }
    if (c == 0) {
      layer[i] = 2;  // placed by the harmonic fill below
      continue;
    }
    x[i] = s / c;
    ++res.placed;
  }
  // Deeper layers: harmonic fill (uniform graph Laplacian) with layers 0 and 1 fixed.
  std::vector<int> unknown(nn, -1);
  int nu = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    if (layer[i] >= 2) unknown[i] = nu++;
    if (layer[i] < 0 && !adj.uses(NodeId(i)).empty()) ++res.unreachable;
  }
  constexpr double kTol = 1e-10;
  std::vector<Vec3> rhs, sol;
  bool solved = false;
  std::optional<phases::Scope> harmonic_phase;  // the check and, when it fails, the solve
  if (nu > 0) {
    harmonic_phase.emplace("placement/harmonic solve");
    // The system: row r = unknown node i, degree on the diagonal, -1 per unknown neighbour, fixed ones in b.
    // The nodes' own positions (the weave's) may already solve it (a structured weave of a mapped brick: the
    // grid): then they stay, no matrix or multigrid is built and no CG runs, and the result is a solution to the
    // same tolerance. The test is matrix-free: b and the residual b - A x row by row, in the order the matrix
    // product would add them (so the same bits as relative_residual with the matrix).
    std::vector<std::uint32_t> row_node(static_cast<std::size_t>(nu));
    for (std::size_t i = 0; i < nn; ++i)
      if (unknown[i] >= 0) row_node[static_cast<std::size_t>(unknown[i])] = static_cast<std::uint32_t>(i);
    rhs.resize(row_node.size());
    sol.resize(row_node.size());
    {
      std::vector<Vec3> res_vec(row_node.size());
      parallel::for_blocks(row_node.size(), 4096, [&](std::size_t rb, std::size_t re) {
        for (std::size_t r = rb; r < re; ++r) {
          const std::size_t i = row_node[r];
          auto nb = adj.neighbors(NodeId(i));
          Vec3 b, ax;
          ax += static_cast<double>(nb.size()) * x[i];
          for (NodeId j : nb) {
            if (unknown[j.idx()] >= 0)
              ax += -1.0 * x[j.idx()];
            else if (layer[j.idx()] >= 0)
              b += x[j.idx()];
          }
          rhs[r] = b;
          sol[r] = x[i];
          res_vec[r] = b - ax;
        }
      });
      solved = detail::relative_residual_of(res_vec, rhs) <= kTol;  // false for NaN positions
    }
    if (solved) {
      log::debug("primal", "placement: the weave's positions of the {} deeper nodes solve the harmonic system", nu);
      res.placed += static_cast<std::size_t>(nu);
    }
  }
  if (nu > 0 && !solved) {
    detail::Csr L;
    L.rows = L.cols = static_cast<std::size_t>(nu);
    L.off.reserve(L.rows + 1);
    {
      std::size_t nnz = 0;
      for (std::size_t i = 0; i < nn; ++i)
        if (unknown[i] >= 0) nnz += 1 + adj.neighbors(NodeId(i)).size();
      L.col.reserve(nnz);
      L.val.reserve(nnz);
    }
    for (std::size_t i = 0; i < nn; ++i) {
      const int r = unknown[i];
      if (r < 0) continue;
      auto nb = adj.neighbors(NodeId(i));
      L.col.push_back(static_cast<std::uint32_t>(r));
      L.val.push_back(static_cast<double>(nb.size()));
      for (NodeId j : nb)
        if (unknown[j.idx()] >= 0) {
          L.col.push_back(static_cast<std::uint32_t>(unknown[j.idx()]));
          L.val.push_back(-1.0);
        }
      L.off.push_back(static_cast<std::uint32_t>(L.col.size()));
    }
    {
      // Initial guess: nodes in layer order take the mean of their already placed neighbours.
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < nn; ++i)
        if (unknown[i] >= 0) order.push_back(i);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return layer[a] < layer[b]; });
      for (std::size_t i : order) {
        Vec3 s{};
        int c = 0;
        for (NodeId j : adj.neighbors(NodeId(i)))
          if (layer[j.idx()] >= 0 && layer[j.idx()] < layer[i]) {
            s += x[j.idx()];
            ++c;
          }
        x[i] = c > 0 ? s / c : x[i];
        sol[static_cast<std::size_t>(unknown[i])] = x[i];
      }
    }
    // Conjugate gradients preconditioned by algebraic multigrid: nearly the same iteration count at any size.
    const detail::SolveInfo si = detail::solve_spd(L, rhs, sol, kTol);
    if (!si.converged)
      throw MeshError(fmt::format("place interior nodes: the harmonic system of {} nodes did not converge ({} "
                                  "iterations, relative residual {:.1e})", nu, si.iterations, si.residual));
    log::debug("primal", "placement: harmonic fill of {} nodes, {} CG iterations ({} multigrid levels), residual {:.2e}",
               nu, si.iterations, si.levels, si.residual);
    for (std::size_t i = 0; i < nn; ++i)
      if (unknown[i] >= 0) {
        x[i] = sol[static_cast<std::size_t>(unknown[i])];
        ++res.placed;
      }
  }
  harmonic_phase.reset();
  log::debug("primal", "placement: {} nodes placed in {} layers, {} unreachable", res.placed, res.max_layer,
             res.unreachable);
  if (opt.smooth) {
    SmoothOptions so = opt.smoothing;
    so.boundary.mode = BoundaryMode::Fixed;
    for (std::size_t i = 0; i < k; ++i) so.boundary.fixed_nodes.push_back(NodeId(i));
    phases::Scope p("placement/smoothing");
    res.smoothing = smooth_shape(m, so);
  }
  return res;
}

}  // namespace hexloom::primal

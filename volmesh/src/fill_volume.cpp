// The whole-volume fill of a model volume (see fill_volume.hpp).
#include "fill_volume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/primal/projector.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/worst.hpp"

namespace hexloom::volmesh {

namespace {

/// A fill of the volume, placed and measured, before it goes into the model mesh (a retry may replace it).
struct Attempt {
  VolumeFill out;
  std::vector<fill::BoundaryNode> boundary_nodes;
  QuadMesh qb;                        ///< the diced boundary: the old nodes, then the new boundary nodes
  std::vector<NodeId> reused;         ///< per new boundary node: the node a neighbour's fill made (invalid: none)
  std::vector<std::uint32_t> perm;    ///< fill node -> node of `out.hexes`
  std::map<std::pair<std::uint32_t, std::uint32_t>, NodeId> mid_of;  ///< local (old) edge -> its new midpoint node
  std::size_t n0 = 0, n1 = 0;         ///< old nodes [0, n0), new boundary nodes [n0, n1)
  /// the diagonal each quad was split along (model node ids), for SharedDicing::diagonal when committed
  std::vector<std::pair<std::array<std::uint32_t, 4>, std::pair<std::uint32_t, std::uint32_t>>> diagonals;
};

/// A new boundary node's key in `shared`: its edge's model nodes (an edge midpoint) or its triangle's (a centroid).
std::pair<std::pair<std::uint32_t, std::uint32_t>, std::array<std::uint32_t, 3>> shared_key(
    const std::vector<NodeId>& l2g, const fill::BoundaryNode& b) {
  if (b.a.valid()) {
    const std::uint32_t ga = l2g[b.a.idx()].v, gb = l2g[b.b.idx()].v;
    return {{std::min(ga, gb), std::max(ga, gb)}, {}};
  }
  std::array<std::uint32_t, 3> k{l2g[b.tri[0].idx()].v, l2g[b.tri[1].idx()].v, l2g[b.tri[2].idx()].v};
  std::sort(k.begin(), k.end());
  return {{}, k};
}

/// The node a neighbour's fill made for this boundary node (invalid: none yet); `shared` is not changed.
NodeId shared_node(const SharedDicing& shared, const std::vector<NodeId>& l2g, const fill::BoundaryNode& b) {
  const auto [edge, tri] = shared_key(l2g, b);
  if (b.a.valid()) {
    const auto it = shared.edge_mid.find(edge);
    return it == shared.edge_mid.end() ? NodeId{} : it->second;
  }
  const auto it = shared.centroid.find(tri);
  return it == shared.centroid.end() ? NodeId{} : it->second;
}

/// The same entry, to set (created invalid when absent).
NodeId& shared_slot(SharedDicing& shared, const std::vector<NodeId>& l2g, const fill::BoundaryNode& b) {
  const auto [edge, tri] = shared_key(l2g, b);
  return b.a.valid() ? shared.edge_mid[edge] : shared.centroid[tri];
}

/// One fill of the volume's surface, placed, but not yet in the model mesh (commit_fill puts it there).
Attempt fill_attempt(const geom::Model& model, const ModelMesh& mesh, int v, const QuadMesh& qm,
                     const std::vector<NodeId>& l2g, const fill::FillOptions& opts, const SharedDicing* shared) {
  fill::FillOptions fo = opts;
  fo.smooth = false;  // after the projection below
  auto quad_key = [&](const Quad& n) {
    std::array<std::uint32_t, 4> k{l2g[n[0].idx()].v, l2g[n[1].idx()].v, l2g[n[2].idx()].v, l2g[n[3].idx()].v};
    std::sort(k.begin(), k.end());
    return k;
  };
  if (shared) {
    // quads a neighbour's fill split already are split along the same diagonal
    fo.split.assign(qm.num_quads(), -1);
    for (std::size_t i = 0; i < qm.num_quads(); ++i) {
      const Quad& n = qm.quad(QuadId{i});
      if (auto it = shared->diagonal.find(quad_key(n)); it != shared->diagonal.end()) {
        const std::uint32_t g0 = l2g[n[0].idx()].v, g2 = l2g[n[2].idx()].v;
        fo.split[i] = (std::min(g0, g2) == it->second.first && std::max(g0, g2) == it->second.second) ? 1 : 0;
      }
    }
  }
  fill::FillResult f = fill::fill_by_tet_dicing(qm, fo);
  Attempt at;
  if (shared)
    for (std::size_t i = 0; i < qm.num_quads(); ++i) {
      const Quad& n = qm.quad(QuadId{i});
      const int s = f.split02[i] ? 0 : 1;
      const std::uint32_t a = l2g[n[s].idx()].v, b = l2g[n[s + 2].idx()].v;
      at.diagonals.emplace_back(quad_key(n), std::make_pair(std::min(a, b), std::max(a, b)));
    }
  VolumeFill& out = at.out;
  out.report = f.report;
  out.old_quads = qm.num_quads();
  const std::size_t n0 = at.n0 = qm.num_nodes();

  // renumber: the old surface nodes, the new boundary nodes, the interior
  std::vector<std::uint32_t>& perm = at.perm;
  perm.assign(f.hexes.num_nodes(), 0xffffffffu);
  for (std::size_t i = 0; i < n0; ++i) perm[i] = static_cast<std::uint32_t>(i);
  std::uint32_t next = static_cast<std::uint32_t>(n0);
  for (const fill::BoundaryNode& b : f.boundary_nodes) perm[b.node.idx()] = next++;
  const std::size_t n1 = at.n1 = next;
  for (auto& p : perm)
    if (p == 0xffffffffu) p = next++;
  auto P = [&](NodeId n) { return NodeId{perm[n.idx()]}; };

  // owners of the new boundary nodes: a curve when their edge is a curve edge, else the quad's surface
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> curve_edge;
  for (int c : model.volume_curves(v))
    if (auto it = mesh.curve_nodes.find(c); it != mesh.curve_nodes.end())
      for (std::size_t k = 0; k + 1 < it->second.size(); ++k) {
        const auto a = it->second[k].v, b = it->second[k + 1].v;
        curve_edge[{std::min(a, b), std::max(a, b)}] = c;
      }
  QuadMesh& qb = at.qb;
  for (std::size_t i = 0; i < n0; ++i) qb.add_node(qm.position(NodeId{i}), qm.node_owner(NodeId{i}));
  auto& mid_of = at.mid_of;  // local (old) edge -> new local node
  for (const fill::BoundaryNode& b : f.boundary_nodes) {
    GeomRef owner = qm.quad_owner(b.quad);
    if (b.on_quad_edge) {
      const auto ga = l2g[b.a.idx()].v, gb = l2g[b.b.idx()].v;
      if (auto it = curve_edge.find({std::min(ga, gb), std::max(ga, gb)}); it != curve_edge.end())
        owner = GeomRef::curve(it->second);
      mid_of[{std::min(b.a.v, b.b.v), std::max(b.a.v, b.b.v)}] = P(b.node);
    }
    qb.add_node(f.hexes.position(b.node), owner);
  }
  for (std::size_t i = 0; i < f.boundary.num_quads(); ++i) {
    const Quad& q = f.boundary.quad(QuadId{i});
    qb.add_quad({P(q[0]), P(q[1]), P(q[2]), P(q[3])}, f.boundary.quad_owner(QuadId{i}));
  }

  // the new boundary nodes onto their curves and surfaces (`flat`: where the dicing put them)
  std::vector<Vec3> flat(n1 - n0);
  for (std::size_t n = n0; n < n1; ++n) flat[n - n0] = qb.position(NodeId{n});
  const primal::Projector proj = primal::geom_projector(model, qb);
  for (std::size_t n = n0; n < n1; ++n)
    if (auto p = proj(NodeId{n}, qb.position(NodeId{n}))) qb.set_position(NodeId{n}, *p);

  // nodes a neighbour's fill made already (a shared edge's midpoint, a shared triangle's centroid): the same model
  // node, where that fill left it, and fixed here
  std::vector<NodeId>& reused = at.reused;
  reused.assign(n1 - n0, NodeId{});
  if (shared) {
    for (const fill::BoundaryNode& b : f.boundary_nodes) reused[P(b.node).idx() - n0] = shared_node(*shared, l2g, b);
    for (std::size_t n = n0; n < n1; ++n)
      if (reused[n - n0].valid()) qb.set_position(NodeId{n}, flat[n - n0] = mesh.position(reused[n - n0]));
  }

  // the hexes in the new numbering
  HexMesh& hm = out.hexes;
  std::vector<Vec3> pos(f.hexes.num_nodes());
  for (std::size_t i = 0; i < pos.size(); ++i) pos[perm[i]] = f.hexes.position(NodeId{i});
  for (std::size_t n = n0; n < n1; ++n) pos[n] = qb.position(NodeId{n});
  for (const Vec3& p : pos) hm.add_node(p);
  for (const Hex& h : f.hexes.hexes()) hm.add_hex({P(h[0]), P(h[1]), P(h[2]), P(h[3]), P(h[4]), P(h[5]), P(h[6]), P(h[7])});

  // placement of the interior after the projection (boundary fixed)
  // The new boundary nodes slide on their curves and surfaces (the volume's own nodes stay where they are).
  Timer t;
  primal::BoundaryOptions bo;
  bo.mode = primal::BoundaryMode::Slide;
  bo.projector = proj;
  for (std::size_t i = 0; i < n0; ++i) bo.fixed_nodes.push_back(NodeId{i});
  for (std::size_t n = n0; n < n1; ++n)
    if (reused[n - n0].valid()) bo.fixed_nodes.push_back(NodeId{n});
  std::vector<bool> movable(n1 - n0, true);
  for (std::size_t n = n0; n < n1; ++n) movable[n - n0] = !reused[n - n0].valid();
  out.report.pulled_back = fill::pull_back_inverting_projections(hm, n0, flat, movable);
  if (primal::count_inverted(hm).inverted > 0) {
    primal::UntangleOptions uo;
    uo.boundary = bo;
    primal::untangle(hm, uo);
  }
  if (opts.smooth) {
    primal::SmoothOptions so;
    so.boundary = bo;
    so.max_sweeps = opts.smooth_sweeps;
    so.rel_tolerance = opts.smooth_rel_tolerance;
    primal::smooth_shape(hm, so);
    // then the worst hexes alone (the smoother above improves an average and leaves the minimum where it is). The
    // smart Laplacian that ran between them was dropped: measured on seven filled shapes (docs/fill.md) it never
    // raised the final minimum, lowered it on the cone (0.286 -> 0.145: it slid the apex's edge midpoints to one side)
    // and took 23 s of the 125 s of placement on a 1.36M-hex fill
    primal::WorstOptions wo;
    wo.boundary = bo;
    primal::improve_worst(hm, wo);
  }
  for (std::size_t n = n0; n < n1; ++n) qb.set_position(NodeId{n}, hm.position(NodeId{n}));
  out.report.seconds_smooth = t.seconds();
  fill::set_quality(out.report, hm);
  out.report.boundary_bound = fill::boundary_corner_bound(qb);
  at.boundary_nodes = std::move(f.boundary_nodes);
  return at;
}

/// Put a fill into the model mesh: its new boundary nodes, the volume's curve and surface meshes refined; `qm`
/// becomes the diced boundary and `l2g` maps its nodes.
VolumeFill commit_fill(Attempt&& at, const geom::Model& model, ModelMesh& mesh, int v, QuadMesh& qm,
                       std::vector<NodeId>& l2g, SharedDicing* shared) {
  VolumeFill& out = at.out;
  QuadMesh& qb = at.qb;
  const std::size_t n0 = at.n0, n1 = at.n1;
  const std::vector<NodeId>& reused = at.reused;
  auto P = [&](NodeId n) { return NodeId{at.perm[n.idx()]}; };
  const auto& mid_of = at.mid_of;
  if (shared)
    for (const auto& [quad, diagonal] : at.diagonals) shared->diagonal.emplace(quad, diagonal);

  // the model mesh: new boundary nodes, then the volume's curve and surface meshes refined
  for (std::size_t n = n0; n < n1; ++n)
    l2g.push_back(reused[n - n0].valid() ? reused[n - n0] : mesh.add_node(qb.position(NodeId{n}), qb.node_owner(NodeId{n})));
  if (shared)
    for (const fill::BoundaryNode& b : at.boundary_nodes)
      if (NodeId& g = shared_slot(*shared, l2g, b); !g.valid()) g = l2g[P(b.node).idx()];
  std::map<std::uint32_t, std::uint32_t> g2l;
  for (std::size_t i = 0; i < n0; ++i) g2l[l2g[i].v] = static_cast<std::uint32_t>(i);
  for (int c : model.volume_curves(v)) {
    auto it = mesh.curve_nodes.find(c);
    if (it == mesh.curve_nodes.end()) continue;
    if (shared && !shared->refined_curves.insert(c).second) continue;  // a neighbour's fill refined it
    std::vector<NodeId> refined;
    for (std::size_t k = 0; k < it->second.size(); ++k) {
      if (k > 0) {
        const std::uint32_t a = g2l.at(it->second[k - 1].v), b = g2l.at(it->second[k].v);
        refined.push_back(l2g[mid_of.at({std::min(a, b), std::max(a, b)}).idx()]);
      }
      refined.push_back(it->second[k]);
    }
    it->second = std::move(refined);
  }
  for (int s : model.volume_surfaces(v)) {
    const bool flip = model.surface_sense(s, v) < 0;
    std::vector<Quad>& quads = mesh.surface_quads[s];
    quads.clear();
    for (std::size_t i = 0; i < qb.num_quads(); ++i) {
      if (qb.quad_owner(QuadId{i}) != GeomRef::surface(s)) continue;
      const Quad& q = qb.quad(QuadId{i});
      Quad g{l2g[q[0].idx()], l2g[q[1].idx()], l2g[q[2].idx()], l2g[q[3].idx()]};
      if (flip) std::swap(g[1], g[3]);
      quads.push_back(g);
    }
  }
  qm = std::move(qb);
  return std::move(out);
}

}  // namespace


VolumeFill fill_whole_volume(const geom::Model& model, ModelMesh& mesh, int v, QuadMesh& qm, std::vector<NodeId>& l2g,
                             const fill::FillOptions& opts, SharedDicing* shared) {
  Attempt best = fill_attempt(model, mesh, v, qm, l2g, opts, shared);
  best.out.report.tet_size_factor = opts.tets.size_factor;
  const double first_min = best.out.report.min_scaled_jacobian;
  // a poor minimum where Netgen's interior tets are coarse (a keyway's concave edges): finer tets inside, kept when
  // their minimum is enough higher (fill::finer_fill_is_kept, docs/fill.md)
  for (double factor : opts.retry_size_factors) {
    if (const fill::Retry why = fill::retry_verdict(best.out.report, opts); why != fill::Retry::MayHelp) {
      best.out.report.retry_skipped_by_bound = why == fill::Retry::BoundedBySurface && best.out.report.retries == 0;
      break;
    }
    fill::FillOptions finer = opts;
    finer.tets.size_factor = factor * opts.tets.size_factor;
    Attempt a = fill_attempt(model, mesh, v, qm, l2g, finer, shared);
    ++best.out.report.retries;
    a.out.report.retries = best.out.report.retries;
    if (fill::finer_fill_is_kept(best.out.report, a.out.report, opts)) {
      a.out.report.tet_size_factor = finer.tets.size_factor;
      best = std::move(a);
    }
  }
  best.out.report.first_min_scaled_jacobian = first_min;
  return commit_fill(std::move(best), model, mesh, v, qm, l2g, shared);
}

}  // namespace hexloom::volmesh

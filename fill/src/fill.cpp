/// @file fill.cpp
#include "hexloom/fill/fill.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "hexloom/core/error.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/fill/dice.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/worst.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::fill {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Smallest angle of triangle (a, b, c), in radians, and the cosine of the fold between two triangles.
double min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
    const Vec3 u = q - p, v = r - p;
    const double nu = norm(u), nv = norm(v);
    if (nu == 0 || nv == 0) return 0.0;
    return std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

double split_score(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  // triangles (p, q, r) and (p, r, s): the smaller minimum angle, penalised by the fold between them
  const Vec3 n1 = cross(q - p, r - p), n2 = cross(r - p, s - p);
  const double l1 = norm(n1), l2 = norm(n2);
  const double fold = (l1 > 0 && l2 > 0) ? dot(n1, n2) / (l1 * l2) : -1.0;
  return std::min(min_angle(p, q, r), min_angle(p, r, s)) * (0.5 + 0.5 * fold);
}

/// 12 (3V)^(2/3) / sum of the squared edge lengths: 1 for a regular tet, 0 for a flat one.
double tet_mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double v = dot(cross(b - a, c - a), d - a) / 6.0;
  if (v <= 0) return 0;
  const Vec3 p[4] = {a, b, c, d};
  double l2 = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) l2 += dot(p[i] - p[j], p[i] - p[j]);
  return 12.0 * std::pow(3.0 * v, 2.0 / 3.0) / l2;
}

/// The smallest signed sine of a corner angle of the quads `quads` of `b` (positive: convex and turning with `normal`),
/// with node `moved` at `at`.
double min_corner_sine(const QuadMesh& b, const std::vector<QuadId>& quads, NodeId moved, const Vec3& at,
                       const Vec3& normal) {
  double lo = 1.0;
  for (const QuadId q : quads) {
    const Quad& n = b.quad(q);
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = n[k] == moved ? at : b.position(n[k]);
    for (int k = 0; k < 4; ++k) {
      const Vec3 e1 = p[(k + 1) % 4] - p[k], e2 = p[(k + 3) % 4] - p[k];
      const double l = norm(e1) * norm(e2);
      lo = std::min(lo, l > 0 ? dot(cross(e1, e2), normal) / l : -1.0);
    }
  }
  return lo;
}

double hex_sj(const HexMesh& m, std::uint32_t h) {
  const Hex& hx = m.hexes().raw()[h];
  quality::HexCoords c;
  for (int i = 0; i < 8; ++i) c[i] = m.position(hx[i]);
  return quality::hex_scaled_jacobian(c);
}

}  // namespace

std::size_t place_face_nodes(FillResult& r) {
  // per triangle centroid: its three diced quads and the hexes that use it
  std::vector<std::int64_t> slot(r.hexes.num_nodes(), -1);
  std::vector<const BoundaryNode*> faces;
  for (const BoundaryNode& b : r.boundary_nodes)
    if (!b.a.valid()) {
      slot[b.node.idx()] = static_cast<std::int64_t>(faces.size());
      faces.push_back(&b);
    }
  std::vector<std::vector<QuadId>> quads_of(faces.size());
  std::vector<std::vector<std::uint32_t>> hexes_of(faces.size());
  for (std::size_t i = 0; i < r.boundary.num_quads(); ++i)
    for (const NodeId n : r.boundary.quad(QuadId{i}))
      if (slot[n.idx()] >= 0) quads_of[static_cast<std::size_t>(slot[n.idx()])].push_back(QuadId{i});
  for (std::size_t h = 0; h < r.hexes.num_hexes(); ++h)
    for (const NodeId n : r.hexes.hexes().raw()[h])
      if (slot[n.idx()] >= 0) hexes_of[static_cast<std::size_t>(slot[n.idx()])].push_back(static_cast<std::uint32_t>(h));
  std::size_t moved = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const BoundaryNode& b = *faces[f];
    const NodeId g = b.node;
    const Vec3 a = r.hexes.position(b.tri[0]), bb = r.hexes.position(b.tri[1]), c = r.hexes.position(b.tri[2]);
    const Vec3 nrm = cross(bb - a, c - a);
    if (norm(nrm) == 0) continue;
    const Vec3 normal = nrm / norm(nrm);
    auto at = [&](double l0, double l1) { return l0 * a + l1 * bb + (1 - l0 - l1) * c; };
    const Vec3 start = r.hexes.position(g);
    double best = min_corner_sine(r.boundary, quads_of[f], g, start, normal);
    double bl0 = 1.0 / 3, bl1 = 1.0 / 3;
    // a grid over the triangle's middle (every barycentric coordinate at least 0.1), then a finer one around the best
    for (double step : {1.0 / 24, 1.0 / 96}) {
      const double c0 = bl0, c1 = bl1;
      const int span = step > 0.02 ? 24 : 4;
      for (int i = -span; i <= span; ++i)
        for (int j = -span; j <= span; ++j) {
          const double l0 = step > 0.02 ? i * step + 0.5 : c0 + i * step, l1 = step > 0.02 ? j * step + 0.5 : c1 + j * step;
          if (l0 < 0.1 || l1 < 0.1 || 1 - l0 - l1 < 0.1) continue;
          const double q = min_corner_sine(r.boundary, quads_of[f], g, at(l0, l1), normal);
          if (q > best) best = q, bl0 = l0, bl1 = l1;
        }
    }
    const Vec3 to = at(bl0, bl1);
    if (norm(to - start) == 0) continue;
    // kept when the hexes that use the node stay valid and their worst does not drop below min(0.3, its old value)
    double before = 1.0;
    for (const std::uint32_t h : hexes_of[f]) before = std::min(before, hex_sj(r.hexes, h));
    r.hexes.set_position(g, to);
    double after = 1.0;
    for (const std::uint32_t h : hexes_of[f]) after = std::min(after, hex_sj(r.hexes, h));
    if (after > 0 && after >= std::min(0.3, before)) {
      r.boundary.set_position(g, to);
      ++moved;
    } else {
      r.hexes.set_position(g, start);
    }
  }
  return moved;
}

double boundary_corner_bound(const QuadMesh& boundary) {
  double bound = 1.0;
  for (const Quad& q : boundary.quads())
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = boundary.position(q[k]);
      const Vec3 e1 = boundary.position(q[(k + 1) % 4]) - p, e2 = boundary.position(q[(k + 3) % 4]) - p;
      const double l = norm(e1) * norm(e2);
      bound = std::min(bound, l > 0 ? norm(cross(e1, e2)) / l : 0.0);
    }
  return bound;
}

Retry retry_verdict(const FillReport& rep, const FillOptions& opts) {
  if (!(rep.min_scaled_jacobian < opts.retry_below)) return Retry::AboveFloor;
  if (rep.tets > opts.retry_max_tets) return Retry::TooBig;
  if (!(rep.min_scaled_jacobian < opts.retry_bound_share * rep.boundary_bound)) return Retry::BoundedBySurface;
  return Retry::MayHelp;
}

bool finer_tets_may_help(const FillReport& rep, const FillOptions& opts) {
  return retry_verdict(rep, opts) == Retry::MayHelp;
}

bool finer_fill_is_kept(const FillReport& kept, const FillReport& finer, const FillOptions& opts) {
  // the gap is measured to a floor of at most 0.2, so that a high `set fill quality` does not discard real gains
  const double a = kept.min_scaled_jacobian, b = finer.min_scaled_jacobian, floor = std::min(opts.retry_below, 0.2);
  return b > a && (b >= floor || b - a >= 0.5 * (floor - a));
}

std::size_t pull_back_inverting_projections(HexMesh& hm, std::size_t first, const std::vector<Vec3>& flat,
                                            const std::vector<bool>& movable) {
  const std::size_t nb = flat.size();
  auto flat_sj = [&](std::size_t h) {  // with the new boundary nodes where the dicing put them
    const Hex& hx = hm.hexes().raw()[h];
    quality::HexCoords c;
    for (int i = 0; i < 8; ++i) {
      const std::size_t n = hx[i].idx();
      c[i] = n >= first && n < first + nb ? flat[n - first] : hm.position(hx[i]);
    }
    return quality::hex_scaled_jacobian(c);
  };
  // a hex is pulled back from while inverted or, projected, below half its unprojected scaled Jacobian and 0.1: a
  // barely valid hex after the projection is as hard for the smoothers as an inverted one
  auto bad = [&](std::size_t h) {
    const double q = hex_sj(hm, static_cast<std::uint32_t>(h));
    return q <= 0 || (q < 0.1 && q < 0.5 * flat_sj(h));
  };
  // the hexes with a node that is off its unprojected place, and among them the bad ones
  std::vector<std::vector<std::uint32_t>> hexes_of(nb);  // per new boundary node, its hexes
  std::vector<std::uint32_t> inverted;
  for (std::size_t h = 0; h < hm.num_hexes(); ++h) {
    bool moved = false;
    for (const NodeId n : hm.hexes().raw()[h])
      if (n.idx() >= first && n.idx() < first + nb) {
        hexes_of[n.idx() - first].push_back(static_cast<std::uint32_t>(h));
        moved = moved || hm.position(n) != flat[n.idx() - first];
      }
    if (moved && bad(h)) inverted.push_back(static_cast<std::uint32_t>(h));
  }
  std::vector<int> pulls(nb, 0);
  std::size_t pulled = 0;
  while (!inverted.empty()) {
    std::set<std::size_t> nodes;  // this round's nodes to pull back
    for (const std::uint32_t h : inverted)
      for (const NodeId n : hm.hexes().raw()[h])
        if (n.idx() >= first && n.idx() < first + nb && movable[n.idx() - first] &&
            hm.position(n) != flat[n.idx() - first])
          nodes.insert(n.idx() - first);
    if (nodes.empty()) break;  // inverted by nodes this cannot move (a neighbour's): the untangler's work
    std::set<std::uint32_t> touched;
    for (const std::size_t i : nodes) {
      const NodeId n{first + i};
      if (pulls[i]++ == 0) ++pulled;
      hm.set_position(n, pulls[i] >= 6 ? flat[i] : flat[i] + 0.5 * (hm.position(n) - flat[i]));
      touched.insert(hexes_of[i].begin(), hexes_of[i].end());
    }
    std::set<std::uint32_t> still(inverted.begin(), inverted.end());
    for (const std::uint32_t h : touched) {
      if (bad(h)) still.insert(h);
      else still.erase(h);
    }
    inverted.assign(still.begin(), still.end());
  }
  return pulled;
}

void set_quality(FillReport& rep, const HexMesh& hexes) {
  const primal::MeshSummary q = primal::mesh_summary(hexes, 0);
  rep.min_scaled_jacobian = q.min_sj;
  rep.mean_scaled_jacobian = q.avg_sj;
  rep.inverted = q.negative;
}

bool split_on_02(const QuadMesh& s, QuadId q) {
  const Quad& n = s.quad(q);
  const Vec3 &p0 = s.position(n[0]), &p1 = s.position(n[1]), &p2 = s.position(n[2]), &p3 = s.position(n[3]);
  return split_score(p0, p1, p2, p3) >= split_score(p1, p2, p3, p0);
}

FillResult fill_by_tet_dicing(const QuadMesh& surface, const FillOptions& opts) {
  if (surface.num_quads() == 0) throw MeshError("fill: the surface mesh has no quads");
  if (const std::vector<std::string> why = check_valid(surface, true); !why.empty())
    throw MeshError("fill: the surface mesh is not closed and oriented: " + why.front());
  FillResult out;
  FillReport& rep = out.report;
  rep.surface_quads = surface.num_quads();

  // 1. two triangles per quad
  TriSurface tri;
  tri.points.assign(surface.positions().begin(), surface.positions().end());
  std::vector<bool> on02(surface.num_quads());
  // a diagonal must not be an edge of the surface or another quad's diagonal (two quads sharing two opposite
  // corners, e.g. around a cone's apex): the triangle surface would not be a manifold
  std::set<std::pair<std::uint32_t, std::uint32_t>> taken;
  auto key = [](NodeId a, NodeId b) { return std::make_pair(std::min(a.v, b.v), std::max(a.v, b.v)); };
  for (const Quad& n : surface.quads())
    for (int k = 0; k < 4; ++k) taken.insert(key(n[k], n[(k + 1) % 4]));
  for (std::size_t i = 0; i < surface.num_quads(); ++i) {
    const QuadId q{i};
    const Quad& n = surface.quad(q);
    const bool forced = i < opts.split.size() && opts.split[i] >= 0;
    on02[i] = forced ? opts.split[i] == 1 : split_on_02(surface, q);
    const bool free02 = !taken.count(key(n[0], n[2])), free13 = !taken.count(key(n[1], n[3]));
    if (forced && !(on02[i] ? free02 : free13))
      throw MeshError(fmt::format("fill: quad {} (nodes {} {} {} {}) must be split along the diagonal a neighbouring "
                                  "volume's fill used, which is an edge of this surface or another quad's diagonal",
                                  i, n[0].v, n[1].v, n[2].v, n[3].v));
    if (!free02 && !free13)
      throw MeshError(fmt::format("fill: quad {} (nodes {} {} {} {}) cannot be split into two triangles: both its "
                                  "diagonals are edges of the surface or diagonals of other quads",
                                  i, n[0].v, n[1].v, n[2].v, n[3].v));
    if (on02[i] ? !free02 : !free13) on02[i] = !on02[i];
    taken.insert(on02[i] ? key(n[0], n[2]) : key(n[1], n[3]));
    if (on02[i]) {
      tri.triangles.push_back({n[0].v, n[1].v, n[2].v});
      tri.triangles.push_back({n[0].v, n[2].v, n[3].v});
    } else {
      tri.triangles.push_back({n[1].v, n[2].v, n[3].v});
      tri.triangles.push_back({n[1].v, n[3].v, n[0].v});
    }
  }
  rep.triangles = tri.triangles.size();
  out.split02 = on02;

  // 2. tets, 3. dicing
  auto t0 = std::chrono::steady_clock::now();
  TetMesh tets;
  std::optional<phases::Scope> tet_phase(std::in_place, "fill: tets (Netgen)");
  try {
    tets = tetrahedralize(tri, opts.tets);
  } catch (const MeshError& e) {
    // say which quads cross each other, when some do
    const std::vector<TriangleCrossing> c = find_crossings(tri, 3);
    if (c.empty()) throw;
    std::string where;
    for (const TriangleCrossing& x : c) {
      auto name = [&](std::uint32_t t) {
        const QuadId q{t / 2};
        const GeomRef o = surface.quad_owner(q);
        return o.valid() ? fmt::format("quad {} of surface {}", q.v, o.id) : fmt::format("quad {}", q.v);
      };
      where += fmt::format("{}{} crosses {} at ({:.4g}, {:.4g}, {:.4g})", where.empty() ? "" : "; ", name(x.a),
                           name(x.b), x.at.x, x.at.y, x.at.z);
    }
    throw MeshError(fmt::format("{}: the surface mesh crosses itself: {}", e.what(), where));
  }
  rep.sharp_points = open_sharp_vertices(tets, surface.num_nodes());
  tet_phase.reset();
  rep.seconds_tets = seconds_since(t0);
  rep.tets = tets.tets.size();
  {
    double sum = 0, lo = 1;
    for (const auto& k : tets.tets) {
      const double q = tet_mean_ratio(tets.points[k[0]], tets.points[k[1]], tets.points[k[2]], tets.points[k[3]]);
      sum += q;
      lo = std::min(lo, q);
    }
    rep.tet_min_quality = lo;
    rep.tet_mean_quality = rep.tets ? sum / static_cast<double>(rep.tets) : 0;
  }
  t0 = std::chrono::steady_clock::now();
  std::optional<phases::Scope> dice_phase(std::in_place, "fill: dice");
  DicedNodes where;
  out.hexes = dice(tets, &where);
  rep.hexes = out.hexes.num_hexes();

  // the diced boundary, six quads per input quad
  auto edge_node = [&](std::uint32_t a, std::uint32_t b) {
    const std::array<std::uint32_t, 2> k{std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(where.edge_nodes.begin(), where.edge_nodes.end(), k,
                               [](const auto& e, const auto& key) { return e.first < key; });
    HEXLOOM_ASSERT(it != where.edge_nodes.end() && it->first == k, "diced boundary edge without a node");
    return it->second;
  };
  auto face_node = [&](std::array<std::uint32_t, 3> k) {
    std::sort(k.begin(), k.end());
    auto it = std::lower_bound(where.face_nodes.begin(), where.face_nodes.end(), k,
                               [](const auto& e, const auto& key) { return e.first < key; });
    HEXLOOM_ASSERT(it != where.face_nodes.end() && it->first == k, "diced boundary face without a node");
    return it->second;
  };
  for (const Vec3& p : out.hexes.positions()) out.boundary.add_node(p);
  for (std::size_t n = 0; n < surface.num_nodes(); ++n) out.boundary.set_node_owner(NodeId{n}, surface.node_owner(NodeId{n}));
  std::vector<bool> seen(out.hexes.num_nodes(), false);
  for (std::size_t i = 0; i < surface.num_quads(); ++i) {
    const QuadId q{i};
    const Quad& n = surface.quad(q);
    const int s = on02[i] ? 0 : 1;  // the diagonal joins n[s] and n[s + 2]
    const std::uint32_t d0 = n[s].v, d1 = n[(s + 2) % 4].v;
    for (int t = 0; t < 2; ++t) {
      const auto& tr = tri.triangles[2 * i + t];
      const NodeId g = face_node({tr[0], tr[1], tr[2]});
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tr[k], b = tr[(k + 1) % 3], c = tr[(k + 2) % 3];
        out.boundary.add_quad({NodeId{a}, edge_node(a, b), g, edge_node(c, a)}, surface.quad_owner(q));
        out.boundary_source.push_back(q);
        const bool diagonal = (std::min(a, b) == std::min(d0, d1) && std::max(a, b) == std::max(d0, d1));
        const NodeId m = edge_node(a, b);
        if (!seen[m.idx()]) {
          seen[m.idx()] = true;
          out.boundary_nodes.push_back({m, q, NodeId{a}, NodeId{b}, {}, !diagonal});
        }
      }
      if (!seen[g.idx()]) {
        seen[g.idx()] = true;
        out.boundary_nodes.push_back({g, q, NodeId{}, NodeId{}, {NodeId{tr[0]}, NodeId{tr[1]}, NodeId{tr[2]}}, false});
      }
    }
  }
  for (const BoundaryNode& b : out.boundary_nodes) out.boundary.set_node_owner(b.node, surface.quad_owner(b.quad));
  rep.boundary_quads = out.boundary.num_quads();
  rep.seconds_dice = seconds_since(t0);
  dice_phase.reset();

  // the triangles' centroids where their three diced quads are better shaped (a right triangle's centroid gives 3/5)
  if (opts.place_face_nodes) rep.face_nodes_moved = place_face_nodes(out);

  // 4. smoothing (boundary fixed)
  if (opts.smooth) {
    t0 = std::chrono::steady_clock::now();
    primal::SmoothOptions so;
    so.max_sweeps = opts.smooth_sweeps;
    so.rel_tolerance = opts.smooth_rel_tolerance;
    primal::smooth_shape(out.hexes, so);
    primal::improve_worst(out.hexes);
    rep.seconds_smooth = seconds_since(t0);
  }

  set_quality(rep, out.hexes);
  rep.boundary_bound = boundary_corner_bound(out.boundary);
  return out;
}

}  // namespace hexloom::fill

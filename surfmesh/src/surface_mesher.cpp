/// Orchestration of `mesh surface` / `mesh volume` surface meshing: scheme choice, interval matching
/// over all surfaces at once, curve meshing, then one scheme per surface.
#include "hexloom/surfmesh/surface_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>

#include "detail/boundary.hpp"
#include "detail/paver.hpp"
#include "detail/quad_collapse.hpp"
#include "detail/sphere_pave.hpp"
#include "detail/structured.hpp"
#include "detail/surface_crossings.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/interval_matching.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace hexloom::surfmesh {
namespace {

using detail::BoundaryLoop;

struct Plan {
  int surface = 0;
  Scheme scheme = Scheme::Pave;
  bool automatic = false;
  std::vector<std::vector<geom::CurveUse>> loops;  ///< as oriented in the 2-D domain
  std::vector<detail::DomainLoop> dloops;
  std::array<int, 4> corner_use{};  ///< map: curve uses (of loop 0) starting at the 4 corners
  std::vector<int> dirs;            ///< submap: direction of each curve use of loop 0
  int cubed_n = 0;                  ///< > 0: a whole sphere, meshed as a cubed sphere with n x n per face
  std::array<int, 3> cubed_axes{};  ///< a closed ovoid: intervals along each axis of its cube (cubed_n their maximum)
  int sphere_ring = 0;              ///< > 0: a whole sphere paved as two domes on an equator of this many nodes
  bool apex = false;                ///< a cone reaching its apex (developed domain, fan of quads at the apex)
  double circle_size = 0;           ///< circle: target element size (sets the number of rings)
  int hole_rings = 0;               ///< hole: rings between the two loops (distance between them / size)
  /// hole chosen by scheme auto for a thin ring: both loops also even (>= 6), so that the face can be paved instead
  /// when the spokes fold (the loops' nodes a fraction of the gap out of line)
  bool thin_ring = false;
  /// thin ring: the loops' counts a multiple of this (2, 4 or 8), so that their nodes line up across the gap
  int ring_multiple = 2;
  mutable bool paved_instead = false;  ///< set by mesh_one when a thin ring was paved
};

/// Target element size of a surface (its own size or count, else its volumes', else the defaults) and whether it is
/// automatic: owners_size() over the surface, then over its volumes, then fallback_size(), as curve_target() does.
SizeRequest surface_size_request(const geom::Model& model, const MeshSpecs& specs, int s, double extent) {
  if (auto own = owners_size(model, specs.surfaces, {s}, extent)) return *own;
  if (auto vol = owners_size(model, specs.volumes, model.surface_volumes(s), extent)) return *vol;
  return fallback_size(model, specs);
}

double surface_size(const geom::Model& model, const MeshSpecs& specs, int s, double extent) {
  return surface_size_request(model, specs, s, extent).size;
}

/// The curvature of a face across the rings of the hole and circle schemes, estimated from the turn of its normal
/// between neighbours of a 7 x 7 grid over its (u, v) bounds: the smallest radius of curvature (infinity on planes),
/// and whether it curves one way only (cylinders and cones by their kind; other faces when the normal turns along one
/// parameter direction only, such as a B-spline or extruded cylinder).
struct SurfaceCurvature {
  double min_radius = std::numeric_limits<double>::infinity();
  bool one_way = false;
};

SurfaceCurvature surface_curvature(const geom::Model& model, int s) {
  SurfaceCurvature c;
  const geom::SurfaceKind kind = model.surface_kind(s);
  if (kind == geom::SurfaceKind::Plane) return c;
  const geom::UVBox b = model.surface_uv_bounds(s);
  constexpr int K = 6;
  std::vector<Vec3> p, n;
  for (int i = 0; i <= K; ++i)
    for (int j = 0; j <= K; ++j) {
      const double u = b.u0 + (b.u1 - b.u0) * i / K, v = b.v0 + (b.v1 - b.v0) * j / K;
      p.push_back(model.surface_point(s, u, v));
      n.push_back(model.surface_normal(s, u, v));
    }
  std::array<double, 2> kappa{0, 0};  // the largest turn rate along u and along v
  auto pair = [&](int a, int e, int dir) {
    const double d = norm(p[a] - p[e]), ln = norm(n[a]) * norm(n[e]);
    if (!(d > 1e-12) || !(ln > 1e-12)) return;  // a pole or a degenerate side
    kappa[dir] = std::max(kappa[dir], std::acos(std::clamp(dot(n[a], n[e]) / ln, -1.0, 1.0)) / d);
  };
  for (int i = 0; i <= K; ++i)
    for (int j = 0; j <= K; ++j) {
      if (i < K) pair(i * (K + 1) + j, (i + 1) * (K + 1) + j, 0);
      if (j < K) pair(i * (K + 1) + j, i * (K + 1) + j + 1, 1);
    }
  const double most = std::max(kappa[0], kappa[1]);
  if (most > 0) c.min_radius = 1 / most;
  c.one_way = kind == geom::SurfaceKind::Cylinder || kind == geom::SurfaceKind::Cone ||
              std::min(kappa[0], kappa[1]) <= 1e-3 * most;
  return c;
}

/// The size inside a curved face (a whole sphere, a hole or circle face: the schemes that set their interior spacing
/// themselves) of smallest radius of curvature r: surface_size(), and when that is automatic, at most
/// curvature_spacing() over the face's volumes (the rules of the curves, with the half sagitta of faces that may
/// curve both ways unless `one_way`).
double curved_surface_size(const geom::Model& model, const MeshSpecs& specs, int s, double r, bool one_way,
                           double extent) {
  const SizeRequest req = surface_size_request(model, specs, s, extent);
  if (!req.automatic) return req.size;
  const double h = curvature_spacing(model, specs, model.surface_volumes(s), r, !one_way);
  if (h < req.size)
    log::debug("surfmesh", "surface {}: size {:.3g} inside (radius of curvature {:.3g}{})", s, h, r,
               one_way ? ", one way" : "");
  return std::min(req.size, h);
}

double curved_surface_size(const geom::Model& model, const MeshSpecs& specs, int s, double extent) {
  const SurfaceCurvature c = surface_curvature(model, s);
  return curved_surface_size(model, specs, s, c.min_radius, c.one_way, extent);
}

const SurfaceSpec* surface_spec(const MeshSpecs& specs, int s) {
  auto it = specs.surfaces.find(s);
  return it == specs.surfaces.end() ? nullptr : &it->second;
}

/// Corners for mapping: the 4 End vertices when the loop has exactly 4 and no corner/reversal;
/// when `force`, the 4 vertices of smallest angle.
std::optional<std::array<int, 4>> map_corners(const geom::Model& model, const detail::DomainLoop& loop,
                                              const std::vector<VertexType>& types, const SurfaceSpec* spec, bool force) {
  std::vector<int> ends;
  bool other = false;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (types[i] == VertexType::End) ends.push_back(static_cast<int>(i));
    else if (types[i] != VertexType::Side) other = true;
  }
  if (ends.size() == 4 && !other) return std::array<int, 4>{ends[0], ends[1], ends[2], ends[3]};
  if (!force || loop.uses.size() < 4) return std::nullopt;
  std::vector<std::pair<double, int>> by_angle;
  for (std::size_t i = 0; i < loop.uses.size(); ++i) {
    auto cv = model.curve_vertices(loop.uses[i].curve);
    int v = loop.uses[i].forward ? cv[0] : cv[1];
    double a = loop.angle[i];
    if (spec && spec->vertex_types.count(v)) a = spec->vertex_types.at(v) == VertexType::End ? -1 : 1e9;
    by_angle.push_back({a, static_cast<int>(i)});
  }
  std::sort(by_angle.begin(), by_angle.end());
  std::array<int, 4> c{by_angle[0].second, by_angle[1].second, by_angle[2].second, by_angle[3].second};
  std::sort(c.begin(), c.end());
  return c;
}

/// A face with two loops whose gap is narrow against the element size and nearly uniform (a thin ring: a shoulder
/// between a fillet and a step, the annulus between a bore and its counterbore): paving would have to fit less than
/// a row between the loops, the hole scheme joins them by single spokes. The gap is the area over the mean
/// perimeter; it is uniform when every sample of either loop lies within [0.5, 2] gaps of the other loop.
/// @return the rings for the hole scheme, or 0 when the face is not such a ring.
int thin_ring_rings(const geom::Model& model, const MeshSpecs& specs, const std::vector<std::vector<geom::CurveUse>>& loops,
                    const std::vector<detail::DomainLoop>& dloops, int s) {
  // smooth loops of arcs (circles, ellipses; no corner): the spokes of loops with corners skew and fold where the
  // two loops' curves are divided differently (a shelled box's rim)
  if (loops.size() != 2 || dloops.size() != 2) return 0;
  for (const auto& dl : dloops)
    for (std::size_t i = 0; i < dl.uses.size(); ++i) {
      const geom::CurveKind k = model.curve_kind(dl.uses[i].curve);
      if (k != geom::CurveKind::Circle && k != geom::CurveKind::Ellipse) return 0;
      if (dl.uses.size() > 1 && std::abs(dl.angle[i] - std::numbers::pi) > 0.35) return 0;
    }
  std::array<std::vector<Vec3>, 2> pts;
  std::array<double, 2> length{0, 0};
  for (int l = 0; l < 2; ++l)
    for (const auto& cu : loops[l]) {
      if (model.curve_is_seam(cu.curve)) return 0;
      const double len = model.curve_length(cu.curve);
      length[l] += len;
      for (int k = 0; k < 24; ++k) pts[l].push_back(model.curve_point_at_length(cu.curve, len * (k + 0.5) / 24));
    }
  // the size across: with the curvature sizing on a curved ring (a sphere zone is no thin ring at a coarse size)
  const double h = curved_surface_size(model, specs, s, std::max(length[0], length[1]));
  const double gap = model.surface_area(s) / (0.5 * (length[0] + length[1]));
  if (!(gap > 0) || gap > 0.75 * h) return 0;
  for (int l = 0; l < 2; ++l)
    for (const Vec3& p : pts[l]) {
      double d = 1e300;
      for (const Vec3& q : pts[1 - l]) d = std::min(d, norm(p - q));
      // the samples of the other loop are up to about length / 48 apart
      const double slack = 0.5 * length[1 - l] / static_cast<double>(pts[1 - l].size());
      if (d > 2 * gap + slack || d < 0.5 * gap - slack) return 0;
    }
  return 1;
}

/// A thin ring whose loops are one closed curve each: their nodes lie at theta_k + 2 pi k / N about the ring's centre,
/// theta_k their vertices' angles, so they line up across the gap when N (theta_1 - theta_0) / 2 pi is an integer.
/// Gmsh's boolean demo's rings (a cylinder's circle, vertex at 0 degrees, in a sphere's circle, vertex at 90): 14
/// intervals put every spoke half an interval (0.23) askew across a gap of 0.07, and the hole scheme's spokes crossed,
/// paving failed and the face could not be meshed; a multiple of 4 lines them up. @return the smallest multiple
/// (2, 4 or 8) that puts the nodes within 1.8 degrees of each other, 2 when none does or the loops are not single
/// closed curves.
int ring_alignment_multiple(const geom::Model& model, const std::vector<std::vector<geom::CurveUse>>& loops, int s) {
  if (loops.size() != 2 || loops[0].size() != 1 || loops[1].size() != 1) return 2;
  std::array<Vec3, 2> vertex;
  Vec3 centre;
  for (int l = 0; l < 2; ++l) {
    const int c = loops[l][0].curve;
    if (!model.curve_is_closed(c)) return 2;
    vertex[l] = model.vertex_position(model.curve_vertices(c)[0]);
    const double len = model.curve_length(c);
    if (l == 1)
      for (int k = 0; k < 24; ++k) centre += model.curve_point_at_length(c, len * k / 24) * (1.0 / 24);
  }
  const geom::Projection ip = model.surface_interior_point(s);
  const Vec3 n = model.surface_normal(s, ip.u, ip.v);
  const Vec3 a = vertex[0] - centre, b = vertex[1] - centre;
  const double turn = std::atan2(dot(n, cross(a, b)), dot(a, b)) / (2 * std::numbers::pi);
  for (int m : {2, 4, 8}) {
    const double x = turn * m;
    if (std::abs(x - std::round(x)) <= 0.005 * m) return m;  // within 1.8 degrees
  }
  return 2;
}

Plan plan_surface(const geom::Model& model, const MeshSpecs& specs, int s) {
  Plan p;
  p.surface = s;
  detail::SurfaceDomain dom(model, s);
  p.dloops = detail::domain_loops(model, dom, s);
  for (const auto& dl : p.dloops) {
    std::vector<geom::CurveUse> l;
    for (const auto& u : dl.uses) l.push_back({u.curve, u.forward});
    p.loops.push_back(l);
  }
  const SurfaceSpec* spec = surface_spec(specs, s);
  Scheme want = spec ? spec->scheme : Scheme::Auto;
  p.automatic = want == Scheme::Auto;
  if (want == Scheme::Circle) {
    // CUBIT's circle scheme: faces bounded by one closed loop (disks, caps)
    auto refuse = [&](const std::string& why) {
      return MeshError(fmt::format("circle surface {}: {}; scheme circle needs a face bounded by a single closed curve "
                                   "loop (a disk); use pave",
                                   s, why));
    };
    if (dom.closed_sphere()) throw refuse("the surface is a whole sphere with no boundary");
    if (p.loops.empty()) throw refuse("the surface has no boundary loop (a closed periodic face)");
    if (p.loops.size() > 1) throw refuse(fmt::format("the surface has {} boundary loops (holes)", p.loops.size()));
    double perimeter = 0;
    for (const auto& cu : p.loops[0]) {
      // a loop through a seam closes a periodic face around itself (cylinder side, cone reaching its apex)
      if (model.curve_is_seam(cu.curve))
        throw refuse(cu.curve > 0 ? fmt::format("its loop runs along the seam curve {} (a periodic face, not a disk)", cu.curve)
                                  : std::string("its loop runs along the seam (a periodic face such as a cylinder side, not a disk)"));
      perimeter += model.curve_length(cu.curve);
    }
    p.scheme = Scheme::Circle;
    p.circle_size = curved_surface_size(model, specs, s, perimeter);
    return p;
  }
  if (want == Scheme::Hole) {
    // CUBIT's hole scheme: faces bounded by an outer loop and one hole (plates with a hole, annuli)
    auto refuse = [&](const std::string& why) {
      return MeshError(fmt::format("hole surface {}: {}; scheme hole needs a face bounded by exactly two curve loops "
                                   "(an outer loop and one hole); use pave",
                                   s, why));
    };
    if (dom.closed_sphere()) throw refuse("the surface is a whole sphere with no boundary");
    if (p.loops.empty()) throw refuse("the surface has no boundary loop (a closed periodic face)");
    if (p.loops.size() == 1) throw refuse("the surface has a single boundary loop (no hole)");
    if (p.loops.size() > 2) throw refuse(fmt::format("the surface has {} boundary loops ({} holes)", p.loops.size(), p.loops.size() - 1));
    std::array<double, 2> length{0, 0};
    for (int l = 0; l < 2; ++l)
      for (const auto& cu : p.loops[l]) {
        if (model.curve_is_seam(cu.curve))
          throw refuse(cu.curve > 0 ? fmt::format("its loop runs along the seam curve {} (a periodic face)", cu.curve)
                                    : std::string("its loop runs along the seam (a periodic face)"));
        length[l] += model.curve_length(cu.curve);
      }
    p.scheme = Scheme::Hole;
    // the mean distance between the loops: area over the mean perimeter (exact on a concentric annulus)
    const double h = surface_size(model, specs, s, std::max(length[0], length[1]));
    const double dist = model.surface_area(s) / (0.5 * (length[0] + length[1]));
    p.hole_rings = std::max(1, static_cast<int>(std::lround(dist / h)));
    // across a curved ring (a sphere zone between two circles) the curvature sizing of automatic sizes
    const double hc = curved_surface_size(model, specs, s, std::max(length[0], length[1]));
    if (hc < h) p.hole_rings = std::max(p.hole_rings, static_cast<int>(std::ceil(dist / hc - 0.05)));
    return p;
  }
  if (dom.closed_sphere()) {
    if (want == Scheme::Pave) {  // two domes sharing the equator (detail/sphere_pave.hpp)
      const double circumference = 2 * std::numbers::pi * dom.sphere_radius();
      p.scheme = Scheme::Pave;
      p.sphere_ring = detail::sphere_equator_nodes(
          dom.sphere_radius(), curved_surface_size(model, specs, s, dom.sphere_radius(), false, circumference));
      return p;
    }
    const double quarter = std::numbers::pi / 2 * dom.sphere_radius();  // a cube edge on the sphere
    p.scheme = Scheme::Map;
    // n per cube edge: the grid lines through a cube face's centre span a quarter circle
    p.cubed_n = std::max(1, static_cast<int>(std::lround(quarter / surface_size(model, specs, s, quarter))));
    p.cubed_n = std::max(p.cubed_n, static_cast<int>(std::ceil(
                                        quarter / curved_surface_size(model, specs, s, dom.sphere_radius(), false, quarter) - 0.05)));
    return p;
  }
  if (dom.closed_ovoid()) {
    // no curve to pave from or to map: a cubed sphere on the face's box ellipsoid, each axis with the intervals of a
    // quarter of its ellipse (about pi / 2 times its half size); 2 (nx ny + ny nz + nz nx) quads, even
    if (want == Scheme::Pave)
      log::info("surfmesh", "surface {}: a closed face without curves is meshed as a cubed sphere, not paved", s);
    p.scheme = Scheme::Map;
    const Vec3 a = dom.ovoid_axes();
    // an automatic size also follows the curvature as on a sphere (curved_surface_size), with the smallest radius of
    // curvature of the box ellipsoid: (smallest half size)^2 / largest, at the ends of its longest axis
    const double lo = std::min({a.x, a.y, a.z}), hi = std::max({a.x, a.y, a.z});
    for (int k = 0; k < 3; ++k) {
      const double quarter = std::numbers::pi / 2 * a[k];
      int& n = p.cubed_axes[static_cast<std::size_t>(k)];
      n = std::max(1, static_cast<int>(std::lround(quarter / surface_size(model, specs, s, quarter))));
      n = std::max(n, static_cast<int>(std::ceil(quarter / curved_surface_size(model, specs, s, lo * lo / hi, false, quarter) -
                                                 0.05)));
    }
    p.cubed_n = std::max({p.cubed_axes[0], p.cubed_axes[1], p.cubed_axes[2]});
    return p;
  }
  if (p.loops.empty()) throw MeshError(fmt::format("mesh surface {}: the surface has no boundary loop", s));
  bool around_apex = false;  // the seam runs into the apex: the face closes around it
  if (dom.cone_apex())
    for (const auto& cu : p.loops[0]) {
      auto cv = model.curve_vertices(cu.curve);
      if (model.curve_is_seam(cu.curve) && (cv[0] == dom.apex_vertex() || cv[1] == dom.apex_vertex())) around_apex = true;
    }
  if (around_apex) {
    // CUBIT meshes cones with pave: the apex is a boundary node where the two seam sides meet
    if (want == Scheme::Map || want == Scheme::Submap)
      throw MeshError(fmt::format("{} surface {}: the surface is a cone reaching its apex (a degenerate side); use pave or auto",
                                  to_string(want), s));
    p.scheme = Scheme::Pave;
    p.apex = true;
    return p;
  }
  std::vector<VertexType> types = detail::loop_vertex_types(model, p.dloops[0], spec);
  const bool single = p.loops.size() == 1;
  if (want == Scheme::Auto) {
    if (int rings = thin_ring_rings(model, specs, p.loops, p.dloops, s); rings > 0) {
      log::debug("surfmesh", "surface {}: a thin ring between its two loops, meshed with hole", s);
      p.scheme = Scheme::Hole;
      p.hole_rings = rings;
      p.thin_ring = true;
      p.ring_multiple = ring_alignment_multiple(model, p.loops, s);
      return p;
    }
    if (single) {
      if (auto c = map_corners(model, p.dloops[0], types, spec, false)) {
        p.scheme = Scheme::Map;
        p.corner_use = *c;
        return p;
      }
      p.dirs = detail::loop_directions(types);
      if (!p.dirs.empty()) {
        p.scheme = Scheme::Submap;
        return p;
      }
    }
    p.scheme = Scheme::Pave;
    std::string angles;
    for (double a : p.dloops[0].angle) angles += fmt::format(" {:.0f}", a * 180 / std::numbers::pi);
    log::debug("surfmesh", "surface {}: paved; the corner angles of its outer loop (degrees):{}", s, angles);
    return p;
  }
  p.scheme = want;
  if (want == Scheme::Map || want == Scheme::Submap) {
    if (!single)
      throw MeshError(fmt::format("{} surface {}: surfaces with holes are not supported by this scheme; use pave",
                                  to_string(want), s));
    if (want == Scheme::Map) {
      auto c = map_corners(model, p.dloops[0], types, spec, true);
      if (!c)
        throw MeshError(fmt::format("map surface {}: needs 4 corners, its loop has {} vertices", s, p.loops[0].size()));
      p.corner_use = *c;
    } else {
      p.dirs = detail::loop_directions(types);
      if (p.dirs.empty())
        throw MeshError(fmt::format("submap surface {}: the vertex types do not make a rectilinear loop", s));
    }
  }
  return p;
}

std::vector<int> uses_between(const std::vector<geom::CurveUse>& loop, int a, int b) {
  std::vector<int> out;
  const int n = static_cast<int>(loop.size());
  for (int i = a; i != b; i = (i + 1) % n) out.push_back(loop[i].curve);
  if (a == b) for (int i = 0; i < n; ++i) out.push_back(loop[(a + i) % n].curve);
  return out;
}

void add_constraints(const Plan& p, IntervalProblem& P) {
  if (p.cubed_n > 0 || p.sphere_ring > 0) return;
  if (p.scheme == Scheme::Map) {
    const auto& L = p.loops[0];
    const auto& c = p.corner_use;
    P.equalities.push_back({p.surface, uses_between(L, c[0], c[1]), uses_between(L, c[2], c[3])});
    P.equalities.push_back({p.surface, uses_between(L, c[1], c[2]), uses_between(L, c[3], c[0])});
  } else if (p.scheme == Scheme::Submap) {
    IntervalProblem::Equality ei{p.surface, {}, {}}, ej{p.surface, {}, {}};
    for (std::size_t k = 0; k < p.loops[0].size(); ++k) {
      int c = p.loops[0][k].curve;
      switch (p.dirs[k]) {
        case 0: ei.plus.push_back(c); break;
        case 2: ei.minus.push_back(c); break;
        case 1: ej.plus.push_back(c); break;
        default: ej.minus.push_back(c); break;
      }
    }
    P.equalities.push_back(ei);
    P.equalities.push_back(ej);
  } else if (p.scheme == Scheme::Circle) {
    // a multiple of 4 (a square centre patch) unless every count on the loop is fixed
    IntervalProblem::EvenLoop e{p.surface, 0, {}, 4};
    for (const auto& cu : p.loops[0]) {
      e.curves.push_back(cu.curve);
      if (!P.curves.at(cu.curve).fixed) e.multiple = 4;
    }
    P.even_loops.push_back(e);
  } else if (p.scheme == Scheme::Hole) {
    // the spokes join the loops node to node: the same count on both
    IntervalProblem::Equality e{p.surface, {}, {}};
    for (const auto& cu : p.loops[0]) e.plus.push_back(cu.curve);
    for (const auto& cu : p.loops[1]) e.minus.push_back(cu.curve);
    P.equalities.push_back(e);
    if (p.thin_ring)
      for (std::size_t l = 0; l < 2; ++l) {
        IntervalProblem::EvenLoop el{p.surface, static_cast<int>(l), {}, 6, p.ring_multiple};
        for (const auto& cu : p.loops[l]) el.curves.push_back(cu.curve);
        P.even_loops.push_back(el);
      }
  } else {
    for (std::size_t l = 0; l < p.loops.size(); ++l) {
      IntervalProblem::EvenLoop e{p.surface, static_cast<int>(l), {}, 6};
      for (const auto& cu : p.loops[l]) e.curves.push_back(cu.curve);
      P.even_loops.push_back(e);
    }
  }
}

/// Reverse a loop in place (material stays on the left once the caller has fixed the orientation).
void reverse_loop(BoundaryLoop& L) {
  const std::size_t N = L.nodes.size();
  auto rev = [N](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < N; ++k) v[k] = old[(N - k) % N];
  };
  rev(L.nodes);
  rev(L.uv);
  rev(L.vertex);
  L.signed_area = -L.signed_area;
}

/// Mean boundary edge length in the 2-D domain.
double mean_edge(const std::vector<BoundaryLoop>& loops) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& L : loops)
    for (std::size_t i = 0; i < L.uv.size(); ++i) {
      sum += detail::norm(L.uv[(i + 1) % L.uv.size()] - L.uv[i]);
      ++n;
    }
  return n ? sum / n : 1.0;
}

/// Cone apex. In the developed sector the apex is a boundary node where both seam sides meet; seen in
/// 3-D the sector closes around it, so a single quad there would have two coincident edges, and on a
/// sharp cone the sector is too narrow near the apex for paving. The apex corner is replaced by a
/// polar patch and the loop runs around it:
/// * ring 1, a fan of m >= 3 kites (apex, ray j, diagonal j, ray j+1; about 90 degrees each in the
///   sector, narrower on sharp cones: with 2 kites the apex's two quads would share both their edges there, a
///   doublet that no valid hex mesh has on its boundary; the fill's tets at such an apex gave hexes of min scaled
///   Jacobian 0.06 to 0.18 on a cone r1.5 h3 at most sizes, docs/fill.md);
/// * rings 2..K through the next seam nodes, 2m quads each (columns on the rays and diagonals), while
///   the ring is still narrow (arc per column <= 1.2 seam spacings). K is odd, so the patch always
///   changes the face's quad count parity by exactly one (the interval matching counts on that).
/// Rays 0 and m are the seam nodes. @return the patch quads (counter-clockwise in the domain).
std::vector<Quad> apex_patch(const detail::SurfaceDomain& dom, ModelMesh& mesh, BoundaryLoop& L) {
  using detail::Vec2;
  const std::size_t N = L.nodes.size();
  std::size_t a = N;
  for (std::size_t i = 0; i < N; ++i)
    if (L.vertex[i] == dom.apex_vertex()) a = i;
  if (a == N) throw MeshError(fmt::format("mesh surface {}: the cone apex is not on the boundary loop", dom.surface()));
  auto prev = [&](std::size_t k) { return (a + N - k % N) % N; };  // k-th node before the apex (side P)
  auto next = [&](std::size_t k) { return (a + k) % N; };          // k-th node after the apex (side Q)
  // seam nodes: the same node on both sides, inside the seam (no vertex)
  std::size_t ns = 0;
  while (ns + 1 < N / 2 && L.nodes[prev(ns + 1)] == L.nodes[next(ns + 1)] && L.vertex[next(ns + 1)] == 0) ++ns;
  if (ns == 0)
    throw MeshError(fmt::format("mesh surface {}: the seam needs at least 2 intervals to mesh the cone apex", dom.surface()));
  const Vec2 A = L.uv[a];
  const Vec2 dq = L.uv[next(1)] - A, dp = L.uv[prev(1)] - A;
  double theta = std::atan2(detail::cross(dq, dp), detail::dot(dq, dp));
  if (theta <= 0) theta += 2 * std::numbers::pi;
  const int m = std::max(3, static_cast<int>(std::lround(theta / (std::numbers::pi / 2))));
  const double gamma = theta / m;
  auto rho = [&](std::size_t k) { return 0.5 * (detail::norm(L.uv[prev(k)] - A) + detail::norm(L.uv[next(k)] - A)); };
  // rings: while the arc of a column stays within 1.2 seam spacings; keep 2 seam intervals for paving
  std::size_t K = 1;
  while (K + 1 < ns && theta * rho(K + 1) / (2 * m) <= 1.2 * (rho(K + 1) - rho(K))) ++K;
  if (K % 2 == 0) --K;
  const double phi0 = std::atan2(dq.y, dq.x);
  auto at = [&](double r, double phi) { return A + Vec2{r * std::cos(phi), r * std::sin(phi)}; };
  const GeomRef owner = GeomRef::surface(dom.surface());
  // ring nodes: ray[j] (j = 0..m, on angle phi0 + j gamma) and diag[j] (j = 0..m-1, halfway)
  struct Ring {
    std::vector<NodeId> ray, diag;
    std::vector<Vec2> ray_uv, diag_uv;
  };
  std::vector<Ring> rings(K + 1);
  double rd = 0;
  for (std::size_t k = 1; k <= K; ++k) {
    Ring& R = rings[k];
    R.ray.resize(m + 1), R.ray_uv.resize(m + 1), R.diag.resize(m), R.diag_uv.resize(m);
    const double r = rho(k);
    R.ray[0] = L.nodes[next(k)], R.ray_uv[0] = L.uv[next(k)];
    R.ray[m] = L.nodes[prev(k)], R.ray_uv[m] = L.uv[prev(k)];
    for (int j = 1; j < m; ++j) {
      R.ray_uv[j] = at(r, phi0 + j * gamma);
      R.ray[j] = mesh.add_node(dom.to3d(R.ray_uv[j]), owner);
    }
    rd = k == 1 ? r * std::min(1.5, 1.0 / std::cos(gamma / 2)) : std::max(r, rd + 0.5 * (r - rho(k - 1)));
    for (int j = 0; j < m; ++j) {
      R.diag_uv[j] = at(rd, phi0 + (j + 0.5) * gamma);
      R.diag[j] = mesh.add_node(dom.to3d(R.diag_uv[j]), owner);
    }
  }
  std::vector<Quad> patch;
  for (int j = 0; j < m; ++j) patch.push_back({L.nodes[a], rings[1].ray[j], rings[1].diag[j], rings[1].ray[j + 1]});
  for (std::size_t k = 2; k <= K; ++k) {
    const Ring &I = rings[k - 1], &O = rings[k];
    for (int j = 0; j < m; ++j) {
      patch.push_back({I.ray[j], O.ray[j], O.diag[j], I.diag[j]});
      patch.push_back({I.diag[j], O.diag[j], O.ray[j + 1], I.ray[j + 1]});
    }
  }
  // the loop: ..., prev(K) (= ray m of ring K), diag m-1, ray m-1, ..., diag 0, next(K) (= ray 0), ...
  const Ring& O = rings[K];
  BoundaryLoop out;
  out.curves = L.curves;
  auto push = [&](NodeId n, Vec2 q, int use, int vertex) {
    out.nodes.push_back(n), out.uv.push_back(q), out.use.push_back(use), out.vertex.push_back(vertex);
  };
  for (std::size_t k = K; k + K <= N; ++k) {  // from next(K) around to prev(K) = next(N - K)
    const std::size_t i = next(k);
    push(L.nodes[i], L.uv[i], L.use[i], L.vertex[i]);
  }
  for (int j = m - 1; j >= 0; --j) {
    push(O.diag[j], O.diag_uv[j], L.use[a], 0);
    if (j > 0) push(O.ray[j], O.ray_uv[j], L.use[a], 0);
  }
  out.signed_area = detail::signed_area(out.uv);
  L = std::move(out);
  return patch;
}

/// Fixed interval counts (hard, or curves already meshed) that leave a circle face's loop odd or below 4.
/// @throw MeshError naming the surface and the curves.
void check_circle_counts(const Plan& p, const IntervalProblem& P) {
  int sum = 0;
  std::string fixed;
  for (const auto& cu : p.loops[0]) {
    const CurveTarget& t = P.curves.at(cu.curve);
    if (!t.fixed) return;
    const int k = static_cast<int>(std::lround(t.target));
    sum += k;
    fixed += fmt::format("{}curve {} has {} intervals", fixed.empty() ? "" : ", ", cu.curve, k);
  }
  if (sum % 2 == 0 && sum >= 4) return;
  throw MeshError(fmt::format("circle surface {}: the interval counts of its loop are fixed ({}: {} in all); scheme "
                              "circle needs an even count of at least 4",
                              p.surface, fixed, sum));
}

/// Fixed interval counts (hard, or curves already meshed) that leave a hole face's two loops with different
/// counts, or a fixed loop with fewer than 3. @throw MeshError naming the surface and the curves.
void check_hole_counts(const Plan& p, const IntervalProblem& P) {
  std::array<int, 2> sum{0, 0};
  std::array<bool, 2> fixed{true, true};
  std::array<std::string, 2> what;
  for (int l = 0; l < 2; ++l)
    for (const auto& cu : p.loops[l]) {
      const CurveTarget& t = P.curves.at(cu.curve);
      const int k = static_cast<int>(std::lround(t.target));
      fixed[l] = fixed[l] && t.fixed;
      sum[l] += k;
      what[l] += fmt::format("{}curve {} {}", what[l].empty() ? "" : ", ", cu.curve,
                             t.fixed ? fmt::format("has {} interval{}", k, k == 1 ? "" : "s") : std::string("is free"));
    }
  for (int l = 0; l < 2; ++l)
    if (fixed[l] && sum[l] < 3)
      throw MeshError(fmt::format("hole surface {}: the interval counts of its {} loop are fixed ({}: {} in all); scheme "
                                  "hole needs at least 3",
                                  p.surface, l == 0 ? "outer" : "inner", what[l], sum[l]));
  if (fixed[0] && fixed[1] && sum[0] != sum[1])
    throw MeshError(fmt::format("hole surface {}: the interval counts of its loops are fixed and differ (outer loop: {}, "
                                "{} in all; inner loop: {}, {} in all); scheme hole needs the same count on both loops",
                                p.surface, what[0], sum[0], what[1], sum[1]));
}

/// A circle face left with N = 2 mod 4 intervals (fixed counts allow no multiple of 4) gets an
/// a x (a+1) centre patch; whisker weaving through it can stall (the long and short patch sides of the
/// two ends of a sweep-like volume do not face each other, so a sheet crosses itself there).
void warn_circle_not_square(const Plan& p, const std::map<int, int>& n, const std::map<int, CurveTarget>& targets) {
  int N = 0;
  bool all_fixed = true;
  for (const auto& cu : p.loops[0]) {
    N += n.at(cu.curve);
    all_fixed = all_fixed && targets.at(cu.curve).fixed;
  }
  if (N % 4 != 2) return;
  const int a = (N / 2 + 1) / 2;
  log::warn("surfmesh",
            "circle surface {}: {} intervals on its loop ({}), so the centre patch is {} x {}; a whisker weave "
            "through surface {} may stall (a square patch needs a multiple of 4 intervals)",
            p.surface, N,
            all_fixed ? "the interval counts of its curves are fixed" : "the fixed counts and interval matching allow no multiple of 4",
            a, N / 2 - a, p.surface);
}

std::vector<Quad> mesh_one(const geom::Model& model, ModelMesh& mesh, const Plan& p, detail::CircleLayout* circle,
                           detail::HoleLayout* hole, const detail::PaveOptions& popt) {
  auto pave = [&](const detail::SurfaceDomain& d, const std::vector<BoundaryLoop>& ls, double size) {
    return detail::pave_loops(d, mesh, ls, size, popt, nullptr);
  };
  detail::SurfaceDomain dom(model, p.surface);
  if (p.cubed_n > 0 && dom.closed_ovoid()) return detail::cubed_sphere(dom, mesh, p.cubed_axes);
  if (p.cubed_n > 0) return detail::cubed_sphere(dom, mesh, p.cubed_n);
  if (p.sphere_ring > 0) {
    // the poles of the sphere's parametrisation (v at its ends); the equator is the great circle between
    const geom::UVBox b = model.surface_uv_bounds(p.surface);
    Vec3 pole = model.surface_point(p.surface, 0.5 * (b.u0 + b.u1), b.v1) - dom.sphere_center();
    if (norm(pole) < 1e-6 * dom.sphere_radius()) pole = {0, 0, 1};
    return detail::pave_whole_sphere(dom, mesh, p.sphere_ring, pole);
  }
  std::vector<BoundaryLoop> loops = detail::boundary_loops(model, mesh, dom, p.surface, p.dloops);
  if ((p.scheme == Scheme::Pave || p.scheme == Scheme::Circle) && dom.sphere() && !p.apex) {
    // a sphere face within 153 degrees of its axis is paved in the conformal stereographic domain with a size field
    // (quads of one size on the sphere; detail/paver.hpp; the 2-D scale reaches 1 / cos^2(76.5 deg) = 18 there). Up to
    // 99 degrees only, the sphere less six caps of Gmsh's boolean demo (143 degrees) was paved in the azimuthal domain,
    // whose circles shrink to sin(t) / t of their length (a quarter there): inverted quads, nodes 0.36 off the sphere
    // (beyond 153 degrees the azimuthal domain is kept: the stereographic scale grows without bound)
    double theta = 0;
    for (const auto& L : loops)
      for (detail::Vec2 q : L.uv) theta = std::max(theta, detail::norm(q) / dom.sphere_radius());
    if (theta < 0.85 * std::numbers::pi) {
      dom = dom.sphere_cap(dom.sphere_axis(), true);
      loops = detail::boundary_loops(model, mesh, dom, p.surface, p.dloops);
    }
  }
  // node position of each curve-use start, before any reversal
  std::vector<std::size_t> starts = loops[0].use_start;
  bool reversed0 = false;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    bool want_positive = l == 0;
    if ((loops[l].signed_area > 0) != want_positive) {
      reverse_loop(loops[l]);
      if (l == 0) reversed0 = true;
    }
  }
  const std::size_t N = loops[0].nodes.size();
  if (p.scheme == Scheme::Map) {
    std::array<std::size_t, 4> c;
    for (int k = 0; k < 4; ++k) {
      std::size_t pos = starts[p.corner_use[k]];
      c[k] = reversed0 ? (N - pos) % N : pos;
    }
    std::sort(c.begin(), c.end());
    return detail::map_loop(dom, mesh, loops[0], c);
  }
  if (p.scheme == Scheme::Submap) {
    std::vector<int> edge_dir(N);
    for (std::size_t k = 0; k < p.dirs.size(); ++k) {
      std::size_t a = starts[k], b = k + 1 < starts.size() ? starts[k + 1] : N;
      for (std::size_t i = a; i < b; ++i) edge_dir[i] = p.dirs[k];
    }
    if (reversed0) {
      // edge i of the reversed loop is old edge (N - i - 1), run backwards
      std::vector<int> r(N);
      for (std::size_t i = 0; i < N; ++i) r[i] = (edge_dir[(2 * N - i - 1) % N] + 2) % 4;
      edge_dir = r;
    }
    return detail::submap_loop(dom, mesh, loops[0], edge_dir);
  }
  if (p.scheme == Scheme::Circle) return detail::circle_loop(dom, mesh, loops[0], p.circle_size, circle);
  if (p.scheme == Scheme::Hole) {
    if (!p.thin_ring) return detail::hole_loops(dom, mesh, loops[0], loops[1], p.hole_rings, hole);
    try {
      return detail::hole_loops(dom, mesh, loops[0], loops[1], p.hole_rings, hole);
    } catch (const MeshError& e) {
      // both loops are even (add_constraints), and N quads either way: the volume's parity holds
      log::warn("surfmesh", "{}; surface {} is a thin ring chosen by scheme auto: paved instead", e.what(), p.surface);
      p.paved_instead = true;
      return pave(dom, loops, mean_edge(loops));
    }
  }
  if (p.apex) {
    const double size = mean_edge(loops);
    std::vector<Quad> fan = apex_patch(dom, mesh, loops[0]);
    std::vector<Quad> quads = pave(dom, loops, size);
    quads.insert(quads.end(), fan.begin(), fan.end());
    return quads;
  }
  return pave(dom, loops, mean_edge(loops));
}

/// Quads on the surfaces of volume v.
std::size_t volume_quad_count(const geom::Model& model, const ModelMesh& mesh, int v) {
  std::size_t total = 0;
  for (int s : model.volume_surfaces(v))
    if (auto it = mesh.surface_quads.find(s); it != mesh.surface_quads.end()) total += it->second.size();
  return total;
}

/// "surface 3" / "surfaces 1, 2".
std::string surface_list(const std::vector<int>& ids) {
  std::string s = ids.size() == 1 ? "surface " : "surfaces ";
  for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  return s;
}

/// Volume v's surface mesh came out odd (interval matching's parity holds for paved faces but submapped faces
/// are not in it, a paved face may miss its parity, a neighbour's face is fixed): one quad of one face that this
/// call paved is removed by a diagonal collapse (detail/quad_collapse.hpp), so no curve mesh changes. Faces
/// no other volume uses come first, then faces shared only with volumes of this call that are odd too (both
/// become even), then faces shared with volumes not meshed yet (they take the face's count when they are);
/// never a face that would make another volume of this call odd. Mapped, submapped, circle, hole and sphere
/// faces and faces meshed before this call (by the user) are not touched. Among the faces of the first class
/// that has a valid collapse, the collapse of best quality is made and logged; when there is none, the warning
/// names the faces' reasons and a curve that could take one more interval.
void make_volume_even(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                      const std::map<int, Plan>& plans, const std::vector<int>& volumes, int v,
                      std::vector<SurfaceMeshReport>& reports) {
  const std::size_t total = volume_quad_count(model, mesh, v);
  std::map<std::string, std::vector<int>> refused;  // reason -> surfaces
  std::vector<int> before;                          // surfaces meshed before this call
  std::optional<detail::QuadCollapse> best;
  int best_class = 3;
  for (int s : model.volume_surfaces(v)) {
    auto it = plans.find(s);
    if (it == plans.end()) {
      before.push_back(s);
      refused["meshed before"].push_back(s);
      continue;
    }
    const Plan& p = it->second;
    if (p.cubed_n > 0 || p.sphere_ring > 0 || (p.scheme != Scheme::Pave && !p.paved_instead)) {
      refused[p.cubed_n > 0 && p.cubed_axes[0] > 0 ? std::string("a closed face without curves (cubed)")
              : p.cubed_n > 0 || p.sphere_ring > 0    ? std::string("a whole sphere")
                                                      : std::string(to_string(p.scheme))]
          .push_back(s);
      continue;
    }
    int cls = 0;  // 0: this volume's only; 1: shared with odd volumes of this call; 2: with volumes not meshed yet
    for (int w : model.surface_volumes(s)) {
      if (w == v) continue;
      const bool in_call = std::find(volumes.begin(), volumes.end(), w) != volumes.end();
      if (in_call && volume_quad_count(model, mesh, w) % 2 == 0) cls = 3;
      else cls = std::max(cls, in_call ? 1 : 2);
    }
    if (cls == 3) {
      refused["shared with an even volume"].push_back(s);
      continue;
    }
    if (cls > best_class) continue;
    std::optional<detail::QuadCollapse> c = detail::best_quad_collapse(model, mesh, s);
    if (!c) {
      refused["no quad can collapse"].push_back(s);
      continue;
    }
    if (cls < best_class || c->quality > best->quality) best = c, best_class = cls;
  }
  if (best) {
    detail::apply_quad_collapse(mesh, *best);
    for (SurfaceMeshReport& r : reports)
      if (r.surface == best->surface) {
        const SurfaceQuality q = surface_quality(model, mesh, r.surface);
        r.quads = q.quads;
        r.min_scaled_jacobian = q.min_scaled_jacobian;
        r.mean_scaled_jacobian = q.mean_scaled_jacobian;
        r.min_shape = q.min_shape;
        r.irregular_nodes = q.irregular_nodes;
      }
    log::info("surfmesh", "volume {}: odd surface mesh ({} quads): collapsed one quad of surface {} (now {})", v,
              total, best->surface, volume_quad_count(model, mesh, v));
    return;
  }
  std::string why;
  for (const auto& [reason, ids] : refused) why += fmt::format("{}{}: {}", why.empty() ? "" : "; ", reason, surface_list(ids));
  // a curve whose count the user or a face meshed before fixed is the likeliest place for one more interval
  std::vector<int> curves;
  for (int s : before)
    for (int c : model.surface_curves(s)) curves.push_back(c);
  if (curves.empty()) curves = model.volume_curves(v);
  std::sort(curves.begin(), curves.end());
  int named = curves.empty() ? 0 : curves.front();
  for (int c : curves)
    if (auto it = specs.curves.find(c); it == specs.curves.end() || !it->second.hard) {
      named = c;
      break;
    }
  std::string hint;
  if (auto it = mesh.curve_nodes.find(named); it != mesh.curve_nodes.end())
    hint = fmt::format("; curve {} could take one more interval (it has {})", named, it->second.size() - 1);
  log::warn("surfmesh", "volume {}: the surface mesh has an odd quad count ({}) and no surface can lose a quad ({}){}",
            v, total, why, hint);
}

/// One warning naming the surfaces of this call whose worst quad is below the scaled Jacobian the real-CAD issue
/// asks for (0.3), worst first, with the scheme that made it: the faces to look at before a volume is meshed.
void warn_poor_surfaces(const std::vector<SurfaceMeshReport>& reports) {
  constexpr double kPoor = 0.3;
  std::vector<const SurfaceMeshReport*> poor;
  for (const SurfaceMeshReport& r : reports)
    if (r.quads > 0 && r.min_scaled_jacobian < kPoor) poor.push_back(&r);
  if (poor.empty()) return;
  std::sort(poor.begin(), poor.end(),
            [](const auto* a, const auto* b) { return a->min_scaled_jacobian < b->min_scaled_jacobian; });
  std::string list;
  for (std::size_t i = 0; i < poor.size() && i < 10; ++i)
    list += fmt::format("{}surface {} ({:.3f}, {})", i ? ", " : "", poor[i]->surface, poor[i]->min_scaled_jacobian,
                        to_string(poor[i]->scheme_used));
  if (poor.size() > 10) list += fmt::format(" and {} more", poor.size() - 10);
  log::warn("surfmesh", "{} of {} surface{} meshed ha{} quads below scaled Jacobian {}: {}", poor.size(), reports.size(),
            reports.size() == 1 ? "" : "s", poor.size() == 1 ? "s" : "ve", kPoor, list);
}

/// Size grading of the paved faces: the advancing front grades sizes inside a face only as far as the face has room,
/// so a small face where fine arcs (the curvature rules) meet coarse straight curves (a 90-degree sector 0.21 wide:
/// an arc of 6 intervals between two lines of 1) is left with a front of 8 nodes on which no row fits, and the
/// indirect fallback's quads reach 0.21. Each curve of a paved face gets a spacing of at most h + kGrade w, h the
/// finest spacing of the face's curves of more than one interval, w the face's mean width (2 area / perimeter): a
/// wide face is not changed, a small one is made about even. Only automatic sizes are raised (counts and sizes set
/// by the user are kept). The raised count is a lower bound for the matching (with
/// the chord bounds it follows from, dropped with them). Repeated while a raise refines another face's finest curve.
void grade_paved_faces(const geom::Model& model, const std::map<int, Plan>& plans, std::map<int, CurveTarget>& targets) {
  constexpr double kGrade = 0.5;
  for (int pass = 0; pass < 4; ++pass) {
    bool changed = false;
    for (const auto& [s, p] : plans) {
      if (p.scheme != Scheme::Pave || p.cubed_n > 0 || p.sphere_ring > 0 || p.apex) continue;
      double perimeter = 0, finest = std::numeric_limits<double>::infinity();
      for (const auto& loop : p.loops)
        for (const auto& cu : loop) {
          const double len = model.curve_length(cu.curve);
          perimeter += len;
          const CurveTarget& t = targets.at(cu.curve);
          if (t.target > 1.5 && len > 0) finest = std::min(finest, len / t.target);
        }
      if (!std::isfinite(finest) || !(perimeter > 0)) continue;
      const double limit = finest + kGrade * 2 * model.surface_area(s) / perimeter;
      for (const auto& loop : p.loops)
        for (const auto& cu : loop) {
          CurveTarget& t = targets.at(cu.curve);
          const double len = model.curve_length(cu.curve);
          if (t.fixed || !t.automatic || !(len / t.target > limit * 1.0001)) continue;
          log::debug("surfmesh", "curve {}: {:.3g} -> {:.3g} intervals, graded in surface {} (spacing at most {:.3g})",
                     cu.curve, t.target, len / limit, s, limit);
          t.target = len / limit;
          t.chord_min = std::max(t.chord_min, static_cast<int>(std::ceil(t.target - 0.05)));
          changed = true;
        }
    }
    if (!changed) break;
  }
}

std::vector<SurfaceMeshReport> run(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                                   const std::vector<int>& surfaces, const std::vector<int>& volumes) {
  std::vector<int> todo;
  for (int s : surfaces) {
    if (!model.exists(geom::EntityType::Surface, s)) throw GeometryError(fmt::format("surface {} does not exist", s));
    if (!mesh.is_meshed(GeomRef::surface(s)) && std::find(todo.begin(), todo.end(), s) == todo.end()) todo.push_back(s);
  }
  std::map<int, Plan> plans;
  for (int s : todo) {
    plans[s] = plan_surface(model, specs, s);
    log::debug("surfmesh", "surface {}: planned {}{} ({} loop{})", s, to_string(plans[s].scheme),
               plans[s].automatic ? " (auto)" : "", plans[s].loops.size(), plans[s].loops.size() == 1 ? "" : "s");
  }
  // each curve's target once (curve_gap makes about 13 x 13 distance checks per other loop of its faces): the
  // matching's retries and the circle warning use these
  std::map<int, CurveTarget> targets;
  for (int s : todo)
    for (const auto& loop : plans[s].loops)  // loops include the seams of periodic faces
      for (const auto& cu : loop)
        if (!targets.count(cu.curve)) targets[cu.curve] = curve_target(model, mesh, specs, cu.curve);
  grade_paved_faces(model, plans, targets);
  std::vector<SurfaceMeshReport> reports;
  const std::map<int, Plan> first_plans = plans;
  for (int round = 0;; ++round) {
    plans = first_plans;
    std::vector<int> curves_meshed;  // by this round
    std::map<int, int> n;
    // thin-section and chord lower bounds (CurveTarget::thin_min, chord_min), dropped if matching fails with them
    bool thin_mins = true;
    for (;;) {
      IntervalProblem P;
      for (const auto& [c, t] : targets) {
        P.curves[c] = t;
        if (!thin_mins) P.curves[c].thin_min = P.curves[c].chord_min = 0;
      }
      for (int s : todo)  // the apex fan needs room on the seam
        if (plans[s].apex)
          for (const auto& cu : plans[s].loops[0])
            if (model.curve_is_seam(cu.curve)) P.curves[cu.curve].min = std::max(P.curves[cu.curve].min, 3);
      for (int s : todo) {
        if (plans[s].scheme == Scheme::Circle) check_circle_counts(plans[s], P);
        if (plans[s].scheme == Scheme::Hole) {
          check_hole_counts(plans[s], P);
          for (const auto& loop : plans[s].loops)  // at least 3 spokes
            for (const auto& cu : loop)
              P.curves[cu.curve].min = std::max(P.curves[cu.curve].min, static_cast<int>((3 + loop.size() - 1) / loop.size()));
        }
        add_constraints(plans[s], P);
      }
      for (int v : volumes) {
        IntervalProblem::VolumeParity vp;
        vp.volume = v;
        for (int s : model.volume_surfaces(v)) {
          if (mesh.is_meshed(GeomRef::surface(s))) {
            vp.constant += static_cast<int>(mesh.surface_quads.at(s).size());
            continue;
          }
          auto it = plans.find(s);
          if (it == plans.end()) continue;
          const Plan& p = it->second;
          if (p.cubed_n > 0 || p.sphere_ring > 0) continue;  // 6 n^2 quads, or twice a dome (mirrored): even
          if (p.scheme == Scheme::Map)
            vp.mapped.push_back({s, uses_between(p.loops[0], p.corner_use[0], p.corner_use[1]),
                                 uses_between(p.loops[0], p.corner_use[1], p.corner_use[2])});
          else if (p.scheme == Scheme::Pave) {
            // the apex fan: m quads plus 2m - 2 more loop nodes for the paver, one quad more in parity
            if (p.apex) vp.constant += 1;
            for (std::size_t l = 0; l < p.loops.size(); ++l) vp.paved_loops.push_back({s, static_cast<int>(l)});
          } else if (p.scheme == Scheme::Submap) {
            IntervalProblem::VolumeParity::SubmapFace f{s, {}, p.dirs};
            for (const auto& cu : p.loops[0]) f.curves.push_back(cu.curve);
            vp.submapped.push_back(std::move(f));
          } else if (p.scheme == Scheme::Circle) {
            vp.circle_loops.push_back({s, 0});
          } else if (p.scheme == Scheme::Hole) {
            IntervalProblem::VolumeParity::HoleFace h{s, {}, p.hole_rings};
            for (const auto& cu : p.loops[0]) h.loop.push_back(cu.curve);
            vp.holes.push_back(h);
          }
        }
        P.parities.push_back(vp);
      }
      try {
        n = solve_intervals(P);
        for (const auto& [c, k] : n)
          if (auto it = P.curves.find(c); it != P.curves.end())
            log::debug("surfmesh", "curve {}: {} intervals (target {:.3g})", c, k, it->second.target);
        break;
      } catch (const IntervalMatchingError& e) {
        bool any_thin = false;
        for (const auto& [c, t] : P.curves) any_thin = any_thin || t.thin_min > 1 || t.chord_min > 1;
        if (thin_mins && any_thin) {
          log::info("surfmesh", "{}: matching again without the thin-section and chord lower bounds", e.what());
          thin_mins = false;
          continue;
        }
        auto it = plans.find(e.surface);
        if (it == plans.end() || !it->second.automatic || it->second.scheme == Scheme::Pave) throw;
        log::info("surfmesh", "surface {}: {} constraints conflict with the intervals, using pave", e.surface,
                  to_string(it->second.scheme));
        it->second.scheme = Scheme::Pave;
      }
    }
    for (int s : todo)
      if (plans[s].scheme == Scheme::Circle) warn_circle_not_square(plans[s], n, targets);
    for (auto [c, k] : n) {
      if (!mesh.is_meshed(GeomRef::curve(c))) curves_meshed.push_back(c);
      auto it = specs.curves.find(c);
      mesh_curve(model, mesh, c, k, it == specs.curves.end() ? CurveSpec{} : it->second);
    }
    reports.clear();
    for (int s : todo) {
      Timer t;
      const Plan& p = plans[s];
      detail::CircleLayout layout;
      detail::HoleLayout hole;
      std::vector<Quad> quads;
      try {
        detail::PaveOptions popt = detail::default_pave_options();
        popt.budget_factor *= specs.pave_budget;
        quads = mesh_one(model, mesh, p, &layout, &hole, popt);
      } catch (const MeshError& e) {
        // the face's type and shape next to what the scheme says it tried (issue 13: name the face, its type, what
        // was tried)
        std::size_t curves = 0;
        for (const auto& l : p.loops) curves += l.size();
        static const char* const kinds[] = {"plane", "cylinder", "cone", "sphere", "torus", "B-spline", "other"};
        throw MeshError(fmt::format("{}; surface {} is a {} face with {} loop{} of {} curve{}, area {:.4g}, meshed with {}",
                                    e.what(), s, kinds[static_cast<int>(model.surface_kind(s))], p.loops.size(),
                                    p.loops.size() == 1 ? "" : "s", curves, curves == 1 ? "" : "s",
                                    model.surface_area(s), to_string(p.scheme)));
      }
      mesh.surface_quads[s] = std::move(quads);
      SurfaceQuality q = surface_quality(model, mesh, s);
      SurfaceMeshReport r;
      r.surface = s;
      r.scheme_used = p.paved_instead ? Scheme::Pave : p.scheme;
      if (r.scheme_used == Scheme::Pave)
        r.method = detail::last_pave_method(s) == detail::PaveMethod::AdvancingFront ? "advancing front"
                                                                                    : "indirect fallback";
      if (p.scheme == Scheme::Circle) {
        r.method = fmt::format("centre {}x{}, {} ring{}", layout.a, layout.b, layout.rings, layout.rings == 1 ? "" : "s");
        r.circle_a = layout.a, r.circle_b = layout.b, r.circle_rings = layout.rings;
      }
      if (r.scheme_used == Scheme::Hole) {
        r.method = fmt::format("{} spokes, {} ring{}", hole.spokes, hole.rings, hole.rings == 1 ? "" : "s");
        r.hole_spokes = hole.spokes, r.hole_rings = hole.rings;
      }
      r.quads = q.quads;
      r.min_scaled_jacobian = q.min_scaled_jacobian;
      r.mean_scaled_jacobian = q.mean_scaled_jacobian;
      r.min_shape = q.min_shape;
      r.irregular_nodes = q.irregular_nodes;
      r.seconds = t.seconds();
      log::info("surfmesh", "{}", to_string(r));
      reports.push_back(r);
    }
    // faces of a volume crossing one another in 3-D (each is valid in its own domain): the curves of the faces
    // involved get twice their intervals, and every face and curve this call meshed is meshed again (twice at most)
    std::set<int> crossing;
    std::set<std::uint32_t> at_crossings;  // the nodes of the crossing quads
    for (int v : volumes)
      for (const detail::QuadCrossing& x : detail::volume_surface_crossings(model, mesh, v)) {
        for (NodeId q : x.nodes_a) at_crossings.insert(q.v);
        for (NodeId q : x.nodes_b) at_crossings.insert(q.v);
        const bool a_here = plans.count(x.surface_a) != 0, b_here = plans.count(x.surface_b) != 0;
        log::info("surfmesh", "volume {}: quad {} of surface {} crosses quad {} of surface {} at ({:.4g}, {:.4g}, {:.4g}){}", v,
                  x.quad_a + 1, x.surface_a, x.quad_b + 1, x.surface_b, x.at.x, x.at.y, x.at.z,
                  a_here || b_here ? "" : " (both meshed before: not changed)");
        if (a_here) crossing.insert(x.surface_a);
        if (b_here) crossing.insert(x.surface_b);
      }
    if (crossing.empty()) break;
    if (round >= 2) {
      log::warn("surfmesh", "{} still cross in 3-D after two refinements of their curves; a volume mesher may refuse "
                "them (set their sizes smaller)", surface_list(std::vector<int>(crossing.begin(), crossing.end())));
      break;
    }
    // the curves through the crossing quads' nodes, else (quads away from the boundary) every curve of their faces
    std::set<int> refined;
    for (bool all_curves : {false, true}) {
      for (int s : crossing)
        for (const auto& loop : plans.at(s).loops)
          for (const auto& cu : loop) {
            CurveTarget& t = targets.at(cu.curve);
            if (t.fixed || !n.count(cu.curve) || refined.count(cu.curve)) continue;
            bool near = all_curves;
            if (auto it = mesh.curve_nodes.find(cu.curve); !near && it != mesh.curve_nodes.end())
              for (NodeId q : it->second) near = near || at_crossings.count(q.v) != 0;
            if (!near) continue;
            refined.insert(cu.curve);
            t.target = std::max(t.target, 2.0 * n.at(cu.curve));
            t.min = std::max(t.min, 2 * n.at(cu.curve));
          }
      if (!refined.empty()) break;
    }
    if (refined.empty()) break;
    std::string curves;
    for (int c : refined) curves += (curves.empty() ? "" : " ") + std::to_string(c);
    log::warn("surfmesh", "{} cross in 3-D: meshing again with twice the intervals on their curves (curves {})",
              surface_list(std::vector<int>(crossing.begin(), crossing.end())), curves);
    for (int s : todo) mesh.delete_mesh(GeomRef::surface(s));
    for (int c : curves_meshed) mesh.delete_mesh(GeomRef::curve(c));
  }
  for (int v : volumes)
    if (volume_quad_count(model, mesh, v) % 2 != 0) make_volume_even(model, mesh, specs, plans, volumes, v, reports);
  warn_poor_surfaces(reports);
  return reports;
}

}  // namespace

Scheme auto_scheme(const geom::Model& model, const MeshSpecs& specs, int surface) {
  MeshSpecs s = specs;
  s.surfaces[surface].scheme = Scheme::Auto;
  return plan_surface(model, s, surface).scheme;
}

std::vector<SurfaceMeshReport> mesh_surfaces(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                                             const std::vector<int>& surfaces) {
  // a volume whose every face this call meshes (or is meshed already) gets an even quad count, as mesh volume
  // gives it: `mesh surface all` on a part leaves closed, even volume surfaces for the volume meshers
  std::vector<int> volumes;
  for (int s : surfaces) {
    if (!model.exists(geom::EntityType::Surface, s)) throw GeometryError(fmt::format("surface {} does not exist", s));
    if (mesh.is_meshed(GeomRef::surface(s))) continue;
    for (int v : model.surface_volumes(s)) {
      if (std::find(volumes.begin(), volumes.end(), v) != volumes.end()) continue;
      bool all = true;
      for (int f : model.volume_surfaces(v))
        all = all && (mesh.is_meshed(GeomRef::surface(f)) || std::find(surfaces.begin(), surfaces.end(), f) != surfaces.end());
      if (all) volumes.push_back(v);
    }
  }
  return run(model, mesh, specs, surfaces, volumes);
}

std::vector<SurfaceMeshReport> mesh_volume_surfaces(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                                                    const std::vector<int>& volumes) {
  std::vector<int> surfaces;
  for (int v : volumes) {
    if (!model.exists(geom::EntityType::Volume, v)) throw GeometryError(fmt::format("volume {} does not exist", v));
    for (int s : model.volume_surfaces(v))
      if (std::find(surfaces.begin(), surfaces.end(), s) == surfaces.end()) surfaces.push_back(s);
  }
  return run(model, mesh, specs, surfaces, volumes);
}

QuadMesh volume_boundary_quads(const geom::Model& model, const ModelMesh& mesh, int volume,
                               std::vector<NodeId>& local_to_global) {
  std::vector<std::pair<int, bool>> fl;
  for (int s : model.volume_surfaces(volume)) fl.push_back({s, model.surface_sense(s, volume) < 0});
  return mesh.extract_quads(fl, local_to_global);
}

}  // namespace hexloom::surfmesh

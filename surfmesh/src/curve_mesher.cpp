/// Curve meshing by arc length (CUBIT "scheme equal" and "scheme bias").
#include "hexloom/surfmesh/curve_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fmt/format.h>
#include <limits>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"

namespace hexloom::surfmesh {

double auto_size(const geom::Model& model, double factor) {
  HEXLOOM_PRECONDITION(factor > 0, "auto_size: factor must be positive");
  double sum = 0;
  int n = 0;
  for (int c : model.ids(geom::EntityType::Curve)) {
    sum += model.curve_length(c);
    ++n;
  }
  if (n == 0) return 1.0;
  return factor / 5.0 * (sum / n) / 4.0;
}

double curve_turning(const geom::Model& model, int curve) {
  if (model.curve_kind(curve) == geom::CurveKind::Line) return 0;
  const auto r = model.curve_parameter_range(curve);
  constexpr int K = 32;
  double turn = 0;
  Vec3 prev = model.curve_tangent(curve, r[0]);
  for (int i = 1; i <= K; ++i) {
    const Vec3 t = model.curve_tangent(curve, r[0] + (r[1] - r[0]) * i / K);
    const double c = std::clamp(dot(prev, t) / std::max(1e-300, norm(prev) * norm(t)), -1.0, 1.0);
    turn += std::acos(c);
    prev = t;
  }
  return turn;
}

double sagitta_limit(const geom::Model& model, const MeshSpecs& specs, int volume) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!(specs.volume_tolerance > 0)) return inf;
  double curved_area = 0;
  for (int s : model.volume_surfaces(volume))
    if (model.surface_kind(s) != geom::SurfaceKind::Plane) curved_area += model.surface_area(s);
  const double v = model.volume_measure(volume);
  if (!(curved_area > 0) || !(v > 0)) return inf;
  return 1.5 * specs.volume_tolerance * v / curved_area;
}

int chord_intervals(double length, double turn, double sagitta) {
  HEXLOOM_PRECONDITION(sagitta > 0, "chord_intervals: the sagitta must be positive");
  if (!(turn > 1e-9) || !(length > 0)) return 1;
  const double r = length / turn;
  if (sagitta >= r) return 1;
  const double step = 2 * std::acos(1 - sagitta / r);  // the turn of one chord of that sagitta
  return std::max(1, static_cast<int>(std::ceil(turn / step - 1e-9)));
}

std::optional<SizeRequest> owners_size(const geom::Model& model, const std::map<int, SurfaceSpec>& table,
                                       const std::vector<int>& owners, double extent) {
  double sum = 0;
  int n = 0;
  bool automatic = false;
  for (int o : owners) {
    auto it = table.find(o);
    if (it == table.end()) continue;
    const SurfaceSpec& sp = it->second;
    if (sp.size) {
      sum += *sp.size;
    } else if (extent > 0 && sp.intervals && *sp.intervals > 0) {
      sum += extent / *sp.intervals;
    } else if (sp.auto_factor) {
      sum += auto_size(model, *sp.auto_factor);
      automatic = true;
    } else {
      continue;
    }
    ++n;
  }
  if (n == 0) return std::nullopt;
  return SizeRequest{sum / n, automatic};
}

SizeRequest fallback_size(const geom::Model& model, const MeshSpecs& specs) {
  if (specs.default_size) return {*specs.default_size, false};
  return {auto_size(model, 5.0), true};
}

double chord_sagitta(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes, double r,
                     bool two_way) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!(specs.volume_tolerance > 0) || !std::isfinite(r) || !(r > 0)) return inf;
  double limit = inf;
  for (int v : volumes) limit = std::min(limit, sagitta_limit(model, specs, v));
  if (!std::isfinite(limit)) return inf;
  // a solid cylinder (V / A = r / 2) has 0.75 f r, a solid sphere (r / 3, halved two-way) 0.25 f r
  const double floor = (two_way ? 0.25 : 0.75) * specs.volume_tolerance * r;
  return std::max((two_way ? 0.5 : 1.0) * limit, floor);
}

CurvatureIntervals curvature_intervals(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes,
                                       double length, double turn) {
  CurvatureIntervals ci;
  if (!(turn > 1e-6)) return ci;
  if (specs.arc_intervals > 0)
    ci.quarter_turn = static_cast<int>(std::ceil(specs.arc_intervals * turn / (0.5 * std::numbers::pi) - 0.05));
  if (length > 0) {
    const double sagitta = chord_sagitta(model, specs, volumes, length / turn);
    if (std::isfinite(sagitta)) ci.chord = chord_intervals(length, turn, sagitta);
  }
  return ci;
}

double curvature_spacing(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes, double r,
                         bool two_way) {
  double h = std::numeric_limits<double>::infinity();
  if (!std::isfinite(r) || !(r > 0)) return h;
  if (specs.arc_intervals > 0) h = 0.5 * std::numbers::pi * r / specs.arc_intervals;
  const double sagitta = chord_sagitta(model, specs, volumes, r, two_way);
  if (std::isfinite(sagitta) && sagitta < r) h = std::min(h, 2 * std::acos(1 - sagitta / r) * r);
  return h;
}

double curve_gap(const geom::Model& model, int curve, double* width) {
  constexpr int K = 12;
  auto samples = [&](int c) {
    // evenly in the parameter (arc-length inversion costs 2 ms a point on B-splines; this is a distance estimate)
    std::vector<Vec3> p;
    const auto r = model.curve_parameter_range(c);
    for (int k = 0; k <= K; ++k) p.push_back(model.curve_point(c, r[0] + (r[1] - r[0]) * k / K));
    return p;
  };
  std::vector<Vec3> mine;
  double gap = std::numeric_limits<double>::infinity();
  for (int s : model.curve_surfaces(curve)) {
    const std::vector<std::vector<geom::CurveUse>> loops = model.surface_loops(s);
    if (loops.size() == 2) {
      // a ring between two loops of arcs (an annulus, a shoulder): scheme auto meshes a thin one with the hole
      // scheme, one row of spokes, so its gap is no section to resolve
      bool arcs = true;
      for (const auto& loop : loops)
        for (const auto& cu : loop) {
          const geom::CurveKind k = model.curve_kind(cu.curve);
          arcs = arcs && (k == geom::CurveKind::Circle || k == geom::CurveKind::Ellipse);
        }
      if (arcs) continue;
    }
    for (const auto& loop : loops) {
      bool own = false;
      for (const auto& cu : loop) own = own || cu.curve == curve;
      if (own) continue;
      if (mine.empty()) mine = samples(curve);
      double g = gap;
      for (const auto& cu : loop)
        for (const Vec3& q : samples(cu.curve))
          for (const Vec3& p : mine) g = std::min(g, norm(p - q));
      if (g < gap && width) {
        double perimeter = 0;
        for (const auto& l : loops)
          for (const auto& cu : l) perimeter += model.curve_length(cu.curve);
        *width = perimeter > 0 ? 2 * model.surface_area(s) / perimeter : 0;
      }
      gap = g;
    }
  }
  return gap;
}

CurveTarget curve_target(const geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs, int curve) {
  CurveTarget t;
  t.curve = curve;
  if (int n = curve_intervals(mesh, curve); n > 0) {
    t.target = n;
    t.fixed = true;
    return t;
  }
  const double len = model.curve_length(curve);
  auto from_size = [&](double s) { return std::max(1.0, len / s); };
  if (auto it = specs.curves.find(curve); it != specs.curves.end()) {
    const CurveSpec& cs = it->second;
    if (cs.intervals) {
      t.target = *cs.intervals;
      t.fixed = cs.hard;
      return t;
    }
    if (cs.size) {
      t.target = from_size(*cs.size);
      return t;
    }
  }
  const std::vector<int> surfs = model.curve_surfaces(curve);
  std::vector<int> vols;
  for (int s : surfs)
    for (int v : model.surface_volumes(s))
      if (std::find(vols.begin(), vols.end(), v) == vols.end()) vols.push_back(v);
  // soft counts: surfaces first, then volumes
  for (const auto* table : {&specs.surfaces, &specs.volumes}) {
    const std::vector<int>& owners = table == &specs.surfaces ? surfs : vols;
    int best = 0;
    for (int o : owners)
      if (auto it = table->find(o); it != table->end() && it->second.intervals) best = std::max(best, *it->second.intervals);
    if (best > 0) {
      t.target = best;
      return t;
    }
  }
  // automatic sizes follow curvature (at least specs.arc_intervals per quarter turn) and thin sections (the size is
  // at most the gap to the other loops of the curve's faces when that gap is at least size / thin_section_refine)
  int thin_min = 0, chord_min = 0;
  auto curved = [&](double size) {
    double target = from_size(size);
    if (specs.thin_section_refine > 1) {
      double width = 0;  // the mean width of the face with that gap
      const double gap = curve_gap(model, curve, &width);
      // a gap below size / refine is no section to resolve when the face is that narrow all along (a sliver, a thin
      // ring: composites and the hole scheme); in a face at least twice as wide it is a neck (bolt holes 0.35 from
      // a hub in a flange face 0.93 wide, size 1.54: the hub's 8 intervals left no room for paving rows), and the
      // size goes down to the limit, size / refine (and a gap above 0.8 of the size changes too little to be worth a
      // bound for the matching)
      const double limit = size / specs.thin_section_refine;
      const double h = gap >= limit ? gap : width >= 2 * gap ? limit : 0;
      if (gap < 0.8 * size && h > 0) {
        log::debug("surfmesh", "curve {}: {:.3g} from another loop of its faces, below the size {:.3g}: size {:.3g}",
                   curve, gap, size, h);
        target = std::max(target, len / h);
        thin_min = static_cast<int>(std::lround(len / h));
      } else if (gap < 0.8 * size) {
        log::debug("surfmesh", "curve {}: {:.3g} from another loop of its faces, under 1/{} of the size {:.3g}: left",
                   curve, gap, specs.thin_section_refine, size);
      }
    }
    if (specs.arc_intervals <= 0 && !(specs.volume_tolerance > 0)) return target;
    const CurvatureIntervals ci = curvature_intervals(model, specs, vols, len, curve_turning(model, curve));
    if (ci.chord > std::max(target, static_cast<double>(ci.quarter_turn)))
      log::debug("surfmesh", "curve {}: {} intervals for the chord error (length {:.3g})", curve, ci.chord, len);
    chord_min = ci.chord;
    return std::max(target, static_cast<double>(ci.count()));
  };
  // sizes: mean over the owners that set one (surfaces first, then volumes), else the default
  std::optional<SizeRequest> size = owners_size(model, specs.surfaces, surfs);
  if (!size) size = owners_size(model, specs.volumes, vols);
  const SizeRequest req = size ? *size : fallback_size(model, specs);
  t.target = req.automatic ? curved(req.size) : from_size(req.size);
  t.automatic = req.automatic;
  t.thin_min = thin_min;
  t.chord_min = chord_min;
  return t;
}

std::vector<double> curve_node_lengths(double length, int n, double f, bool from_end) {
  HEXLOOM_PRECONDITION(n >= 1, "curve_node_lengths: need at least one interval");
  std::vector<double> s(n + 1);
  if (!(f > 0) || std::abs(f - 1.0) < 1e-12) {
    for (int i = 0; i <= n; ++i) s[i] = length * i / n;
  } else {
    // h0 (1 + f + ... + f^(n-1)) = length
    double h0 = length * (f - 1.0) / (std::pow(f, n) - 1.0);
    double acc = 0, h = h0;
    s[0] = 0;
    for (int i = 1; i <= n; ++i) {
      acc += h;
      h *= f;
      s[i] = acc;
    }
    s[n] = length;
  }
  if (from_end) {
    std::vector<double> r(n + 1);
    for (int i = 0; i <= n; ++i) r[i] = length - s[n - i];
    s = r;
  }
  s[0] = 0;
  s[n] = length;
  return s;
}

std::vector<double> curve_node_lengths_dual(double length, int n, double f) {
  HEXLOOM_PRECONDITION(n >= 1, "curve_node_lengths_dual: need at least one interval");
  if (!(f > 0)) f = 1.0;
  std::vector<double> d(n);
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += d[i] = std::pow(f, std::min(i, n - 1 - i));
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) s[i + 1] = s[i] + length * d[i] / sum;
  s[n] = length;
  return s;
}

int curve_intervals(const ModelMesh& mesh, int curve) {
  auto it = mesh.curve_nodes.find(curve);
  if (it == mesh.curve_nodes.end() || it->second.empty()) return 0;
  return static_cast<int>(it->second.size()) - 1;
}

void mesh_curve(const geom::Model& model, ModelMesh& mesh, int curve, int n, const CurveSpec& spec) {
  if (int have = curve_intervals(mesh, curve); have > 0) {
    if (have == n) return;
    throw MeshError(fmt::format("curve {} is already meshed with {} intervals, {} requested", curve, have, n));
  }
  if (n < 1) throw MeshError(fmt::format("curve {}: interval count {} must be positive", curve, n));
  auto ends = model.curve_vertices(curve);
  auto vnode = [&](int v) {
    auto it = mesh.vertex_node.find(v);
    if (it != mesh.vertex_node.end()) return it->second;
    NodeId id = mesh.add_node(model.vertex_position(v), GeomRef::vertex(v));
    mesh.vertex_node[v] = id;
    return id;
  };
  NodeId a = vnode(ends[0]), b = vnode(ends[1]);
  const double len = model.curve_length(curve);
  bool from_end = spec.bias_start_vertex && *spec.bias_start_vertex == ends[1] && ends[0] != ends[1];
  auto s = spec.dual_bias ? curve_node_lengths_dual(len, n, spec.bias_factor.value_or(1.0))
                         : curve_node_lengths(len, n, spec.bias_factor.value_or(1.0), from_end);
  std::vector<NodeId> nodes;
  nodes.reserve(n + 1);
  nodes.push_back(a);
  for (int i = 1; i < n; ++i) nodes.push_back(mesh.add_node(model.curve_point_at_length(curve, s[i]), GeomRef::curve(curve)));
  nodes.push_back(b);
  mesh.curve_nodes[curve] = std::move(nodes);
}

}  // namespace hexloom::surfmesh

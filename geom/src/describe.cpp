// geom::Model ids, names, deletion, compress and the `list` descriptions.
#include <algorithm>
#include <cmath>
#include <cctype>
#include <fmt/format.h>
#include <set>
#include <sstream>

#include "hexloom/geom/composite.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string join(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += fmt::format("{}", v[i]);
  }
  return s.empty() ? "-" : s;
}
const char* kind_name(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::Plane: return "plane";
    case SurfaceKind::Cylinder: return "cylinder";
    case SurfaceKind::Cone: return "cone";
    case SurfaceKind::Sphere: return "sphere";
    case SurfaceKind::Torus: return "torus";
    case SurfaceKind::BSpline: return "bspline";
    default: return "other";
  }
}
const char* kind_name(CurveKind k) {
  switch (k) {
    case CurveKind::Line: return "line";
    case CurveKind::Circle: return "circle";
    case CurveKind::Ellipse: return "ellipse";
    case CurveKind::BSpline: return "bspline";
    default: return "other";
  }
}
/// A point for listings: no "-0" and no 1e-17 noise (relative to the model size `scale`).
std::string pt(Vec3 p, double scale) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k]) < 1e-12 * (1 + scale)) p[k] = 0;
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x + 0.0, p.y + 0.0, p.z + 0.0);
}
std::string box(const BBox& b) {
  return fmt::format("bounding box ({:.6g}, {:.6g}, {:.6g}) to ({:.6g}, {:.6g}, {:.6g})", b.lo.x, b.lo.y, b.lo.z,
                     b.hi.x, b.hi.y, b.hi.z);
}
/// Centroid of a surface; a composite's is the area-weighted mean of its members'.
Vec3 surface_centroid(const Model& m, int id) {
  auto mem = composite_members(m, EntityType::Surface, id);
  if (mem.empty()) return shape_centroid(m.impl().face(id));
  Vec3 c;
  double a = 0;
  for (int s : mem) {
    const double w = m.surface_area(s);
    c += shape_centroid(m.impl().face(s)) * w;
    a += w;
  }
  return c / a;
}
}  // namespace

int Model::count(EntityType t) const { return static_cast<int>(ids(t).size()); }

int Model::last_id(EntityType t) const {
  switch (t) {
    case EntityType::Body: return impl_->last_body;
    case EntityType::Volume: return impl_->last_volume;
    default: return impl_->space(t).last;
  }
}

std::array<std::map<int, int>, 5> Model::compress_ids() {
  Impl& m = *impl_;
  m.invalidate();
  m.composites = Composites{};  // composites are views over ids that change here: dropped
  std::map<int, int> vmap, bmap;
  int n = 0;
  for (auto& [id, r] : m.vols) vmap[id] = ++n;
  n = 0;
  for (auto& [id, vs] : m.bodies) bmap[id] = ++n;
  std::map<int, Impl::Vol> vols;
  for (auto& [id, r] : m.vols) vols[vmap[id]] = {r.solid, bmap[r.body]};
  std::map<int, std::vector<int>> bodies;
  for (auto& [id, vs] : m.bodies)
    for (int v : vs) bodies[bmap[id]].push_back(vmap[v]);
  auto remap_last = [](const std::map<int, int>& mp, int last, int count) {
    auto it = mp.find(last);
    return it != mp.end() ? it->second : count;
  };
  m.last_volume = remap_last(vmap, m.last_volume, int(vmap.size()));
  m.last_body = remap_last(bmap, m.last_body, int(bmap.size()));
  m.next_volume = int(vmap.size()) + 1;
  m.next_body = int(bmap.size()) + 1;
  m.vols = std::move(vols);
  m.bodies = std::move(bodies);
  std::map<int, int> id_maps[5];
  id_maps[int(EntityType::Volume)] = vmap;
  id_maps[int(EntityType::Body)] = bmap;
  for (EntityType t : {EntityType::Surface, EntityType::Curve, EntityType::Vertex}) {
    IdSpace& sp = m.space(t);
    std::map<int, int>& mp = id_maps[int(t)];
    int pos = 0, neg = 0;
    for (auto& [id, al] : sp.aliases)
      if (id > 0) mp[id] = ++pos;
    for (auto it = sp.aliases.rbegin(); it != sp.aliases.rend(); ++it)
      if (it->first < 0) mp[it->first] = --neg;
    IdSpace ns;
    for (auto& [id, al] : sp.aliases)
      for (const Alias& a : al) ns.bind(mp[id], a.volume < 0 ? a.volume : vmap[a.volume], a.shape);
    ns.next = pos + 1;
    ns.next_hidden = neg - 1;
    ns.last = remap_last(mp, sp.last, pos);
    sp = std::move(ns);
  }
  for (int t = 0; t < 5; ++t) {
    std::map<int, std::string> nn;
    for (auto& [id, name] : m.names[t])
      if (id_maps[t].count(id)) nn[id_maps[t][id]] = name;
    m.names[t] = std::move(nn);
    std::set<int> nom;
    for (int id : m.no_merge[t])
      if (id_maps[t].count(id)) nom.insert(id_maps[t][id]);
    m.no_merge[t] = std::move(nom);
  }
  std::array<std::map<int, int>, 5> out;
  for (int t = 0; t < 5; ++t)
    for (auto [from, to] : id_maps[t])
      if (from > 0) out[size_t(t)][from] = to;
  return out;
}

void Model::delete_volumes(const std::vector<int>& vols) {
  impl_->check_volumes(vols, "delete");
  impl_->commit(vols, {});
}

void Model::delete_bodies(const std::vector<int>& bs) {
  for (int b : bs)
    if (!impl_->bodies.count(b)) throw GeometryError(fmt::format("delete: body {} does not exist", b));
  impl_->commit(bodies_volumes(bs), {});
}

bool Model::valid_name(const std::string& n) {
  if (n.empty() || !(std::isalpha(static_cast<unsigned char>(n[0])) || n[0] == '_')) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '@')) return false;
  return true;
}

std::string Model::set_name(EntityType t, int id, const std::string& nm) {
  if (!exists(t, id)) no_such(t, id);
  auto& names = impl_->names[int(t)];
  if (nm.empty() || lower(nm) == "default") {
    names.erase(id);
    return "";
  }
  if (!valid_name(nm))
    throw GeometryError(fmt::format("{} {}: '{}' is not a valid name (letter or _ first, then letters, digits, . _ @)",
                                    to_string(t), id, nm));
  std::string given = nm;
  auto taken = [&](const std::string& s) {
    for (auto& [k, v] : names)
      if (k != id && lower(v) == lower(s)) return true;
    return false;
  };
  for (int k = 0; taken(given); ++k) {
    std::string suffix;
    for (int q = k; ; q = q / 26 - 1) {
      suffix.push_back(char('A' + q % 26));
      if (q < 26) break;
    }
    std::reverse(suffix.begin(), suffix.end());
    given = fmt::format("{}@{}", nm, suffix);
  }
  names[id] = given;
  return given;
}

std::string Model::name(EntityType t, int id) const {
  auto& names = impl_->names[int(t)];
  auto it = names.find(id);
  return it == names.end() ? "" : it->second;
}

std::optional<int> Model::find_by_name(EntityType t, const std::string& nm) const {
  for (auto& [k, v] : impl_->names[int(t)])
    if (lower(v) == lower(nm)) return k;
  return std::nullopt;
}

std::string Model::describe(EntityType t, int id) const {
  if (!exists(t, id)) no_such(t, id);
  std::ostringstream os;
  std::string nm = name(t, id);
  os << to_string(t) << " " << id;
  if (!nm.empty()) os << " '" << nm << "'";
  os << "\n";
  if (auto mem = composite_members(*this, t, id); !mem.empty()) os << "  composite of " << to_string(t) << "s " << join(mem) << "\n";
  if (int c = composite_of(*this, t, id)) {
    const Composites& k = impl_->composites;
    const bool in_surface = t == EntityType::Surface || (t == EntityType::Curve && k.inner_curve_of.count(id)) ||
                            (t == EntityType::Vertex && !k.vertex_of_curve.count(id));
    os << "  hidden in composite " << (in_surface ? "surface " : "curve ") << c << "\n";
  }
  switch (t) {
    case EntityType::Body: {
      auto vs = body_volumes(id);
      double vol = 0;
      for (int v : vs) vol += volume_measure(v);
      os << "  volumes: " << join(vs) << "\n";
      os << fmt::format("  volume: {:.10g}\n", vol);
      os << "  " << box(bbox(t, id)) << "\n";
      break;
    }
    case EntityType::Volume:
      os << "  body: " << volume_body(id) << "\n";
      os << fmt::format("  volume: {:.10g}\n", volume_measure(id));
      { double a = 0; for (int s : volume_surfaces(id)) a += surface_area(s); os << fmt::format("  surface area: {:.10g}\n", a); }
      os << "  " << box(bbox(t, id)) << "\n";
      os << "  surfaces: " << join(volume_surfaces(id)) << "\n";
      os << "  curves: " << join(volume_curves(id)) << "\n";
      os << "  vertices: " << join(volume_vertices(id)) << "\n";
      if (auto p = impl_->merge_partners(id); !p.empty()) os << "  merged with volumes: " << join(p) << "\n";
      break;
    case EntityType::Surface: {
      os << "  type: " << kind_name(surface_kind(id)) << (surface_u_periodic(id) || surface_v_periodic(id) ? " (periodic)" : "") << "\n";
      os << fmt::format("  area: {:.10g}\n", surface_area(id));
      { Projection ip = surface_interior_point(id);
        os << "  centroid: " << pt(surface_centroid(*this, id), bbox(t, id).diagonal()) << "  normal: " << pt(surface_normal(id, ip.u, ip.v), 1) << "\n"; }
      os << "  " << box(bbox(t, id)) << "\n";
      auto vs = surface_volumes(id);
      os << "  volumes: " << join(vs) << (vs.size() > 1 ? " (merged)" : "") << "\n";
      os << "  curves: " << join(surface_curves(id)) << "\n";
      if (auto s = surface_seams(id); !s.empty()) os << "  seams (hidden): " << join(s) << "\n";
      if (auto g = surface_singularities(id); !g.empty()) os << "  degenerate points: " << g.size() << "\n";
      os << "  vertices: " << join(surface_vertices(id)) << "\n";
      break;
    }
    case EntityType::Curve: {
      auto v = curve_vertices(id);
      os << "  type: " << kind_name(curve_kind(id)) << (id < 0 ? " (seam, hidden)" : "") << "\n";
      os << fmt::format("  length: {:.10g}\n", curve_length(id));
      os << "  midpoint: " << pt(curve_point_at_length(id, curve_length(id) / 2), bbox(t, id).diagonal()) << "\n";
      os << "  " << box(bbox(t, id)) << "\n";
      os << "  surfaces: " << join(curve_surfaces(id)) << "\n";
      os << "  vertices: " << v[0] << " " << v[1] << "\n";
      break;
    }
    case EntityType::Vertex: {
      Vec3 p = vertex_position(id);
      os << fmt::format("  position: ({:.10g}, {:.10g}, {:.10g})\n", p.x, p.y, p.z);
      os << "  curves: " << join(vertex_curves(id)) << "\n";
      break;
    }
  }
  return os.str();
}

std::vector<int> Model::owner_volumes(EntityType t, int id) const {
  if (!exists(t, id)) no_such(t, id);
  std::set<int> out;
  switch (t) {
    case EntityType::Body: for (int v : body_volumes(id)) out.insert(v); break;
    case EntityType::Volume: out.insert(id); break;
    default:
      if (auto mem = composite_members(*this, t, id); !mem.empty()) return owner_volumes(t, mem.front());
      for (const Alias& a : impl_->space(t).aliases.at(id))
        if (a.volume > 0) out.insert(a.volume);
  }
  return {out.begin(), out.end()};
}

std::string Model::summary(EntityType t, int id) const {
  if (!exists(t, id)) no_such(t, id);
  const double sc = bbox(t, id).diagonal();  // noise scale
  std::string nm = name(t, id);
  std::string head = fmt::format("{} {}{}", to_string(t), id, nm.empty() ? "" : " '" + nm + "'");
  switch (t) {
    case EntityType::Body:
      return fmt::format("{}  volumes {}", head, join(body_volumes(id)));
    case EntityType::Volume:
      return fmt::format("{}  body {}  centroid {}  volume {:.10g}  surfaces {}", head, volume_body(id),
                         pt(shape_centroid(impl_->solid(id)), sc), volume_measure(id), join(volume_surfaces(id)));
    case EntityType::Surface: {
      Projection ip = surface_interior_point(id);
      return fmt::format("{}  {}  centroid {}  normal {}  area {:.10g}  volumes {}", head, kind_name(surface_kind(id)),
                         pt(surface_centroid(*this, id), sc), pt(surface_normal(id, ip.u, ip.v), 1),
                         surface_area(id), join(owner_volumes(t, id)));
    }
    case EntityType::Curve: {
      const double len = curve_length(id);
      auto v = curve_vertices(id);
      return fmt::format("{}  {}  midpoint {}  length {:.10g}  vertices {} {}  volumes {}", head,
                         kind_name(curve_kind(id)), pt(curve_point_at_length(id, len / 2), sc), len, v[0], v[1],
                         join(owner_volumes(t, id)));
    }
    case EntityType::Vertex:
      return fmt::format("{}  position {}  volumes {}", head, pt(vertex_position(id), sc), join(owner_volumes(t, id)));
  }
  return head;
}

std::string Model::describe_model() const {
  std::ostringstream os;
  os << fmt::format("model: {} bodies, {} volumes, {} surfaces, {} curves, {} vertices", count(EntityType::Body),
                    count(EntityType::Volume), count(EntityType::Surface), count(EntityType::Curve),
                    count(EntityType::Vertex));
  if (!impl_->unit.empty()) os << ", unit " << impl_->unit;
  os << "\n";
  if (!impl_->vols.empty()) os << "  " << box(model_bbox()) << "\n";
  for (int b : ids(EntityType::Body)) {
    os << "  body " << b;
    if (auto n = name(EntityType::Body, b); !n.empty()) os << " '" << n << "'";
    os << ":";
    for (int v : body_volumes(b)) {
      os << fmt::format(" volume {}", v);
      if (auto n = name(EntityType::Volume, v); !n.empty()) os << " '" << n << "'";
      os << fmt::format(" ({} surfaces, volume {:.10g})", volume_surfaces(v).size(), volume_measure(v));
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace hexloom::geom

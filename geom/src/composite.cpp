// Virtual topology: composite curves and surfaces (hexloom/geom/composite.hpp, docs/geometry.md 2.10).
#include "hexloom/geom/composite.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "composite_detail.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

namespace {
std::string join_ids(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? " " : "", v[i]);
  return s;
}
/// Start and end vertex of a real curve.
std::array<int, 2> raw_ends(const Model::Impl& m, int c) {
  const TopoDS_Edge& e = m.edge(c);
  return {m.vertices.find(TopExp::FirstVertex(e)), m.vertices.find(TopExp::LastVertex(e))};
}
int use_start(const Model::Impl& m, const CurveUse& u) {
  if (const CompositeCurve* cc = m.ccurve(u.curve)) return u.forward ? cc->ends[0] : cc->ends[1];
  auto e = raw_ends(m, u.curve);
  return u.forward ? e[0] : e[1];
}
}  // namespace

void Composites::reindex() {
  curve_of.clear();
  surface_of.clear();
  inner_curve_of.clear();
  vertex_of_curve.clear();
  vertex_of_surface.clear();
  for (const auto& [id, cc] : curves) {
    for (const CurveUse& u : cc.chain) curve_of[u.curve] = id;
    for (int v : cc.hidden) vertex_of_curve[v] = id;
  }
  for (const auto& [id, cs] : surfaces) {
    for (int s : cs.members) surface_of[s] = id;
    for (int c : cs.hidden_curves) inner_curve_of[c] = id;
    for (int v : cs.hidden_vertices) vertex_of_surface[v] = id;
  }
}

const CompositeCurve* Model::Impl::ccurve(int c) const {
  if (composites.curves.empty()) return nullptr;
  auto it = composites.curves.find(c);
  return it == composites.curves.end() ? nullptr : &it->second;
}
const CompositeSurface* Model::Impl::csurface(int s) const {
  if (composites.surfaces.empty()) return nullptr;
  auto it = composites.surfaces.find(s);
  return it == composites.surfaces.end() ? nullptr : &it->second;
}

std::vector<int> Model::Impl::view(EntityType t, const std::vector<int>& ids) const {
  if (composites.empty()) return ids;
  std::set<int> out;
  const Composites& k = composites;
  for (int id : ids) {
    if (t == EntityType::Curve) {
      if (k.inner_curve_of.count(id)) continue;
      auto it = k.curve_of.find(id);
      out.insert(it == k.curve_of.end() ? id : it->second);
    } else if (t == EntityType::Surface) {
      auto it = k.surface_of.find(id);
      out.insert(it == k.surface_of.end() ? id : it->second);
    } else if (t == EntityType::Vertex) {
      if (k.vertex_of_curve.count(id) || k.vertex_of_surface.count(id)) continue;
      out.insert(id);
    } else {
      out.insert(id);
    }
  }
  return {out.begin(), out.end()};
}

std::vector<std::vector<CurveUse>> Model::Impl::collapse_loops(std::vector<std::vector<CurveUse>> loops) const {
  if (composites.curves.empty()) return loops;
  for (auto& loop : loops) {
    const size_t n = loop.size();
    bool any = false;
    for (const CurveUse& u : loop) any = any || composites.curve_of.count(u.curve);
    if (!any) continue;
    size_t k = 0;
    while (k < n && composites.vertex_of_curve.count(use_start(*this, loop[k]))) ++k;
    if (k == n) continue;
    std::rotate(loop.begin(), loop.begin() + long(k), loop.end());
    std::vector<CurveUse> out;
    for (size_t i = 0; i < n;) {
      const CurveUse& u = loop[i];
      auto it = composites.curve_of.find(u.curve);
      if (it == composites.curve_of.end()) {
        out.push_back(u);
        ++i;
        continue;
      }
      const CompositeCurve& cc = composites.curves.at(it->second);
      const size_t j = size_t(std::find_if(cc.chain.begin(), cc.chain.end(), [&](const CurveUse& c) {
                         return c.curve == u.curve;
                       }) - cc.chain.begin());
      const bool fwd = u.forward == cc.chain[j].forward;
      // the whole chain must follow, in order (a member face inside a composite surface may hold only part of it)
      const size_t m = cc.chain.size();
      bool whole = (fwd ? j == 0 : j + 1 == m) && i + m <= n;
      for (size_t k = 0; whole && k < m; ++k) {
        const CurveUse& want = fwd ? cc.chain[k] : cc.chain[m - 1 - k];
        whole = loop[i + k].curve == want.curve && (loop[i + k].forward == want.forward) == fwd;
      }
      if (!whole) {
        out.push_back(u);
        ++i;
        continue;
      }
      out.push_back({it->second, fwd});
      i += m;
    }
    loop = std::move(out);
  }
  return loops;
}

void Model::Impl::prune_composites() {
  if (composites.empty()) return;
  auto real_curve = [&](int c) { return curves.has(c); };
  for (auto it = composites.curves.begin(); it != composites.curves.end();) {
    bool ok = true;
    for (const CurveUse& u : it->second.chain) ok = ok && real_curve(u.curve);
    for (int v : it->second.hidden) ok = ok && vertices.has(v);
    if (ok) {  // the chain still joins at the hidden vertices with the same lengths
      const CompositeCurve& cc = it->second;
      for (size_t i = 0; ok && i < cc.chain.size(); ++i) {
        BRepAdaptor_Curve ac(edge(cc.chain[i].curve));
        ok = std::abs(arc_length(ac, ac.FirstParameter(), ac.LastParameter()) - cc.len[i]) <= 1e-9 * (1 + cc.length);
        if (ok && i > 0) {
          auto a = raw_ends(*this, cc.chain[i - 1].curve), b = raw_ends(*this, cc.chain[i].curve);
          ok = (cc.chain[i - 1].forward ? a[1] : a[0]) == (cc.chain[i].forward ? b[0] : b[1]);
        }
      }
    }
    it = ok ? std::next(it) : composites.curves.erase(it);
  }
  for (auto it = composites.surfaces.begin(); it != composites.surfaces.end();) {
    bool ok = true;
    for (int s : it->second.members) ok = ok && surfaces.has(s);
    for (int c : it->second.hidden_curves) ok = ok && curves.has(c);
    for (const auto& loop : it->second.loops)
      for (const CurveUse& u : loop) ok = ok && curves.has(u.curve);
    it = ok ? std::next(it) : composites.surfaces.erase(it);
  }
  composites.reindex();
}

// ---- composite curve evaluation -------------------------------------------------------------------------------

namespace detail {

CompositePoint cc_locate(const Model::Impl& m, const CompositeCurve& cc, double s) {
  s = std::clamp(s, 0.0, cc.length);
  size_t i = 0;
  while (i + 1 < cc.chain.size() && s > cc.start[i] + cc.len[i]) ++i;
  const double local = std::clamp(s - cc.start[i], 0.0, cc.len[i]);
  const double from_start = cc.chain[i].forward ? local : cc.len[i] - local;
  BRepAdaptor_Curve ac(m.edge(cc.chain[i].curve));
  double t = ac.FirstParameter();
  if (from_start >= cc.len[i]) t = ac.LastParameter();
  else if (from_start > 0) t = arc_parameter(ac, from_start, ac.FirstParameter());
  CompositePoint out;
  out.member = cc.chain[i].curve;
  out.index = i;
  out.t = t;
  gp_Pnt p;
  gp_Vec d;
  ac.D1(t, p, d);
  out.point = to_vec(p);
  out.tangent = normalized(to_vec(d)) * (cc.chain[i].forward ? 1.0 : -1.0);
  return out;
}

Projection cc_project(const Model& model, const CompositeCurve& cc, const Vec3& p) {
  Projection best;
  best.distance = 1e300;
  for (size_t i = 0; i < cc.chain.size(); ++i) {
    Projection pr = model.project_to_curve(cc.chain[i].curve, p);
    if (pr.distance >= best.distance) continue;
    const double from_start = model.curve_length_between(cc.chain[i].curve, model.curve_parameter_range(cc.chain[i].curve)[0], pr.u);
    best = pr;
    best.u = cc.start[i] + (cc.chain[i].forward ? from_start : cc.len[i] - from_start);
  }
  return best;
}

}  // namespace detail

// ---- creation --------------------------------------------------------------------------------------------------

int composite_curves(Model& model, const std::vector<int>& in) {
  Model::Impl& m = model.impl();
  const std::string cmd = "composite create curve " + join_ids(in);
  std::vector<int> ids = in;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() < 2) throw GeometryError(fmt::format("{}: give at least two curves", cmd));
  for (int c : ids) {
    if (m.ccurve(c)) throw GeometryError(fmt::format("{}: curve {} is already a composite curve", cmd, c));
    if (!m.curves.has(c)) throw GeometryError(fmt::format("{}: curve {} does not exist", cmd, c));
    if (c < 0) throw GeometryError(fmt::format("{}: curve {} is a seam (hidden)", cmd, c));
    if (auto it = m.composites.curve_of.find(c); it != m.composites.curve_of.end())
      throw GeometryError(fmt::format("{}: curve {} is already in composite curve {}", cmd, c, it->second));
    if (auto it = m.composites.inner_curve_of.find(c); it != m.composites.inner_curve_of.end())
      throw GeometryError(fmt::format("{}: curve {} is inside composite surface {}", cmd, c, it->second));
    auto e = raw_ends(m, c);
    if (e[0] == e[1]) throw GeometryError(fmt::format("{}: curve {} is closed", cmd, c));
  }
  // the chain: every vertex in at most two of the curves, one connected path
  std::map<int, std::vector<int>> at;  // vertex -> curves of the set
  for (int c : ids)
    for (int v : raw_ends(m, c)) at[v].push_back(c);
  for (auto& [v, cs] : at)
    if (cs.size() > 2)
      throw GeometryError(fmt::format("{}: curves {} meet at vertex {}: not one chain", cmd, join_ids(cs), v));
  int first_vertex = 0;
  for (auto& [v, cs] : at)
    if (cs.size() == 1) { first_vertex = v; break; }
  const bool closed = first_vertex == 0;
  if (closed) first_vertex = raw_ends(m, ids.front())[0];
  CompositeCurve cc;
  std::set<int> used;
  int v = first_vertex;
  while (used.size() < ids.size()) {
    int next = 0;
    for (int c : at[v])
      if (!used.count(c)) { next = c; break; }
    if (next == 0) break;
    auto e = raw_ends(m, next);
    const bool fwd = e[0] == v;
    cc.chain.push_back({next, fwd});
    used.insert(next);
    v = fwd ? e[1] : e[0];
  }
  if (used.size() != ids.size()) {
    std::vector<int> rest;
    for (int c : ids)
      if (!used.count(c)) rest.push_back(c);
    throw GeometryError(fmt::format("{}: curves {} are not connected to curve {} through vertices: not one chain", cmd,
                                    join_ids(rest), cc.chain.front().curve));
  }
  // the composite runs like its lowest member
  auto lowest = std::min_element(cc.chain.begin(), cc.chain.end(), [](auto& a, auto& b) { return a.curve < b.curve; });
  if (!lowest->forward) {
    std::reverse(cc.chain.begin(), cc.chain.end());
    for (CurveUse& u : cc.chain) u.forward = !u.forward;
  }
  // the joining vertices: used by the two curves only, which bound the same surfaces
  for (size_t i = 0; i + (closed ? 0 : 1) < cc.chain.size(); ++i) {
    const CurveUse& a = cc.chain[i];
    const CurveUse& b = cc.chain[(i + 1) % cc.chain.size()];
    const int jv = a.forward ? raw_ends(m, a.curve)[1] : raw_ends(m, a.curve)[0];
    if (closed && i + 1 == cc.chain.size()) {
      cc.ends = {jv, jv};  // a closed chain keeps its first vertex
      break;
    }
    std::vector<int> vc = model.vertex_curves(jv);
    std::vector<int> pair = {std::min(a.curve, b.curve), std::max(a.curve, b.curve)};
    if (vc != pair)
      throw GeometryError(fmt::format("{}: vertex {} between curves {} and {} is also used by curves {}", cmd, jv,
                                      a.curve, b.curve, [&] {
                                        std::vector<int> o;
                                        for (int c : vc)
                                          if (c != a.curve && c != b.curve) o.push_back(c);
                                        return join_ids(o);
                                      }()));
    if (model.curve_surfaces(a.curve) != model.curve_surfaces(b.curve))
      throw GeometryError(fmt::format("{}: curves {} and {} bound different surfaces ({} and {})", cmd, a.curve,
                                      b.curve, join_ids(model.curve_surfaces(a.curve)),
                                      join_ids(model.curve_surfaces(b.curve))));
    cc.hidden.push_back(jv);
  }
  if (!closed) {
    auto e0 = raw_ends(m, cc.chain.front().curve), e1 = raw_ends(m, cc.chain.back().curve);
    cc.ends = {cc.chain.front().forward ? e0[0] : e0[1], cc.chain.back().forward ? e1[1] : e1[0]};
  }
  double acc = 0;
  for (const CurveUse& u : cc.chain) {
    const double l = model.curve_length(u.curve);
    cc.start.push_back(acc);
    cc.len.push_back(l);
    acc += l;
  }
  cc.length = acc;
  m.invalidate_composites();
  const int id = m.curves.fresh(false);
  m.composites.curves[id] = std::move(cc);
  m.composites.reindex();
  return id;
}

int composite_surfaces(Model& model, const std::vector<int>& in) {
  Model::Impl& m = model.impl();
  const std::string cmd = "composite create surface " + join_ids(in);
  std::vector<int> ids = in;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() < 2) throw GeometryError(fmt::format("{}: give at least two surfaces", cmd));
  for (int s : ids) {
    if (m.csurface(s)) throw GeometryError(fmt::format("{}: surface {} is already a composite surface", cmd, s));
    if (!m.surfaces.has(s)) throw GeometryError(fmt::format("{}: surface {} does not exist", cmd, s));
    if (auto it = m.composites.surface_of.find(s); it != m.composites.surface_of.end())
      throw GeometryError(fmt::format("{}: surface {} is already in composite surface {}", cmd, s, it->second));
    if (!model.surface_seams(s).empty() || !model.surface_singularities(s).empty())
      throw GeometryError(fmt::format("{}: surface {} is periodic or has a degenerate edge (seam, apex or pole); "
                                      "composites of such faces are not supported",
                                      cmd, s));
  }
  const std::vector<int> vols = model.surface_volumes(ids.front());
  for (int s : ids)
    if (model.surface_volumes(s) != vols)
      throw GeometryError(fmt::format("{}: surfaces {} and {} bound different volumes ({} and {})", cmd, ids.front(), s,
                                      join_ids(vols), join_ids(model.surface_volumes(s))));
  // raw loops of the members; curves used by two members are inside the patch
  std::map<int, std::vector<std::pair<int, bool>>> uses;  // curve -> (member, forward)
  std::vector<std::vector<CurveUse>> raw;
  for (int s : ids)
    for (const auto& loop : raw_surface_loops(m, s))
      for (const CurveUse& u : loop) uses[u.curve].push_back({s, u.forward});
  CompositeSurface cs;
  cs.members = ids;
  std::vector<CurveUse> boundary;
  for (int s : ids)
    for (const auto& loop : raw_surface_loops(m, s))
      for (const CurveUse& u : loop) {
        const auto& us = uses[u.curve];
        if (us.size() == 1) {
          boundary.push_back(u);
          continue;
        }
        if (us.size() > 2 || us[0].first == us[1].first)
          throw GeometryError(fmt::format("{}: curve {} is used {} times by the surfaces", cmd, u.curve, us.size()));
        if (us[0].second == us[1].second)
          throw GeometryError(fmt::format("{}: surfaces {} and {} are oriented oppositely along curve {}", cmd,
                                          us[0].first, us[1].first, u.curve));
        if (m.composites.curve_of.count(u.curve))
          throw GeometryError(fmt::format("{}: curve {} between surfaces {} and {} is in composite curve {}; delete "
                                          "that composite first",
                                          cmd, u.curve, us[0].first, us[1].first, m.composites.curve_of.at(u.curve)));
        if (s == us[0].first) cs.hidden_curves.push_back(u.curve);
      }
  // connected through inner curves
  {
    std::set<int> reached = {ids.front()};
    for (bool grew = true; grew;) {
      grew = false;
      for (int c : cs.hidden_curves) {
        const auto& us = uses[c];
        if (reached.count(us[0].first) != reached.count(us[1].first)) {
          reached.insert(us[0].first);
          reached.insert(us[1].first);
          grew = true;
        }
      }
    }
    if (reached.size() != ids.size()) {
      std::vector<int> rest;
      for (int s : ids)
        if (!reached.count(s)) rest.push_back(s);
      throw GeometryError(fmt::format("{}: surfaces {} share no curve with surface {}: not one connected patch", cmd,
                                      join_ids(rest), ids.front()));
    }
  }
  // the boundary loops, chained at vertices
  std::map<int, std::vector<size_t>> from;
  for (size_t i = 0; i < boundary.size(); ++i) {
    auto e = raw_ends(m, boundary[i].curve);
    from[boundary[i].forward ? e[0] : e[1]].push_back(i);
  }
  for (auto& [v, is] : from)
    if (is.size() > 1)
      throw GeometryError(fmt::format("{}: the surfaces touch at vertex {} only (the patch boundary passes it twice)",
                                      cmd, v));
  std::vector<bool> done(boundary.size(), false);
  for (size_t i0 = 0; i0 < boundary.size(); ++i0) {
    if (done[i0]) continue;
    std::vector<CurveUse> loop;
    size_t i = i0;
    while (!done[i]) {
      done[i] = true;
      loop.push_back(boundary[i]);
      auto e = raw_ends(m, boundary[i].curve);
      const int end = boundary[i].forward ? e[1] : e[0];
      auto it = from.find(end);
      if (it == from.end()) throw GeometryError(fmt::format("{}: the patch boundary is open at vertex {}", cmd, end));
      i = it->second.front();
    }
    cs.loops.push_back(std::move(loop));
  }
  // hidden vertices: on inner curves, not on the boundary
  std::set<int> on_boundary;
  for (const CurveUse& u : boundary)
    for (int v : raw_ends(m, u.curve)) on_boundary.insert(v);
  for (int c : cs.hidden_curves)
    for (int v : raw_ends(m, c))
      if (!on_boundary.count(v) &&
          std::find(cs.hidden_vertices.begin(), cs.hidden_vertices.end(), v) == cs.hidden_vertices.end())
        cs.hidden_vertices.push_back(v);
  // mean normal, planarity, fold check
  Vec3 mean;
  std::vector<std::pair<int, Vec3>> normals;
  double total_area = 0;
  for (int s : ids) total_area += model.surface_area(s);
  for (int s : ids) {
    const TopoDS_Face& f = m.face(s);
    const double a = model.surface_area(s);
    for (const auto& uv : face_interior_uvs(f, 16)) {
      const Vec3 n = model.surface_normal(s, uv[0], uv[1]);
      normals.push_back({s, n});
      mean += n * (a / 16.0);
    }
  }
  if (norm(mean) < 1e-12) throw GeometryError(fmt::format("{}: the surfaces have no common direction", cmd));
  cs.normal = normalized(mean);
  // a member may stand edge-on to the mean plane (the step face of two bricks united with a small offset) when it
  // is small: below 2 % of the patch's area its shadow in the plane is a thin strip the lift crosses
  for (const auto& [s, n] : normals)
    if (dot(n, cs.normal) < std::cos(80.0 * M_PI / 180.0) && model.surface_area(s) > 0.02 * total_area)
      throw GeometryError(fmt::format("{}: surface {} turns {:.0f} degrees away from the patch's mean normal: the "
                                      "patch cannot be meshed as one face (it folds when projected to a plane)",
                                      cmd, s, std::acos(std::clamp(dot(n, cs.normal), -1.0, 1.0)) * 180 / M_PI));
  cs.planar = true;
  {
    const Vec3 p0 = model.surface_interior_point(ids.front()).point;
    const double scale = 1e-7 * (1 + model.bbox(EntityType::Surface, ids.front()).diagonal());
    for (int s : ids) {
      if (model.surface_kind(s) != SurfaceKind::Plane) cs.planar = false;
      const Vec3 p = model.surface_interior_point(s).point;
      if (std::abs(dot(p - p0, cs.normal)) > scale) cs.planar = false;
    }
    for (const auto& [s, n] : normals)
      if (dot(n, cs.normal) < 1 - 1e-9) cs.planar = false;
  }
  // outer loop first: the largest signed area about the mean normal
  if (cs.loops.size() > 1) {
    const Vec3 t = std::abs(cs.normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalized(cross(t, cs.normal)), e2 = cross(cs.normal, e1);
    std::vector<double> area;
    for (const auto& loop : cs.loops) {
      std::vector<Vec3> pts;
      for (const CurveUse& u : loop) {
        const double l = model.curve_length(u.curve);
        for (int k = 0; k < 8; ++k) pts.push_back(model.curve_point_at_length(u.curve, u.forward ? l * k / 8 : l * (8 - k) / 8));
      }
      double a = 0;
      for (size_t k = 0; k < pts.size(); ++k) {
        const Vec3& p = pts[k];
        const Vec3& q = pts[(k + 1) % pts.size()];
        a += dot(p, e1) * dot(q, e2) - dot(q, e1) * dot(p, e2);
      }
      area.push_back(a);
    }
    const size_t o = size_t(std::max_element(area.begin(), area.end()) - area.begin());
    std::swap(cs.loops[0], cs.loops[o]);
  }
  m.invalidate_composites();
  const int id = m.surfaces.fresh(false);
  m.composites.surfaces[id] = std::move(cs);
  m.composites.reindex();
  return id;
}

void delete_composite(Model& model, EntityType type, int id) {
  Model::Impl& m = model.impl();
  if (type == EntityType::Curve && m.ccurve(id)) {
    m.composites.curves.erase(id);
  } else if (type == EntityType::Surface && m.csurface(id)) {
    m.composites.surfaces.erase(id);
  } else {
    throw GeometryError(fmt::format("composite delete: {} {} is not a composite", to_string(type), id));
  }
  m.invalidate_composites();
  m.composites.reindex();
}

bool is_composite(const Model& model, EntityType type, int id) {
  const Model::Impl& m = model.impl();
  return type == EntityType::Curve ? m.ccurve(id) != nullptr : type == EntityType::Surface && m.csurface(id) != nullptr;
}

std::vector<int> composite_members(const Model& model, EntityType type, int id) {
  const Model::Impl& m = model.impl();
  std::vector<int> out;
  if (type == EntityType::Curve) {
    if (const CompositeCurve* cc = m.ccurve(id))
      for (const CurveUse& u : cc->chain) out.push_back(u.curve);
  } else if (type == EntityType::Surface) {
    if (const CompositeSurface* cs = m.csurface(id)) out = cs->members;
  }
  return out;
}

int composite_of(const Model& model, EntityType type, int id) {
  const Composites& k = model.impl().composites;
  auto find = [](const std::map<int, int>& mp, int x) {
    auto it = mp.find(x);
    return it == mp.end() ? 0 : it->second;
  };
  switch (type) {
    case EntityType::Curve: {
      if (int c = find(k.curve_of, id)) return c;
      return find(k.inner_curve_of, id);
    }
    case EntityType::Surface: return find(k.surface_of, id);
    case EntityType::Vertex: {
      if (int c = find(k.vertex_of_curve, id)) return c;
      return find(k.vertex_of_surface, id);
    }
    default: return 0;
  }
}

int composite_member_at(const Model& model, EntityType type, int composite, const Vec3& p) {
  int best = 0;
  double d = 1e300;
  for (int mbr : composite_members(model, type, composite)) {
    const double x = type == EntityType::Curve ? model.project_to_curve(mbr, p).distance
                                               : model.project_to_surface(mbr, p).distance;
    if (x < d) d = x, best = mbr;
  }
  return best;
}

std::vector<int> composite_ids(const Model& model, EntityType type) {
  std::vector<int> out;
  const Composites& k = model.impl().composites;
  if (type == EntityType::Curve)
    for (auto& [id, c] : k.curves) out.push_back(id);
  if (type == EntityType::Surface)
    for (auto& [id, c] : k.surfaces) out.push_back(id);
  return out;
}

Vec3 composite_normal(const Model& model, int s) {
  const CompositeSurface* cs = model.impl().csurface(s);
  if (!cs) throw GeometryError(fmt::format("surface {} is not a composite surface", s));
  return cs->normal;
}
bool composite_planar(const Model& model, int s) {
  const CompositeSurface* cs = model.impl().csurface(s);
  return cs && cs->planar;
}
Vec3 composite_normal_at(const Model& model, int s, const Vec3& p) {
  const CompositeSurface* cs = model.impl().csurface(s);
  if (!cs) throw GeometryError(fmt::format("surface {} is not a composite surface", s));
  // the closest member as project_to_surface finds it (boxes, untrimmed feet first): a trimmed search on every member
  // not holding p made this most of the quality measure of composite faces (component8's composite surface 27 of 7
  // members at factor 2: 1.5-2.2 s of its 2 s)
  int best = cs->members.front();
  const Projection bp = closest_member(model, *cs, p, &best);
  return model.surface_normal(best, bp.u, bp.v);
}

}  // namespace hexloom::geom

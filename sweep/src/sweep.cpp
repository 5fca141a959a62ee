/// @file sweep.cpp
/// One-to-one translational sweep (see sweep.hpp).
#include "hexloom/sweep/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "hexloom/core/error.hpp"

namespace hexloom::sweep {

namespace {

using geom::EntityType;

double model_tol(const geom::Model& model, int volume) {
  return 1e-6 * std::max(model.bbox(EntityType::Volume, volume).diagonal(), 1e-12);
}

Vec3 centre(const BBox& b) { return (b.lo + b.hi) * 0.5; }

/// Rotation of p about the axis (point c, unit direction u) by angle a (Rodrigues).
Vec3 rotate(const Vec3& p, const Vec3& c, const Vec3& u, double a) {
  const Vec3 v = p - c;
  return c + v * std::cos(a) + cross(u, v) * std::sin(a) + u * (dot(u, v) * (1 - std::cos(a)));
}

/// The motion `p` maps surface p.source onto p.target: vertices, curves and a linking curve per vertex.
std::optional<SweepPlan> check_motion(const geom::Model& model, int volume, SweepPlan p, std::string& why) {
  const double tol = model_tol(model, volume);
  const int s = p.source, t = p.target;
  auto vs = model.surface_vertices(s), vt = model.surface_vertices(t);
  if (vs.size() != vt.size()) {
    why = fmt::format("surfaces {} and {} have {} and {} vertices", s, t, vs.size(), vt.size());
    return std::nullopt;
  }
  std::vector<int> faces = model.volume_surfaces(volume);
  for (int v : vs) {
    const Vec3 q = sweep_position(p, model.vertex_position(v), 1.0);
    int w = 0;
    for (int c : vt)
      if (distance(model.vertex_position(c), q) < 100 * tol) w = c;
    if (!w) {
      why = fmt::format("vertex {} of surface {} moved by the {} is not a vertex of surface {}", v, s,
                        p.rotation ? "rotation" : "translation", t);
      return std::nullopt;
    }
    // the straight curve from v to w (a seam of a periodic side surface counts)
    std::vector<int> cand = model.vertex_curves(v);
    for (int f : faces)
      for (int c : model.surface_seams(f)) cand.push_back(c);
    int link = 0;
    for (int c : cand) {
      auto cv = model.curve_vertices(c);
      if (!((cv[0] == v && cv[1] == w) || (cv[0] == w && cv[1] == v))) continue;
      // the path of v: a straight segment, or an arc of radius = distance of v from the axis
      const double r = p.rotation ? norm(cross(model.vertex_position(v) - p.axis_point, p.axis_dir)) : 0;
      const double path = p.rotation ? r * std::abs(p.angle) : norm(p.delta);
      if (std::abs(model.curve_length(c) - path) > 100 * tol) continue;
      if (model.project_to_curve(c, sweep_position(p, model.vertex_position(v), 0.5)).distance > 100 * tol) continue;
      link = c;
    }
    if (!link) {
      why = fmt::format("no {} curve joins vertex {} of surface {} to vertex {} of surface {}",
                        p.rotation ? "circular" : "straight", v, s, w, t);
      return std::nullopt;
    }
    p.linking_curves.push_back(link);
    p.target_vertex[v] = w;
  }
  for (int c : model.surface_curves(s)) {
    if (model.curve_is_seam(c)) continue;
    const Vec3 m = sweep_position(p, model.curve_point_at_length(c, 0.5 * model.curve_length(c)), 1.0);
    for (int tc : model.surface_curves(t))
      if (model.project_to_curve(tc, m).distance < 100 * tol) p.target_curve[c] = tc;
    if (!p.target_curve.count(c)) {
      why = fmt::format("curve {} of surface {} moved by the {} is not a curve of surface {}", c, s,
                        p.rotation ? "rotation" : "translation", t);
      return std::nullopt;
    }
  }
  // every other surface links the source to the target (two parallel side faces of a plate with a hole are
  // congruent and related by a translation, but the hole does not join them)
  const std::vector<int> sc = model.surface_curves(s), tc = model.surface_curves(t);
  for (int f : model.volume_surfaces(volume)) {
    if (f == s || f == t) continue;
    bool to_s = false, to_t = false;
    for (int c : model.surface_curves(f)) {
      to_s = to_s || std::binary_search(sc.begin(), sc.end(), c);
      to_t = to_t || std::binary_search(tc.begin(), tc.end(), c);
    }
    if (!to_s || !to_t) {
      why = fmt::format("surface {} does not join surface {} to surface {}", f, s, t);
      return std::nullopt;
    }
  }
  return p;
}

std::optional<SweepPlan> try_pair(const geom::Model& model, int volume, int s, int t, std::string& why) {
  const double tol = model_tol(model, volume);
  auto ps = model.surface_plane(s), pt = model.surface_plane(t);
  if (!ps || !pt) {
    why = fmt::format("surface {} is not planar", !ps ? s : t);
    return std::nullopt;
  }
  const double as = model.surface_area(s), at = model.surface_area(t);
  if (std::abs(as - at) > 1e-6 * std::max(as, at)) {
    why = fmt::format("surfaces {} and {} differ in area ({:.6g}, {:.6g})", s, t, as, at);
    return std::nullopt;
  }
  std::vector<SweepPlan> motions;
  {
    SweepPlan p;
    p.volume = volume;
    p.source = s;
    p.target = t;
    const Vec3 ns = normalized(ps->normal), nt = normalized(pt->normal);
    if (std::abs(std::abs(dot(ns, nt)) - 1.0) <= 1e-9) {
      p.delta = centre(model.bbox(EntityType::Surface, t)) - centre(model.bbox(EntityType::Surface, s));
      p.path_length = norm(p.delta);
      if (norm(p.delta) < 100 * tol) {
        why = fmt::format("surfaces {} and {} coincide", s, t);
        return std::nullopt;
      }
      motions.push_back(p);
    } else {
      // rotation about the line where the two planes meet, by the angle between them (or that minus pi)
      p.rotation = true;
      const Vec3 u = normalized(cross(ns, nt));
      const double d1 = dot(ns, ps->point), d2 = dot(nt, pt->point), c = dot(ns, nt);
      p.axis_point = (ns * (d1 - d2 * c) + nt * (d2 - d1 * c)) / (1 - c * c);
      p.axis_dir = u;
      const double theta = std::atan2(dot(cross(ns, nt), u), c);
      const Vec3 mid = centre(model.bbox(EntityType::Surface, s));
      const double r = norm(cross(mid - p.axis_point, u));
      for (double a : {theta, theta - M_PI, theta + M_PI, -theta}) {
        p.angle = a;
        p.path_length = r * std::abs(a);
        motions.push_back(p);
      }
    }
  }
  std::string first_why;
  for (SweepPlan& p : motions) {
    why.clear();
    if (auto ok = check_motion(model, volume, p, why)) return ok;
    if (first_why.empty()) first_why = why;
  }
  why = first_why;
  return std::nullopt;
}

}  // namespace

Vec3 sweep_position(const SweepPlan& plan, const Vec3& p, double t) {
  return plan.rotation ? rotate(p, plan.axis_point, plan.axis_dir, plan.angle * t) : p + plan.delta * t;
}

std::optional<SweepPlan> plan_sweep(const geom::Model& model, int volume, int source, int target, std::string* why) {
  std::string reason = "no pair of planar, congruent surfaces related by a translation or a rotation";
  std::vector<int> faces = model.volume_surfaces(volume);
  std::vector<int> ss = source ? std::vector<int>{source} : faces, ts = target ? std::vector<int>{target} : faces;
  for (int s : ss)
    for (int t : ts) {
      if (s == t || (!source && !target && t < s)) continue;
      std::string r;
      if (auto p = try_pair(model, volume, s, t, r)) return p;
      // keep the reason of the pair that got furthest (planar and parallel, then failed)
      const bool shallow = r.find("not planar") != std::string::npos;
      if (source || target || !shallow) reason = r;
    }
  if (why) *why = reason;
  return std::nullopt;
}

SweptVolume sweep_volume(const geom::Model& model, ModelMesh& mesh, const SweepPlan& plan, int layers) {
  const int vol = plan.volume;
  if (layers < 1) throw MeshError(fmt::format("sweep: volume {}: {} layers", vol, layers));
  auto sit = mesh.surface_quads.find(plan.source);
  if (sit == mesh.surface_quads.end())
    throw MeshError(fmt::format("sweep: volume {}: source surface {} is not meshed", vol, plan.source));
  const double tol = model_tol(model, vol);
  std::vector<int> faces = model.volume_surfaces(vol);
  // surfaces a neighbour has meshed already (merged): the sweep must reproduce their mesh exactly
  std::set<int> premeshed;
  for (int f : faces)
    if (f != plan.source && mesh.surface_quads.count(f)) premeshed.insert(f);
  // source entities -> target entities
  const std::map<int, int>& vmap = plan.target_vertex;
  const std::map<int, int>& cmap = plan.target_curve;
  std::map<int, int> link_of_vertex, linksurf;
  {
    auto vs = model.surface_vertices(plan.source);
    for (std::size_t i = 0; i < vs.size(); ++i) link_of_vertex[vs[i]] = plan.linking_curves.at(i);
    for (const auto& [c, tc] : cmap) {
      for (int f : model.curve_surfaces(c))
        if (f != plan.source && std::find(faces.begin(), faces.end(), f) != faces.end()) linksurf[c] = f;
      if (!linksurf.count(c))
        throw MeshError(fmt::format("sweep: volume {}: curve {} of the source has no linking surface", vol, c));
    }
  }
  // source quads, outward of the volume
  std::vector<Quad> src = sit->second;
  if (model.surface_sense(plan.source, vol) < 0)
    for (Quad& q : src) std::swap(q[1], q[3]);
  // columns of nodes: layer 0 is the source node; new nodes are planned first, written after validation
  struct NewNode {
    Vec3 p;
    GeomRef owner;  // dim 3: volume interior
  };
  std::vector<NewNode> planned;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> col;  // source node -> planned index per layer
  auto column = [&](NodeId v) -> const std::vector<std::uint32_t>& {
    auto [it, fresh] = col.try_emplace(v.v);
    if (!fresh) return it->second;
    const GeomRef o = mesh.node_owner(v);
    const Vec3 p0 = mesh.position(v);
    it->second.push_back(0xffffffffu);  // layer 0 = the source node itself
    for (int k = 1; k <= layers; ++k) {
      GeomRef owner;
      const bool top = k == layers;
      if (o.dim == 0) owner = top ? GeomRef::vertex(vmap.at(o.id)) : GeomRef::curve(link_of_vertex.at(o.id));
      else if (o.dim == 1) owner = top ? GeomRef::curve(cmap.at(o.id)) : GeomRef::surface(linksurf.at(o.id));
      else owner = top ? GeomRef::surface(plan.target) : GeomRef::volume(vol);
      it->second.push_back(static_cast<std::uint32_t>(planned.size()));
      planned.push_back({sweep_position(plan, p0, static_cast<double>(k) / layers), owner});
    }
    return it->second;
  };
  for (const Quad& q : src)
    for (NodeId v : q) {
      const GeomRef o = mesh.node_owner(v);
      if ((o.dim == 0 && !vmap.count(o.id)) || (o.dim == 1 && !cmap.count(o.id)) ||
          (o.dim == 2 && o.id != plan.source) || o.dim < 0 || o.dim > 2)
        throw MeshError(fmt::format("sweep: volume {}: node {} of the source mesh is not on surface {}", vol, v.v,
                                    plan.source));
      column(v);
    }
  // every swept boundary node must lie on its entity: otherwise this is not a straight extrusion
  for (const NewNode& n : planned) {
    double d = 0;
    if (n.owner.dim == 0) d = distance(model.vertex_position(n.owner.id), n.p);
    else if (n.owner.dim == 1) d = model.project_to_curve(n.owner.id, n.p).distance;
    else if (n.owner.dim == 2) d = model.project_to_surface(n.owner.id, n.p).distance;
    if (d > 1e3 * tol)
      throw MeshError(fmt::format("sweep: volume {}: a swept node is {:.3g} off {} {} (the volume is not the {} of "
                                  "surface {})",
                                  vol, d, n.owner.dim == 2 ? "surface" : n.owner.dim == 1 ? "curve" : "vertex",
                                  n.owner.id, plan.rotation ? "revolution" : "straight extrusion", plan.source));
  }
  // ids: an existing node of an already meshed entity at the same place, else a new one (written below, after
  // every check); kNew marks the new boundary nodes until then
  constexpr std::uint32_t kNew = 0x40000000u;
  SweptVolume out;
  out.layers = layers;
  std::vector<std::uint32_t> id_of(planned.size());
  std::map<std::pair<int, int>, std::vector<NodeId>> existing;  // (dim, id) -> nodes of its mesh
  std::vector<std::size_t> fresh;                                // planned indices of the new boundary nodes
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const GeomRef o = planned[i].owner;
    if (o.dim == 3) {
      id_of[i] = SweptVolume::kInterior + static_cast<std::uint32_t>(out.interior.size());
      out.interior.push_back(planned[i].p);
      continue;
    }
    auto [it, added] = existing.try_emplace({o.dim, o.id});
    if (added) it->second = mesh.nodes_of(o);
    if (it->second.empty()) {
      id_of[i] = kNew + static_cast<std::uint32_t>(fresh.size());
      fresh.push_back(i);
      continue;
    }
    std::uint32_t hit = 0xffffffffu;
    for (NodeId n : it->second)
      if (distance(mesh.position(n), planned[i].p) < 100 * tol) hit = n.v;
    if (hit == 0xffffffffu)
      throw MeshError(fmt::format("sweep: volume {}: {} {} is already meshed, and not as this sweep would mesh it", vol,
                                  o.dim == 2 ? "surface" : o.dim == 1 ? "curve" : "vertex", o.id));
    id_of[i] = hit;
  }
  auto node = [&](NodeId v, int k) { return k == 0 ? v.v : id_of[col.at(v.v)[static_cast<std::size_t>(k)]]; };
  // boundary edges of the source mesh (used by one source quad)
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;
  for (const Quad& q : src)
    for (int i = 0; i < 4; ++i) ++edge_use[{std::min(q[i].v, q[(i + 1) % 4].v), std::max(q[i].v, q[(i + 1) % 4].v)}];
  std::map<int, std::vector<Quad>> quads;  // outward of the volume
  auto curve_of_edge = [&](NodeId a, NodeId b) {
    const GeomRef oa = mesh.node_owner(a), ob = mesh.node_owner(b);
    if (oa.dim == 1) return oa.id;
    if (ob.dim == 1) return ob.id;
    for (auto& [c, tc] : cmap) {
      auto cv = model.curve_vertices(c);
      if ((cv[0] == oa.id && cv[1] == ob.id) || (cv[0] == ob.id && cv[1] == oa.id)) return c;
    }
    throw MeshError(fmt::format("sweep: volume {}: source edge {}-{} is on no source curve", vol, a.v, b.v));
  };
  for (const Quad& q : src) {
    for (int k = 0; k < layers; ++k) {
      out.hexes.push_back({node(q[0], k), node(q[3], k), node(q[2], k), node(q[1], k), node(q[0], k + 1),
                           node(q[3], k + 1), node(q[2], k + 1), node(q[1], k + 1)});
    }
    for (int i = 0; i < 4; ++i) {
      NodeId a = q[i], b = q[(i + 1) % 4];
      if (edge_use[{std::min(a.v, b.v), std::max(a.v, b.v)}] != 1) continue;
      const int ls = linksurf.at(curve_of_edge(a, b));
      for (int k = 0; k < layers; ++k)
        quads[ls].push_back(Quad{NodeId(node(b, k)), NodeId(node(a, k)), NodeId(node(a, k + 1)), NodeId(node(b, k + 1))});
    }
    quads[plan.target].push_back(
        Quad{NodeId(node(q[0], layers)), NodeId(node(q[3], layers)), NodeId(node(q[2], layers)), NodeId(node(q[1], layers))});
  }
  auto key = [](Quad q) {
    std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (int f : premeshed) {
    std::set<std::array<std::uint32_t, 4>> want, have;
    for (const Quad& q : quads[f]) want.insert(key(q));
    for (const Quad& q : mesh.surface_quads.at(f)) have.insert(key(q));
    if (want != have)
      throw MeshError(fmt::format("sweep: volume {}: surface {} is already meshed, and not as this sweep would mesh it",
                                  vol, f));
  }
  // checks done: write the new boundary nodes and replace the placeholders
  std::vector<std::uint32_t> real(fresh.size());
  for (std::size_t j = 0; j < fresh.size(); ++j) real[j] = mesh.add_node(planned[fresh[j]].p, planned[fresh[j]].owner).v;
  auto fix = [&](std::uint32_t& v) {
    if (v >= kNew && v < SweptVolume::kInterior) v = real[v - kNew];
  };
  for (auto& h : out.hexes)
    for (auto& v : h) fix(v);
  for (auto& x : id_of) fix(x);
  for (auto& [f, qs] : quads) {
    if (premeshed.count(f)) continue;
    for (Quad& q : qs)
      for (NodeId& v : q) fix(v.v);
    if (model.surface_sense(f, vol) < 0)
      for (Quad& q : qs) std::swap(q[1], q[3]);
    mesh.surface_quads[f] = std::move(qs);
  }
  // curves and vertices of the target, linking curves
  for (auto& [c, tc] : cmap) {
    const std::vector<NodeId>& cn = mesh.curve_nodes.at(c);
    std::vector<NodeId> tn;
    for (NodeId v : cn) tn.push_back(NodeId(node(v, layers)));
    auto sv = model.curve_vertices(c), tv = model.curve_vertices(tc);
    bool reverse = false;
    if (sv[0] != sv[1]) {
      reverse = vmap.at(sv[0]) != tv[0];
    } else if (tn.size() > 1) {
      auto range = model.curve_parameter_range(tc);
      reverse = dot(model.curve_tangent(tc, range[0]), mesh.position(tn[1]) - mesh.position(tn[0])) < 0;
    }
    if (reverse) std::reverse(tn.begin(), tn.end());
    mesh.curve_nodes.try_emplace(tc, std::move(tn));  // a neighbour's mesh of the curve is the same nodes
  }
  for (auto& [v, w] : vmap) {
    NodeId s = mesh.vertex_node.at(v);
    mesh.vertex_node.try_emplace(w, NodeId(node(s, layers)));
    std::vector<NodeId> ln;
    for (int k = 0; k <= layers; ++k) ln.push_back(NodeId(node(s, k)));
    const int lc = link_of_vertex.at(v);
    if (model.curve_vertices(lc)[0] != v) std::reverse(ln.begin(), ln.end());
    mesh.curve_nodes.try_emplace(lc, std::move(ln));
  }
  return out;
}

HexMesh swept_hex_mesh(const SweptVolume& swept, const QuadMesh& boundary, const std::vector<NodeId>& local_to_global) {
  std::unordered_map<std::uint32_t, std::uint32_t> g2l;
  for (std::size_t i = 0; i < local_to_global.size(); ++i) g2l[local_to_global[i].v] = static_cast<std::uint32_t>(i);
  HexMesh hm;
  for (NodeId n : id_range<NodeId>(boundary.num_nodes())) hm.add_node(boundary.position(n), boundary.node_owner(n));
  for (const Vec3& p : swept.interior) hm.add_node(p);
  const auto nb = static_cast<std::uint32_t>(boundary.num_nodes());
  for (const auto& h : swept.hexes) {
    Hex hx;
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t g = h[static_cast<std::size_t>(k)];
      if (g >= SweptVolume::kInterior) {
        hx[k] = NodeId(nb + (g - SweptVolume::kInterior));
      } else {
        auto it = g2l.find(g);
        if (it == g2l.end()) throw MeshError(fmt::format("sweep: swept node {} is not on the volume's boundary", g));
        hx[k] = NodeId(it->second);
      }
    }
    hm.add_hex(hx);
  }
  return hm;
}

}  // namespace hexloom::sweep

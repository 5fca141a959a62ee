// `volume <v> scheme submap` for axis-aligned rectilinear volumes (L, T and U shapes and their combinations; the
// volume case of submapping, D. R. White, "Automatic quadrilateral and hexahedral meshing of pseudo-cartesian
// geometries using virtual subdivision", MSc thesis, BYU 1996): the volume is cut by the planes through its
// vertices into boxes, and every slab between two neighbouring planes gets one interval count. That is a solution
// of the submap interval constraints (on every face, the intervals of the sides on the +i and -i runs are equal, and
// so on): a side spanning several slabs gets their sum. The boxes inside the volume are meshed as one lattice.
// Curves, surfaces and vertices a neighbour meshed already are used when their nodes are at the lattice points.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/face_key.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "named_schemes.hpp"

namespace hexloom::volmesh::detail {

namespace {

/// The distinct values of `v` (sorted; values closer than tol merged).
std::vector<double> distinct(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

/// The axis (0, 1, 2) a unit vector lies along, or -1.
int axis_of(const Vec3& d) {
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(d[a]) - 1.0) < 1e-7) return a;
  return -1;
}

}  // namespace

NamedSchemeResult submap_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v) {
  const BBox box = model.bbox(geom::EntityType::Volume, v);
  const double tol = 1e-7 * std::max(1.0, box.diagonal());
  auto refuse = [&](const std::string& why) {
    return MeshError(fmt::format("volume {}: scheme submap needs an axis-aligned rectilinear volume (L, T and U shapes "
                                 "and their combinations); {}",
                                 v, why));
  };
  for (int f : model.volume_surfaces(v)) {
    const geom::Projection p = model.surface_interior_point(f);
    if (model.surface_kind(f) != geom::SurfaceKind::Plane || axis_of(model.surface_normal(f, p.u, p.v)) < 0)
      throw refuse(fmt::format("surface {} is not a plane normal to x, y or z", f));
  }
  for (int c : model.volume_curves(v)) {
    const auto cv = model.curve_vertices(c);
    if (model.curve_kind(c) != geom::CurveKind::Line || cv[0] == cv[1] ||
        axis_of(normalized(model.vertex_position(cv[1]) - model.vertex_position(cv[0]))) < 0)
      throw refuse(fmt::format("curve {} is not a straight line along x, y or z", c));
  }
  // the planes through the vertices, and the intervals of each slab between them
  std::array<std::vector<double>, 3> planes;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> xs;
    for (int x : model.volume_vertices(v)) xs.push_back(model.vertex_position(x)[a]);
    planes[static_cast<std::size_t>(a)] = distinct(xs, tol);
  }
  const double size = volume_mesh_size(model, specs, v);
  std::array<std::vector<int>, 3> slab_n;
  for (int a = 0; a < 3; ++a) {
    const auto& P = planes[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i + 1 < P.size(); ++i)
      slab_n[static_cast<std::size_t>(a)].push_back(std::max(1, static_cast<int>(std::lround((P[i + 1] - P[i]) / size))));
  }
  // a hard count (or a neighbour's mesh) on a curve spanning one slab sets that slab's count
  auto slab_of = [&](int a, double lo, double hi) -> int {
    const auto& P = planes[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i + 1 < P.size(); ++i)
      if (std::abs(P[i] - lo) < tol && std::abs(P[i + 1] - hi) < tol) return static_cast<int>(i);
    return -1;
  };
  std::map<std::pair<int, int>, int> fixed_by;  // (axis, slab) -> curve that fixed it
  for (int c : model.volume_curves(v)) {
    std::optional<int> n;
    if (auto it = mesh.curve_nodes.find(c); it != mesh.curve_nodes.end()) n = static_cast<int>(it->second.size()) - 1;
    else if (auto is = specs.curves.find(c); is != specs.curves.end() && is->second.hard && is->second.intervals)
      n = *is->second.intervals;
    if (!n) continue;
    const auto cv = model.curve_vertices(c);
    const Vec3 p0 = model.vertex_position(cv[0]), p1 = model.vertex_position(cv[1]);
    const int a = axis_of(normalized(p1 - p0));
    const int s = slab_of(a, std::min(p0[a], p1[a]), std::max(p0[a], p1[a]));
    if (s < 0) {
      if (mesh.curve_nodes.count(c))
        throw MeshError(fmt::format("volume {}: scheme submap: curve {} is meshed already and spans several of the "
                                    "volume's slabs; mesh this volume first",
                                    v, c));
      continue;  // a hard count on a long side: the slabs' counts are not split to meet it
    }
    auto key = std::pair{a, s};
    if (auto it = fixed_by.find(key); it != fixed_by.end() && slab_n[static_cast<std::size_t>(a)][static_cast<std::size_t>(s)] != *n)
      throw MeshError(fmt::format("volume {}: scheme submap: curves {} and {} are opposite sides of one slab and need "
                                  "the same interval count ({} and {})",
                                  v, it->second, c, slab_n[static_cast<std::size_t>(a)][static_cast<std::size_t>(s)], *n));
    slab_n[static_cast<std::size_t>(a)][static_cast<std::size_t>(s)] = *n;
    fixed_by[key] = c;
  }
  // the fine lattice
  std::array<std::vector<double>, 3> x;
  std::array<std::vector<int>, 3> slab_start;  // fine index of each plane
  for (int a = 0; a < 3; ++a) {
    const auto& P = planes[static_cast<std::size_t>(a)];
    auto& X = x[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      slab_start[static_cast<std::size_t>(a)].push_back(static_cast<int>(X.size()));
      const int n = slab_n[static_cast<std::size_t>(a)][i];
      for (int k = 0; k < n; ++k) X.push_back(P[i] + (P[i + 1] - P[i]) * k / n);
    }
    slab_start[static_cast<std::size_t>(a)].push_back(static_cast<int>(X.size()));
    X.push_back(P.back());
  }
  const int NX = static_cast<int>(x[0].size()) - 1, NY = static_cast<int>(x[1].size()) - 1,
            NZ = static_cast<int>(x[2].size()) - 1;
  // the boxes inside the volume
  auto slab_at = [&](int a, int fine) {
    const auto& S = slab_start[static_cast<std::size_t>(a)];
    return static_cast<int>(std::upper_bound(S.begin(), S.end(), fine) - S.begin()) - 1;
  };
  std::map<std::array<int, 3>, bool> box_inside;
  auto inside_cell = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= NX || j >= NY || k >= NZ) return false;
    const std::array<int, 3> b{slab_at(0, i), slab_at(1, j), slab_at(2, k)};
    auto it = box_inside.find(b);
    if (it == box_inside.end()) {
      Vec3 c;
      for (int a = 0; a < 3; ++a)
        c[a] = (planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(b[static_cast<std::size_t>(a)])] +
                planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(b[static_cast<std::size_t>(a)] + 1)]) /
               2;
      it = box_inside.emplace(b, model.classify_point(v, c, tol) == geom::PointClass::In).first;
    }
    return it->second;
  };
  // nodes: reuse those of meshed vertices, curves and surfaces of the volume at the same point
  std::unordered_map<long long, std::vector<NodeId>> existing;
  const double cell = std::max(tol * 100, size / 8);
  auto hash = [&](const Vec3& p) {
    auto q = [&](double t) { return static_cast<long long>(std::floor(t / cell)); };
    return (q(p.x) * 73856093LL) ^ (q(p.y) * 19349663LL) ^ (q(p.z) * 83492791LL);
  };
  for (int f : model.volume_surfaces(v))
    for (NodeId n : mesh.nodes_of(GeomRef::surface(f))) existing[hash(mesh.position(n))].push_back(n);
  for (int c : model.volume_curves(v))
    for (NodeId n : mesh.nodes_of(GeomRef::curve(c))) existing[hash(mesh.position(n))].push_back(n);
  for (int p : model.volume_vertices(v))
    for (NodeId n : mesh.nodes_of(GeomRef::vertex(p))) existing[hash(mesh.position(n))].push_back(n);
  auto find_existing = [&](const Vec3& p) -> NodeId {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = existing.find(hash(p + Vec3{dx * cell, dy * cell, dz * cell}));
          if (it == existing.end()) continue;
          for (NodeId n : it->second)
            if (distance(mesh.position(n), p) < tol) return n;
        }
    return NodeId();
  };
  // the geometry entity a boundary lattice point lies on: a vertex, else a curve, else a surface
  auto owner_of = [&](const Vec3& p) -> GeomRef {
    for (int q : model.volume_vertices(v))
      if (distance(model.vertex_position(q), p) < tol) return GeomRef::vertex(q);
    for (int c : model.volume_curves(v))
      if (model.project_to_curve(c, p).distance < tol) return GeomRef::curve(c);
    for (int f : model.volume_surfaces(v))
      if (model.project_to_surface(f, p).distance < tol) return GeomRef::surface(f);
    return GeomRef::volume(v);
  };
  // global nodes of the boundary lattice points used; interior points get ids from kInterior up (their positions in
  // `inner`), kept out of the ModelMesh: store_volume adds them as the volume's interior nodes
  constexpr std::uint32_t kInterior = 0x80000000u;
  std::vector<Vec3> inner;
  std::map<std::array<int, 3>, NodeId> node;
  auto lattice = [&](int i, int j, int k) {
    const std::array<int, 3> key{i, j, k};
    if (auto it = node.find(key); it != node.end()) return it->second;
    const Vec3 p{x[0][static_cast<std::size_t>(i)], x[1][static_cast<std::size_t>(j)], x[2][static_cast<std::size_t>(k)]};
    bool interior = true;
    for (int di = -1; di <= 0 && interior; ++di)
      for (int dj = -1; dj <= 0 && interior; ++dj)
        for (int dk = -1; dk <= 0 && interior; ++dk) interior = inside_cell(i + di, j + dj, k + dk);
    NodeId n;
    if (interior) {
      n = NodeId(kInterior + static_cast<std::uint32_t>(inner.size()));
      inner.push_back(p);
    } else if (n = find_existing(p); !n.valid()) {
      const GeomRef g = owner_of(p);
      if (g.dim == 0) {
        if (auto iv = mesh.vertex_node.find(g.id); iv != mesh.vertex_node.end()) n = iv->second;
        else n = mesh.vertex_node[g.id] = mesh.add_node(p, g);
      } else {
        n = mesh.add_node(p, g);
      }
    }
    node[key] = n;
    return n;
  };
  std::vector<Hex> hexes;
  std::map<int, std::vector<Quad>> surface_quads;  // outward of the volume
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NY; ++j)
      for (int k = 0; k < NZ; ++k) {
        if (!inside_cell(i, j, k)) continue;
        Hex h;
        for (int c = 0; c < 8; ++c) {
          const auto& pp = hexdesc::node_param[static_cast<std::size_t>(c)];
          h[static_cast<std::size_t>(c)] = lattice(i + pp[0], j + pp[1], k + pp[2]);
        }
        hexes.push_back(h);
        for (int f = 0; f < 6; ++f) {
          const int a = hexdesc::face_axis[static_cast<std::size_t>(f)];
          std::array<int, 3> nb{i, j, k};
          // the face's side: hexdesc faces 0 -y, 1 +x, 2 +y, 3 -x, 4 -z, 5 +z
          const int dir = (f == 1 || f == 2 || f == 5) ? 1 : -1;
          nb[static_cast<std::size_t>(a)] += dir;
          if (inside_cell(nb[0], nb[1], nb[2])) continue;
          const auto& fn = hexdesc::face_nodes[static_cast<std::size_t>(f)];
          const Quad q{h[static_cast<std::size_t>(fn[0])], h[static_cast<std::size_t>(fn[1])],
                       h[static_cast<std::size_t>(fn[2])], h[static_cast<std::size_t>(fn[3])]};
          Vec3 c{};
          for (NodeId n : q) c += mesh.position(n) / 4;
          int surf = 0;
          for (int s : model.volume_surfaces(v))
            if (model.project_to_surface(s, c).distance < tol) surf = s;
          if (!surf) throw refuse(fmt::format("a boundary face of its boxes at ({:g}, {:g}, {:g}) is on none of its surfaces", c.x, c.y, c.z));
          surface_quads[surf].push_back(q);
        }
      }
  // curves: their nodes from the start vertex; surfaces: their quads along their normal (or checked against the
  // neighbour's mesh)
  for (int c : model.volume_curves(v)) {
    if (mesh.curve_nodes.count(c)) continue;
    const auto cv = model.curve_vertices(c);
    const Vec3 p0 = model.vertex_position(cv[0]);
    std::vector<std::pair<double, NodeId>> on;
    for (auto& [key, n] : node)
      if (n.v < kInterior && (mesh.node_owner(n) == GeomRef::curve(c) || mesh.node_owner(n) == GeomRef::vertex(cv[0]) ||
                              mesh.node_owner(n) == GeomRef::vertex(cv[1])))
        if (model.project_to_curve(c, mesh.position(n)).distance < tol) on.push_back({distance(mesh.position(n), p0), n});
    std::sort(on.begin(), on.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<NodeId> chain;
    for (auto& [d, n] : on) chain.push_back(n);
    mesh.curve_nodes[c] = chain;
  }
  NamedSchemeResult r;
  for (auto& [f, quads] : surface_quads) {
    const bool flip = model.surface_sense(f, v) < 0;
    if (flip)
      for (Quad& q : quads) std::swap(q[1], q[3]);
    if (auto it = mesh.surface_quads.find(f); it != mesh.surface_quads.end()) {
      std::map<FaceKey, int> have;
      for (const Quad& q : it->second) ++have[face_key(q)];
      bool same = have.size() == quads.size();
      for (const Quad& q : quads) same = same && have.count(face_key(q));
      if (!same)
        throw MeshError(fmt::format("volume {}: scheme submap: surface {} is meshed already, and not with the {} quads "
                                    "of this volume's slabs (give both volumes the same sizes, or delete its mesh)",
                                    v, f, quads.size()));
      continue;
    }
    mesh.surface_quads[f] = quads;
    r.messages.push_back(fmt::format("surface {}: submap (the volume's slabs), {} quads", f, quads.size()));
  }
  const std::unordered_map<std::uint32_t, NodeId> g2l = start_from_boundary(model, mesh, v, r);
  std::unordered_map<std::uint32_t, NodeId> interior;
  for (const Hex& h : hexes) {
    Hex l;
    for (int c = 0; c < 8; ++c) {
      const NodeId g = h[static_cast<std::size_t>(c)];
      if (auto it = g2l.find(g.v); it != g2l.end()) {
        l[static_cast<std::size_t>(c)] = it->second;
        continue;
      }
      auto [it, fresh] = interior.try_emplace(g.v, NodeId());
      if (g.v < kInterior)
        throw MeshError(fmt::format("volume {}: scheme submap: a boundary node is not on the volume's surface mesh", v));
      if (fresh) it->second = r.hexes.add_node(inner[g.v - kInterior], GeomRef::volume(v));
      l[static_cast<std::size_t>(c)] = it->second;
    }
    r.hexes.add_hex(l, GeomRef::volume(v));
  }
  std::string slabs;
  for (int a = 0; a < 3; ++a) {
    slabs += a ? " x " : "";
    for (std::size_t i = 0; i < slab_n[static_cast<std::size_t>(a)].size(); ++i)
      slabs += fmt::format("{}{}", i ? "+" : "", slab_n[static_cast<std::size_t>(a)][i]);
  }
  r.method = fmt::format("submap: {} boxes of {} slabs ({})", std::count_if(box_inside.begin(), box_inside.end(),
                                                                           [](const auto& b) { return b.second; }),
                         planes[0].size() - 1 + planes[1].size() - 1 + planes[2].size() - 1, slabs);
  return r;
}

}  // namespace hexloom::volmesh::detail

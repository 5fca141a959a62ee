// `refine volume|surface <ids> numsplit <n>`: uniform refinement of hex and quad meshes (every edge split into n+1,
// every quad into (n+1)^2, every hex into (n+1)^3), conforming because everything that shares a refined edge is
// refined with it (or the refinement is refused). Node placement: curves and surfaces by projection onto the
// geometry, face and hex interiors by transfinite interpolation (Gordon & Hall 1973) from their refined boundary.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/volmesh/mesh_edit.hpp"
#include "hexloom/volmesh/model_hexes.hpp"
#include "structured.hpp"

namespace hexloom::volmesh {

namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;  // (min, max)
EdgeKey edge_key(NodeId a, NodeId b) { return {std::min(a.v, b.v), std::max(a.v, b.v)}; }

using FaceKey = std::array<std::uint32_t, 4>;
FaceKey face_key(const Quad& q) {
  FaceKey k{q[0].v, q[1].v, q[2].v, q[3].v};
  std::sort(k.begin(), k.end());
  return k;
}

/// The refined nodes of edges and faces, shared by every element that uses them.
struct Refiner {
  const geom::Model& model;
  ModelMesh& mesh;
  int k = 2;
  std::map<EdgeKey, std::vector<NodeId>> edges;  ///< the k-1 inner nodes from the smaller node id to the larger
  /// The (k+1)^2 nodes of a face, indexed (i, j) with i along canonical corner 0 -> 1 and j along 0 -> 3, and the
  /// canonical corners (the quad as first refined).
  struct Face {
    Quad corners;
    std::vector<NodeId> nodes;
  };
  std::map<FaceKey, Face> faces;

  /// Node t (0..k) of the edge a -> b, creating its inner nodes at `place(s)` (s in (0,1) from a) if needed.
  template <class Place>
  NodeId edge_node(NodeId a, NodeId b, int t, GeomRef owner, Place place) {
    if (t == 0) return a;
    if (t == k) return b;
    const EdgeKey key = edge_key(a, b);
    auto it = edges.find(key);
    if (it == edges.end()) {
      const NodeId lo(key.first), hi(key.second);
      std::vector<NodeId> inner;
      for (int s = 1; s < k; ++s)
        inner.push_back(mesh.add_node(place(lo, hi, static_cast<double>(s) / k), owner));
      it = edges.emplace(key, std::move(inner)).first;
    }
    const int from_lo = a.v == key.first ? t : k - t;
    return it->second[static_cast<std::size_t>(from_lo - 1)];
  }

  /// The face grid of quad q as seen from q: node (i, j), i along q0 -> q1, j along q0 -> q3. Creates the face's
  /// inner nodes (Coons patch from its edges, then `project`) if needed; its edges must exist or be creatable by
  /// `edge_place`.
  template <class EdgePlace, class Project>
  std::vector<NodeId> face_grid(const Quad& q, GeomRef owner, EdgePlace edge_place, Project project) {
    const FaceKey key = face_key(q);
    auto it = faces.find(key);
    if (it == faces.end()) {
      Face f;
      f.corners = q;
      f.nodes.resize(static_cast<std::size_t>((k + 1) * (k + 1)));
      auto at = [&](int i, int j) -> NodeId& { return f.nodes[static_cast<std::size_t>(i * (k + 1) + j)]; };
      for (int t = 0; t <= k; ++t) {
        at(t, 0) = edge_node(q[0], q[1], t, owner, edge_place);
        at(k, t) = edge_node(q[1], q[2], t, owner, edge_place);
        at(t, k) = edge_node(q[3], q[2], t, owner, edge_place);
        at(0, t) = edge_node(q[0], q[3], t, owner, edge_place);
      }
      detail::Grid2 x(k, k);
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k; ++j)
          if (i == 0 || j == 0 || i == k || j == k) x.at(i, j) = mesh.position(at(i, j));
      detail::coons_fill(x);
      for (int i = 1; i < k; ++i)
        for (int j = 1; j < k; ++j) at(i, j) = mesh.add_node(project(x.at(i, j)), owner);
      it = faces.emplace(key, std::move(f)).first;
    }
    const Face& f = it->second;
    // canonical (i, j) of each corner of q
    auto corner_ij = [&](NodeId n) -> std::array<int, 2> {
      for (int c = 0; c < 4; ++c)
        if (f.corners[static_cast<std::size_t>(c)] == n) {
          static constexpr std::array<std::array<int, 2>, 4> ij{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
          return {ij[static_cast<std::size_t>(c)][0] * k, ij[static_cast<std::size_t>(c)][1] * k};
        }
      throw MeshError("refine: a face's corners do not match");  // not reached for a valid mesh
    };
    const auto c0 = corner_ij(q[0]), c1 = corner_ij(q[1]), c3 = corner_ij(q[3]);
    std::vector<NodeId> out(static_cast<std::size_t>((k + 1) * (k + 1)));
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k; ++j) {
        const int ci = c0[0] + (c1[0] - c0[0]) / k * i + (c3[0] - c0[0]) / k * j;
        const int cj = c0[1] + (c1[1] - c0[1]) / k * i + (c3[1] - c0[1]) / k * j;
        out[static_cast<std::size_t>(i * (k + 1) + j)] = f.nodes[static_cast<std::size_t>(ci * (k + 1) + cj)];
      }
    return out;
  }
};

}  // namespace

RefineReport refine(const geom::Model& model, ModelMesh& mesh, const std::vector<int>& volumes,
                    const std::vector<int>& surfaces, int numsplit) {
  if (numsplit < 1) throw MeshError(fmt::format("refine: numsplit must be at least 1, got {}", numsplit));
  if (numsplit > 8) throw MeshError(fmt::format("refine: numsplit {} is more than 8 (each hex would become {} hexes)",
                                                numsplit, (numsplit + 1) * (numsplit + 1) * (numsplit + 1)));
  const std::set<int> vols(volumes.begin(), volumes.end());
  std::set<int> surfs(surfaces.begin(), surfaces.end()), curves;
  for (int v : vols) {
    if (mesh.volume_tets.count(v))
      throw MeshError(fmt::format("refine volume {}: it is meshed with tets; only hex and quad meshes are refined", v));
    if (!mesh.volume_hexes.count(v)) throw MeshError(fmt::format("refine volume {}: it is not meshed", v));
    for (int f : model.volume_surfaces(v)) surfs.insert(f);
  }
  for (int f : surfs) {
    if (mesh.surface_tris.count(f))
      throw MeshError(fmt::format("refine surface {}: it is meshed with triangles; only hex and quad meshes are refined", f));
    if (!mesh.surface_quads.count(f)) throw MeshError(fmt::format("refine surface {}: it is not meshed", f));
    for (int w : model.surface_volumes(f))
      if (!vols.count(w) && mesh.is_meshed(GeomRef::volume(w)))
        throw MeshError(fmt::format("refine: surface {} bounds meshed volume {}, which is not refined: its mesh would no "
                                    "longer conform (refine volume {} too, or delete its mesh)",
                                    f, w, w));
    for (int c : model.surface_curves(f)) curves.insert(c);
    for (int c : model.surface_seams(f)) curves.insert(c);
  }
  for (int c : curves)
    for (int g : model.curve_surfaces(c))
      if (!surfs.count(g) && mesh.is_meshed(GeomRef::surface(g)))
        throw MeshError(fmt::format("refine: curve {} bounds meshed surface {}, which is not refined: its mesh would no "
                                    "longer conform (refine it too, or delete its mesh)",
                                    c, g));

  ModelMesh backup = mesh;  // the refinement is all or nothing
  RefineReport rep;
  rep.split = numsplit + 1;
  rep.curves = curves.size();
  Refiner R{model, mesh, numsplit + 1, {}, {}};
  const int k = R.k;
  auto linear = [&](NodeId a, NodeId b, double s) { return mesh.position(a) + (mesh.position(b) - mesh.position(a)) * s; };
  try {
    // curves: the inner nodes on the curve
    for (int c : curves) {
      auto it = mesh.curve_nodes.find(c);
      if (it == mesh.curve_nodes.end()) continue;
      std::vector<NodeId> chain{it->second.front()};
      for (std::size_t i = 0; i + 1 < it->second.size(); ++i) {
        const NodeId a = it->second[i], b = it->second[i + 1];
        for (int t = 1; t <= k; ++t)
          chain.push_back(R.edge_node(a, b, t, GeomRef::curve(c), [&](NodeId lo, NodeId hi, double s) {
            return model.project_to_curve(c, linear(lo, hi, s)).point;
          }));
      }
      it->second = std::move(chain);
    }
    // surfaces: the quads' edges and inner nodes on the surface
    for (int f : surfs) {
      std::vector<Quad>& quads = mesh.surface_quads.at(f);
      rep.quads_before += quads.size();
      auto project = [&](const Vec3& p) { return model.project_to_surface(f, p).point; };
      std::vector<Quad> out;
      out.reserve(quads.size() * static_cast<std::size_t>(k * k));
      for (const Quad& q : quads) {
        const std::vector<NodeId> g = R.face_grid(
            q, GeomRef::surface(f), [&](NodeId lo, NodeId hi, double s) { return project(linear(lo, hi, s)); }, project);
        auto at = [&](int i, int j) { return g[static_cast<std::size_t>(i * (k + 1) + j)]; };
        for (int i = 0; i < k; ++i)
          for (int j = 0; j < k; ++j) out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
      quads = std::move(out);
      rep.quads_after += quads.size();
    }
    // volumes: the hexes' inner edges and faces by interpolation, their interiors by transfinite interpolation
    for (int v : vols) {
      std::vector<Hex>& hexes = mesh.volume_hexes.at(v);
      rep.hexes_before += hexes.size();
      const GeomRef inside = GeomRef::volume(v);
      auto keep = [](const Vec3& p) { return p; };
      std::vector<Hex> out;
      out.reserve(hexes.size() * static_cast<std::size_t>(k * k * k));
      for (const Hex& h : hexes) {
        // node (i, j, l) of the hex's grid, i along corner 0 -> 1, j along 0 -> 3, l along 0 -> 4
        std::vector<NodeId> id(static_cast<std::size_t>((k + 1) * (k + 1) * (k + 1)));
        auto at = [&](int i, int j, int l) -> NodeId& {
          return id[static_cast<std::size_t>((i * (k + 1) + j) * (k + 1) + l)];
        };
        auto corner = [&](int i, int j, int l) { return h[static_cast<std::size_t>(hexdesc::node_at(i, j, l))]; };
        // the six faces, each as the quad of its plane's corners (so that face_grid's (a, b) are two of (i, j, l))
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side <= 1; ++side) {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            auto param = [&](int a, int b) {
              std::array<int, 3> p{};
              p[static_cast<std::size_t>(axis)] = side;
              p[static_cast<std::size_t>(u)] = a;
              p[static_cast<std::size_t>(w)] = b;
              return p;
            };
            auto cn = [&](int a, int b) {
              auto p = param(a, b);
              return corner(p[0], p[1], p[2]);
            };
            const Quad q{cn(0, 0), cn(1, 0), cn(1, 1), cn(0, 1)};
            const std::vector<NodeId> g = R.face_grid(q, inside, linear, keep);
            for (int a = 0; a <= k; ++a)
              for (int b = 0; b <= k; ++b) {
                std::array<int, 3> p{};
                p[static_cast<std::size_t>(axis)] = side * k;
                p[static_cast<std::size_t>(u)] = a;
                p[static_cast<std::size_t>(w)] = b;
                at(p[0], p[1], p[2]) = g[static_cast<std::size_t>(a * (k + 1) + b)];
              }
          }
        detail::Grid3 x(k, k, k);
        for (int i = 0; i <= k; ++i)
          for (int j = 0; j <= k; ++j)
            for (int l = 0; l <= k; ++l)
              if (i == 0 || j == 0 || l == 0 || i == k || j == k || l == k) x.at(i, j, l) = mesh.position(at(i, j, l));
        detail::tfi_fill(x);
        for (int i = 1; i < k; ++i)
          for (int j = 1; j < k; ++j)
            for (int l = 1; l < k; ++l) at(i, j, l) = mesh.add_node(x.at(i, j, l), inside);
        for (int i = 0; i < k; ++i)
          for (int j = 0; j < k; ++j)
            for (int l = 0; l < k; ++l) {
              Hex s;
              for (int n = 0; n < 8; ++n) {
                const auto& p = hexdesc::node_param[static_cast<std::size_t>(n)];
                s[static_cast<std::size_t>(n)] = at(i + p[0], j + p[1], l + p[2]);
              }
              out.push_back(s);
            }
      }
      hexes = std::move(out);
      rep.hexes_after += hexes.size();
      std::vector<NodeId> l2g;
      const HexMesh m = volume_hex_mesh(mesh, v, l2g);
      if (auto errs = check_valid(m); !errs.empty())
        throw MeshError(fmt::format("refine volume {}: the refined mesh is invalid ({}); nothing changed", v, errs.front()));
      const primal::InversionCount inv = primal::count_inverted(m);
      if (inv.inverted > 0)
        throw MeshError(fmt::format("refine volume {}: {} refined hexes would be inverted (min scaled Jacobian {:.3f}); "
                                    "nothing changed",
                                    v, inv.inverted, inv.min_sj));
      rep.min_scaled_jacobian = std::min(rep.min_scaled_jacobian, inv.min_sj);
    }
  } catch (...) {
    mesh = std::move(backup);
    throw;
  }
  return rep;
}

void move_nodes(ModelMesh& mesh, const std::vector<NodeId>& nodes, const Vec3& delta) {
  std::set<std::uint32_t> moved;
  for (NodeId n : nodes) {
    if (!n.valid() || n.idx() >= mesh.num_nodes())
      throw MeshError(fmt::format("node {} does not exist (the mesh has {} nodes)", n.valid() ? n.v + 1 : 0,
                                  mesh.num_nodes()));
    moved.insert(n.v);
  }
  std::vector<Vec3> before;
  for (auto n : moved) before.push_back(mesh.position(NodeId(n)));
  std::size_t i = 0;
  for (auto n : moved) mesh.set_position(NodeId(n), before[i++] + delta);
  auto restore = [&]() {
    std::size_t j = 0;
    for (auto n : moved) mesh.set_position(NodeId(n), before[j++]);
  };
  for (auto& [v, hexes] : mesh.volume_hexes)
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      if (std::none_of(hexes[h].begin(), hexes[h].end(), [&](NodeId n) { return moved.count(n.v) != 0; })) continue;
      HexMesh one;
      Hex local;
      for (int c = 0; c < 8; ++c)
        local[static_cast<std::size_t>(c)] = one.add_node(mesh.position(hexes[h][static_cast<std::size_t>(c)]));
      one.add_hex(local);
      const primal::InversionCount inv = primal::count_inverted(one);
      if (inv.inverted > 0) {
        restore();
        throw MeshError(fmt::format("node move: hex {} of volume {} would be inverted (scaled Jacobian {:.3f}); no node "
                                    "was moved",
                                    h + 1, v, inv.min_sj));
      }
    }
  for (auto& [v, tets] : mesh.volume_tets)
    for (std::size_t t = 0; t < tets.size(); ++t) {
      if (std::none_of(tets[t].begin(), tets[t].end(), [&](NodeId n) { return moved.count(n.v) != 0; })) continue;
      const Vec3 a = mesh.position(tets[t][0]);
      const double vol = dot(cross(mesh.position(tets[t][1]) - a, mesh.position(tets[t][2]) - a), mesh.position(tets[t][3]) - a);
      if (vol <= 0) {
        restore();
        throw MeshError(fmt::format("node move: tet {} of volume {} would be inverted; no node was moved", t + 1, v));
      }
    }
}

Skin skin(const ModelMesh& mesh, const std::vector<int>& volumes) {
  Skin out;
  std::map<FaceKey, std::pair<int, Quad>> quads;
  std::map<std::array<std::uint32_t, 3>, std::pair<int, Tri>> tris;
  for (int v : volumes) {
    if (!mesh.is_meshed(GeomRef::volume(v))) throw MeshError(fmt::format("skin: volume {} is not meshed", v));
    if (auto it = mesh.volume_hexes.find(v); it != mesh.volume_hexes.end())
      for (const Hex& h : it->second)
        for (const auto& f : hexdesc::face_nodes) {
          const Quad q{h[static_cast<std::size_t>(f[0])], h[static_cast<std::size_t>(f[1])],
                       h[static_cast<std::size_t>(f[2])], h[static_cast<std::size_t>(f[3])]};
          auto [i, ins] = quads.try_emplace(face_key(q), 0, q);
          ++i->second.first;
        }
    if (auto it = mesh.volume_tets.find(v); it != mesh.volume_tets.end())
      for (const Tet& t : it->second)
        for (const auto& f : std::array<std::array<int, 3>, 4>{{{0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 2, 1}}}) {
          const Tri tri{t[static_cast<std::size_t>(f[0])], t[static_cast<std::size_t>(f[1])], t[static_cast<std::size_t>(f[2])]};
          std::array<std::uint32_t, 3> key{tri[0].v, tri[1].v, tri[2].v};
          std::sort(key.begin(), key.end());
          auto [i, ins] = tris.try_emplace(key, 0, tri);
          ++i->second.first;
        }
  }
  // tets next to hexes split each quad of the shared surface into two tris: two boundary tris that make up one quad of
  // a quad-meshed surface are that quad (so that the face between a hex volume and a tet volume is inside a skin of
  // both, and a tet volume's skin on a quad surface names the surface's faces)
  std::map<std::array<std::uint32_t, 3>, std::pair<FaceKey, Quad>> quad_of_tri;
  for (auto& [sf, qs] : mesh.surface_quads)
    for (const Quad& q : qs)
      for (int skip = 0; skip < 4; ++skip) {
        std::array<std::uint32_t, 3> k{};
        for (int i = 0, j = 0; i < 4; ++i)
          if (i != skip) k[static_cast<std::size_t>(j++)] = q[static_cast<std::size_t>(i)].v;
        std::sort(k.begin(), k.end());
        quad_of_tri.emplace(k, std::pair{face_key(q), q});
      }
  std::map<FaceKey, std::vector<std::array<std::uint32_t, 3>>> halves;
  for (auto& [key, e] : tris)
    if (e.first == 1)
      if (auto it = quad_of_tri.find(key); it != quad_of_tri.end()) halves[it->second.first].push_back(key);
  for (auto& [fk, ts] : halves) {
    if (ts.size() != 2) continue;
    const Quad& q = quad_of_tri.at(ts[0]).second;
    auto [i, ins] = quads.try_emplace(fk, 0, q);
    ++i->second.first;
    for (auto& k : ts) tris.at(k).first = 0;
  }
  for (auto& [key, e] : quads)
    if (e.first == 1) out.quads.push_back(e.second);
  for (auto& [key, e] : tris)
    if (e.first == 1) out.tris.push_back(e.second);
  return out;
}

}  // namespace hexloom::volmesh

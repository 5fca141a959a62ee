// `volume <v> scheme tetmesh` and `surface <ids> scheme trimesh`: TET4 inside the volume's triangulated surface mesh,
// by Netgen (fill::tetrahedralize keeps the surface triangles as given), so that the tets share their boundary nodes
// with the meshes of the neighbouring volumes; the surfaces not meshed yet are triangulated first (their quad mesh,
// every quad split along its shorter diagonal), surfaces a hex neighbour quad-meshed are split the same way for the
// tet mesher only (their quads stay).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/fill/tets.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/volmesh/tri_tet.hpp"
#include "named_schemes.hpp"

namespace hexloom::volmesh {

std::array<Tri, 2> split_quad(const ModelMesh& mesh, const Quad& q) {
  const double d02 = distance(mesh.position(q[0]), mesh.position(q[2]));
  const double d13 = distance(mesh.position(q[1]), mesh.position(q[3]));
  if (d02 <= d13) return {Tri{q[0], q[1], q[2]}, Tri{q[0], q[2], q[3]}};
  return {Tri{q[1], q[2], q[3]}, Tri{q[1], q[3], q[0]}};
}

double tet_shape(const std::array<Vec3, 4>& x) {
  const double v = dot(cross(x[1] - x[0], x[2] - x[0]), x[3] - x[0]) / 6.0;
  double l2 = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) l2 += dot(x[static_cast<std::size_t>(b)] - x[static_cast<std::size_t>(a)],
                                             x[static_cast<std::size_t>(b)] - x[static_cast<std::size_t>(a)]);
  if (l2 <= 0) return 0;
  const double q = 12.0 * std::pow(3.0 * std::abs(v), 2.0 / 3.0) / l2;
  return v < 0 ? -q : q;
}

std::vector<TrimeshReport> trimesh_surfaces(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs,
                                            const std::vector<int>& surfaces) {
  std::vector<int> todo;
  for (int f : surfaces) {
    if (!model.exists(geom::EntityType::Surface, f)) throw GeometryError(fmt::format("surface {} does not exist", f));
    if (!mesh.is_meshed(GeomRef::surface(f)) && std::find(todo.begin(), todo.end(), f) == todo.end()) todo.push_back(f);
  }
  surfmesh::mesh_surfaces(model, mesh, specs, todo);
  std::vector<TrimeshReport> out;
  for (int f : todo) {
    auto it = mesh.surface_quads.find(f);
    if (it == mesh.surface_quads.end()) continue;
    std::vector<Tri> tris;
    tris.reserve(2 * it->second.size());
    for (const Quad& q : it->second)
      for (const Tri& t : split_quad(mesh, q)) tris.push_back(t);
    out.push_back({f, tris.size(), it->second.size()});
    mesh.surface_quads.erase(it);
    mesh.surface_tris[f] = std::move(tris);
  }
  return out;
}

namespace detail {

NamedSchemeResult tetmesh_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v) {
  NamedSchemeResult r;
  for (const TrimeshReport& t : trimesh_surfaces(model, mesh, specs, model.volume_surfaces(v)))
    r.messages.push_back(fmt::format("surface {}: trimesh, {} triangles ({} quads split)", t.surface, t.tris, t.quads_split));
  // the closed outward triangle surface of the volume
  fill::TriSurface s;
  std::vector<NodeId> l2g;
  std::unordered_map<std::uint32_t, std::uint32_t> g2l;
  auto local = [&](NodeId g) {
    auto [it, ins] = g2l.try_emplace(g.v, static_cast<std::uint32_t>(s.points.size()));
    if (ins) {
      s.points.push_back(mesh.position(g));
      l2g.push_back(g);
    }
    return it->second;
  };
  std::size_t split = 0;
  for (int f : model.volume_surfaces(v)) {
    const bool flip = model.surface_sense(f, v) < 0;
    auto add = [&](const Tri& t) {
      std::array<std::uint32_t, 3> l{local(t[0]), local(t[1]), local(t[2])};
      if (flip) std::swap(l[1], l[2]);
      s.triangles.push_back(l);
    };
    if (auto it = mesh.surface_tris.find(f); it != mesh.surface_tris.end()) {
      for (const Tri& t : it->second) add(t);
    } else if (auto iq = mesh.surface_quads.find(f); iq != mesh.surface_quads.end()) {
      for (const Quad& q : iq->second)
        for (const Tri& t : split_quad(mesh, q)) add(t);
      ++split;
    } else {
      throw MeshError(fmt::format("volume {}: surface {} has no mesh for the tet mesher", v, f));
    }
  }
  if (const std::string why = fill::check_tri_surface(s); !why.empty())
    throw MeshError(fmt::format("volume {}: its triangulated surface mesh is not closed and oriented ({}); no tet mesh", v,
                                why));
  fill::TetMesh tm;
  try {
    tm = fill::tetrahedralize(s);
  } catch (const MeshError& e) {
    throw MeshError(fmt::format("volume {}: scheme tetmesh: {}", v, e.what()));
  }
  for (std::size_t i = s.points.size(); i < tm.points.size(); ++i) l2g.push_back(mesh.add_node(tm.points[i], GeomRef::volume(v)));
  std::vector<Tet>& tets = mesh.volume_tets[v];
  tets.clear();
  double min_q = 1, sum_q = 0;
  for (const auto& t : tm.tets) {
    Tet g{l2g[t[0]], l2g[t[1]], l2g[t[2]], l2g[t[3]]};
    const double q = tet_shape({tm.points[t[0]], tm.points[t[1]], tm.points[t[2]], tm.points[t[3]]});
    min_q = std::min(min_q, q);
    sum_q += q;
    tets.push_back(g);
  }
  r.tets = tets.size();
  r.min_tet_shape = tets.empty() ? 0 : min_q;
  r.mean_tet_shape = tets.empty() ? 0 : sum_q / static_cast<double>(tets.size());
  r.method = split ? fmt::format("tetmesh (Netgen), {} quad-meshed surface{} split into triangles", split, split == 1 ? "" : "s")
                   : std::string("tetmesh (Netgen)");
  return r;
}

}  // namespace detail
}  // namespace hexloom::volmesh

#include "hexloom/volmesh/model_hexes.hpp"

#include <fmt/format.h>

#include <unordered_map>

#include "hexloom/core/error.hpp"

namespace hexloom::volmesh {

HexMesh volumes_hex_mesh(const ModelMesh& mesh, const std::vector<int>& volumes, std::vector<NodeId>& l2g) {
  HexMesh m;
  l2g.clear();
  std::unordered_map<std::uint32_t, NodeId> g2l;
  auto local = [&](NodeId g) {
    auto [i, ins] = g2l.try_emplace(g.v, NodeId());
    if (ins) {
      i->second = m.add_node(mesh.position(g), mesh.node_owner(g));
      l2g.push_back(g);
    }
    return i->second;
  };
  for (int v : volumes) {
    auto it = mesh.volume_hexes.find(v);
    if (it == mesh.volume_hexes.end()) {
      if (mesh.volume_tets.count(v))
        throw MeshError(fmt::format("volume {} is meshed with tets (scheme tetmesh); this takes hex meshes", v));
      throw MeshError(fmt::format("volume {} is not meshed", v));
    }
    for (const Hex& h : it->second) {
      Hex l;
      for (int k = 0; k < 8; ++k) l[k] = local(h[k]);
      m.add_hex(l, GeomRef::volume(v));
    }
  }
  return m;
}

HexMesh volume_hex_mesh(const ModelMesh& mesh, int volume, std::vector<NodeId>& l2g) {
  return volumes_hex_mesh(mesh, {volume}, l2g);
}

void store_positions(ModelMesh& mesh, const HexMesh& m, const std::vector<NodeId>& l2g) {
  for (NodeId n : id_range<NodeId>(m.num_nodes())) mesh.set_position(l2g[n.idx()], m.position(n));
}

std::vector<NodeId> store_volume(ModelMesh& mesh, int volume, const HexMesh& m, std::vector<NodeId> l2g) {
  // nodes beyond the known ones are new interior nodes of the volume
  if (m.num_nodes() > l2g.size()) {
    mesh.reserve_more_nodes(m.num_nodes() - l2g.size());
    l2g.reserve(m.num_nodes());
  }
  for (std::size_t i = l2g.size(); i < m.num_nodes(); ++i)
    l2g.push_back(mesh.add_node(m.position(NodeId(i)), GeomRef::volume(volume)));
  store_positions(mesh, m, l2g);
  std::vector<Hex>& out = mesh.volume_hexes[volume];
  out.clear();
  out.reserve(m.num_hexes());
  for (const Hex& h : m.hexes()) {
    Hex g;
    for (int k = 0; k < 8; ++k) g[k] = l2g[h[k].idx()];
    out.push_back(g);
  }
  return l2g;
}

void delete_unused_curve_meshes(const geom::Model& model, ModelMesh& mesh, const std::set<int>& curves) {
  for (int c : curves) {
    bool used = false;
    for (int f : model.curve_surfaces(c)) used |= mesh.is_meshed(GeomRef::surface(f));
    if (!used) mesh.delete_mesh(GeomRef::curve(c));
  }
}

}  // namespace hexloom::volmesh

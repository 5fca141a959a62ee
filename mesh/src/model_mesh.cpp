#include "hexloom/mesh/model_mesh.hpp"

#include <algorithm>
#include <unordered_map>

namespace hexloom {

NodeId ModelMesh::add_node(const Vec3& p, GeomRef owner) {
  owner_.push_back(owner);
  return pos_.push_back(p);
}

bool ModelMesh::is_meshed(GeomRef g) const {
  switch (g.dim) {
    case 0: return vertex_node.count(g.id) != 0;
    case 1: return curve_nodes.count(g.id) != 0;
    case 2: return surface_quads.count(g.id) != 0 || surface_tris.count(g.id) != 0;
    case 3: return volume_hexes.count(g.id) != 0 || volume_tets.count(g.id) != 0;
    default: return false;
  }
}

void ModelMesh::delete_mesh(GeomRef g) {
  switch (g.dim) {
    case 0: vertex_node.erase(g.id); break;
    case 1: curve_nodes.erase(g.id); break;
    case 2: surface_quads.erase(g.id); surface_tris.erase(g.id); break;
    case 3: volume_hexes.erase(g.id); volume_tets.erase(g.id); break;
    default: break;
  }
}

void ModelMesh::clear() {
  vertex_node.clear();
  curve_nodes.clear();
  surface_quads.clear();
  volume_hexes.clear();
  surface_tris.clear();
  volume_tets.clear();
  pos_.clear();
  owner_.clear();
}

QuadMesh ModelMesh::extract_quads(const std::vector<std::pair<int, bool>>& surfaces,
                                  std::vector<NodeId>& local_to_global) const {
  QuadMesh qm;
  local_to_global.clear();
  std::unordered_map<std::uint32_t, NodeId> g2l;
  auto local = [&](NodeId g) {
    auto [it, ins] = g2l.try_emplace(g.v, NodeId());
    if (ins) {
      it->second = qm.add_node(pos_[g], owner_[g]);
      local_to_global.push_back(g);
    }
    return it->second;
  };
  for (auto [s, flip] : surfaces) {
    auto it = surface_quads.find(s);
    if (it == surface_quads.end()) continue;
    for (const Quad& q : it->second) {
      Quad l{local(q[0]), local(q[1]), local(q[2]), local(q[3])};
      if (flip) std::swap(l[1], l[3]);
      qm.add_quad(l, GeomRef::surface(s));
    }
  }
  return qm;
}

std::vector<NodeId> ModelMesh::nodes_of(GeomRef g) const {
  std::vector<NodeId> out;
  switch (g.dim) {
    case 0:
      if (auto it = vertex_node.find(g.id); it != vertex_node.end()) out.push_back(it->second);
      break;
    case 1:
      if (auto it = curve_nodes.find(g.id); it != curve_nodes.end()) out = it->second;
      break;
    case 2:
      if (auto it = surface_quads.find(g.id); it != surface_quads.end())
        for (const Quad& q : it->second) out.insert(out.end(), q.begin(), q.end());
      if (auto it = surface_tris.find(g.id); it != surface_tris.end())
        for (const Tri& t : it->second) out.insert(out.end(), t.begin(), t.end());
      break;
    case 3:
      if (auto it = volume_hexes.find(g.id); it != volume_hexes.end())
        for (const Hex& h : it->second) out.insert(out.end(), h.begin(), h.end());
      if (auto it = volume_tets.find(g.id); it != volume_tets.end())
        for (const Tet& t : it->second) out.insert(out.end(), t.begin(), t.end());
      break;
    default: break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hexloom

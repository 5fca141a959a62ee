#pragma once
/// @file model_mesh.hpp
/// The mesh of a whole model: one node pool shared by every geometry entity, so that meshes of
/// adjacent (merged) entities conform. Vertex, curve, surface and volume meshes refer to pool nodes.
#include <map>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom {

/// A linear tetrahedron (Exodus TETRA4 node order; positive volume: (b-a)x(c-a).(d-a) > 0).
using Tet = std::array<NodeId, 4>;
/// A linear triangle (Exodus TRI3), counter-clockwise about its outward normal.
using Tri = std::array<NodeId, 3>;

class ModelMesh {
 public:
  NodeId add_node(const Vec3& p, GeomRef owner);
  /// Room for `extra` more nodes (a million-node volume: no regrowth of the node arrays). Only when that at least
  /// doubles the node count (many small volumes keep the vectors' geometric growth).
  void reserve_more_nodes(std::size_t extra) {
    if (extra < pos_.size()) return;
    pos_.reserve(pos_.size() + extra);
    owner_.reserve(owner_.size() + extra);
  }
  [[nodiscard]] const Vec3& position(NodeId n) const { return pos_[n]; }
  void set_position(NodeId n, const Vec3& p) { pos_[n] = p; }
  [[nodiscard]] GeomRef node_owner(NodeId n) const { return owner_[n]; }
  [[nodiscard]] std::size_t num_nodes() const { return pos_.size(); }

  // Per-entity meshes. Curve nodes are ordered from the curve's start vertex to its end vertex,
  // both end nodes included.
  std::map<int, NodeId> vertex_node;
  std::map<int, std::vector<NodeId>> curve_nodes;
  std::map<int, std::vector<Quad>> surface_quads;  ///< oriented along the surface's outward normal
  std::map<int, std::vector<Hex>> volume_hexes;
  /// Triangles of surfaces meshed with `scheme trimesh` (or by a tet-meshed volume), oriented like surface_quads.
  std::map<int, std::vector<Tri>> surface_tris;
  /// Tetrahedra of volumes meshed with `scheme tetmesh`.
  std::map<int, std::vector<Tet>> volume_tets;

  [[nodiscard]] bool is_meshed(GeomRef g) const;
  /// Drop the mesh of one entity (not of its children).
  void delete_mesh(GeomRef g);
  /// Drop everything, nodes included.
  void clear();

  /// Gather quads of several surfaces into a QuadMesh with local ids. Each entry of `flip`
  /// reverses that surface's quads (used when a volume sees a surface from its back side).
  /// @param[out] local_to_global  global node id of each local node.
  QuadMesh extract_quads(const std::vector<std::pair<int, bool>>& surfaces,
                         std::vector<NodeId>& local_to_global) const;

  /// Global nodes of a set of geometry entities' meshes (sorted, unique).
  [[nodiscard]] std::vector<NodeId> nodes_of(GeomRef g) const;

 private:
  IdVector<NodeId, Vec3> pos_;
  IdVector<NodeId, GeomRef> owner_;
};

}  // namespace hexloom

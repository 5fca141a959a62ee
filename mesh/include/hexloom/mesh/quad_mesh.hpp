#pragma once
/// @file quad_mesh.hpp
/// All-quad surface mesh: nodes with positions and owners, quads with owning surface, edge adjacency.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "hexloom/core/ids.hpp"
#include "hexloom/core/vec3.hpp"
#include "hexloom/mesh/geom_ref.hpp"

namespace hexloom {

using Quad = std::array<NodeId, 4>;

/// A quad surface mesh. Quads are counter-clockwise about their outward normal.
class QuadMesh {
 public:
  /// Add a node. @return its id.
  NodeId add_node(const Vec3& p, GeomRef owner = {});
  /// Add a quad of 4 existing distinct nodes. @return its id. Throws MeshError on bad input.
  QuadId add_quad(const Quad& q, GeomRef owner = {});

  [[nodiscard]] std::size_t num_nodes() const { return pos_.size(); }
  [[nodiscard]] std::size_t num_quads() const { return quads_.size(); }
  [[nodiscard]] const Vec3& position(NodeId n) const { return pos_[n]; }
  void set_position(NodeId n, const Vec3& p) { pos_[n] = p; }
  [[nodiscard]] GeomRef node_owner(NodeId n) const { return node_owner_[n]; }
  void set_node_owner(NodeId n, GeomRef g) { node_owner_[n] = g; }
  [[nodiscard]] const Quad& quad(QuadId q) const { return quads_[q]; }
  [[nodiscard]] GeomRef quad_owner(QuadId q) const { return quad_owner_[q]; }
  [[nodiscard]] const IdVector<NodeId, Vec3>& positions() const { return pos_; }
  [[nodiscard]] const IdVector<QuadId, Quad>& quads() const { return quads_; }

  /// Edge adjacency (built lazily, invalidated by add_quad).
  struct Edge { NodeId a, b; };  ///< a < b
  [[nodiscard]] std::size_t num_edges() const;
  [[nodiscard]] const Edge& edge(EdgeId e) const;
  /// Edge k of quad q (between quad nodes k and k+1).
  [[nodiscard]] EdgeId quad_edge(QuadId q, int k) const;
  /// Quads using edge e (1 on an open boundary, 2 on a closed surface, more if non-manifold).
  [[nodiscard]] std::span<const QuadId> edge_quads(EdgeId e) const;
  /// Quads using node n.
  [[nodiscard]] std::span<const QuadId> node_quads(NodeId n) const;
  /// Edge between two nodes, invalid if none.
  [[nodiscard]] EdgeId find_edge(NodeId a, NodeId b) const;

  /// @return true when every edge is in exactly two quads.
  [[nodiscard]] bool is_closed() const;
  /// Bounding box of all nodes.
  [[nodiscard]] BBox bbox() const;

 private:
  void build_adjacency() const;
  IdVector<NodeId, Vec3> pos_;
  IdVector<NodeId, GeomRef> node_owner_;
  IdVector<QuadId, Quad> quads_;
  IdVector<QuadId, GeomRef> quad_owner_;
  // lazily built adjacency
  mutable bool adj_valid_ = false;
  mutable std::vector<Edge> edges_;
  mutable std::vector<std::array<EdgeId, 4>> quad_edges_;
  mutable std::vector<std::uint32_t> edge_quad_off_, node_quad_off_;
  mutable std::vector<QuadId> edge_quad_, node_quad_;
};

/// Violations of a quad mesh: repeated nodes in a quad, inconsistent orientation across an edge,
/// edges in more than two quads, open edges (when `require_closed`). Empty when valid.
std::vector<std::string> check_valid(const QuadMesh& m, bool require_closed = false);

}  // namespace hexloom

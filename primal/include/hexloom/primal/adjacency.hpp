#pragma once
/// @file adjacency.hpp
/// Flat (CSR) adjacency of a hex mesh used by the smoothers: node -> (hex, local corner) uses,
/// node -> edge neighbours, and the boundary-node flags. Built once in O(n); no maps in the hot loops.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::primal {

/// One use of a node by a hex: the hex and the node's local index 0..7 in it.
struct NodeUse {
  std::uint32_t hex = 0;
  std::uint8_t local = 0;
};

/// CSR adjacency of a HexMesh (snapshot: rebuild after adding hexes).
class MeshAdjacency {
 public:
  /// Build from the connectivity of `m`. O(#hexes). `faces`: the face matching of `m` when the caller has it
  /// (else it is computed here); it is kept (faces()).
  explicit MeshAdjacency(const HexMesh& m, std::shared_ptr<const FaceMatching> faces = nullptr);

  [[nodiscard]] std::size_t num_nodes() const { return use_off_.size() - 1; }
  /// Hexes (with local corner index) around node n.
  [[nodiscard]] std::span<const NodeUse> uses(NodeId n) const {
    return {uses_.data() + use_off_[n.idx()], uses_.data() + use_off_[n.idx() + 1]};
  }
  /// Nodes joined to n by a hex edge (sorted, unique).
  [[nodiscard]] std::span<const NodeId> neighbors(NodeId n) const {
    return {nbrs_.data() + nbr_off_[n.idx()], nbrs_.data() + nbr_off_[n.idx() + 1]};
  }
  /// True when n lies on a boundary face (a face of exactly one hex).
  [[nodiscard]] bool on_boundary(NodeId n) const { return boundary_[n.idx()] != 0; }
  /// Boundary faces of the mesh (outward), as computed at construction.
  [[nodiscard]] const std::vector<HexFace>& boundary_faces() const { return bfaces_; }
  /// The face matching of the mesh at construction (shared: valid while the connectivity does not change).
  [[nodiscard]] const std::shared_ptr<const FaceMatching>& faces() const { return faces_; }

 private:
  std::vector<std::uint32_t> use_off_, nbr_off_;
  std::vector<NodeUse> uses_;
  std::vector<NodeId> nbrs_;
  std::vector<std::uint8_t> boundary_;
  std::vector<HexFace> bfaces_;
  std::shared_ptr<const FaceMatching> faces_;
};

}  // namespace hexloom::primal

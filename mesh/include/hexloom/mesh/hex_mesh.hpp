#pragma once
/// @file hex_mesh.hpp
/// All-hex volume mesh with node order of hexloom::hexdesc (= Exodus HEX8).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/ids.hpp"
#include "hexloom/core/vec3.hpp"
#include "hexloom/mesh/geom_ref.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom {

using Hex = std::array<NodeId, 8>;

/// A face of a hex: the hex and its local face index (0..5, Exodus side - 1).
struct HexFace {
  HexId hex;
  int face = -1;
};

class HexMesh {
 public:
  NodeId add_node(const Vec3& p, GeomRef owner = {});
  /// Add a hex of 8 distinct existing nodes (hexdesc order). Throws MeshError on bad input.
  HexId add_hex(const Hex& h, GeomRef owner = {});
  /// Room for `nodes` nodes and `hexes` hexes in all (no regrowth while they are added).
  void reserve(std::size_t nodes, std::size_t hexes);

  [[nodiscard]] std::size_t num_nodes() const { return pos_.size(); }
  [[nodiscard]] std::size_t num_hexes() const { return hexes_.size(); }
  [[nodiscard]] const Vec3& position(NodeId n) const { return pos_[n]; }
  void set_position(NodeId n, const Vec3& p) { pos_[n] = p; }
  [[nodiscard]] GeomRef node_owner(NodeId n) const { return node_owner_[n]; }
  void set_node_owner(NodeId n, GeomRef g) { node_owner_[n] = g; }
  [[nodiscard]] const Hex& hex(HexId h) const { return hexes_[h]; }
  [[nodiscard]] GeomRef hex_owner(HexId h) const { return hex_owner_[h]; }
  [[nodiscard]] const IdVector<NodeId, Vec3>& positions() const { return pos_; }
  IdVector<NodeId, Vec3>& positions() { return pos_; }
  [[nodiscard]] const IdVector<HexId, Hex>& hexes() const { return hexes_; }
  /// Node ids of face f of hex h, outward.
  [[nodiscard]] Quad face_nodes(HexId h, int f) const;
  /// Faces that belong to exactly one hex (the boundary), outward.
  [[nodiscard]] std::vector<HexFace> boundary_faces() const;
  /// Hexes around each node (CSR), built on call.
  void node_hexes(std::vector<std::uint32_t>& offsets, std::vector<HexId>& hexes) const;
  [[nodiscard]] BBox bbox() const;

 private:
  IdVector<NodeId, Vec3> pos_;
  IdVector<NodeId, GeomRef> node_owner_;
  IdVector<HexId, Hex> hexes_;
  IdVector<HexId, GeomRef> hex_owner_;
};

/// Face-to-face adjacency of a hex mesh, indexed by hex * 6 + local face.
struct FaceMatching {
  std::vector<HexFace> neighbour;  ///< the other hex face with the same nodes (invalid hex on the boundary)
  std::vector<std::uint8_t> uses;  ///< number of hex faces with these nodes (1 boundary, 2 interior, more is invalid)
};
/// Match hex faces by node set in O(n) (faces bucketed by their smallest node).
FaceMatching match_faces(const HexMesh& m);
/// The face matching of `m`: `given` when it has one entry per face of m's hexes (a matching of m the caller kept),
/// else m's faces matched here and kept in `own`.
const FaceMatching& given_or_matched(const HexMesh& m, const FaceMatching* given, std::optional<FaceMatching>& own);
/// The faces used once in `fm` (the boundary of the mesh it matched), outward, in hex and face order.
std::vector<HexFace> boundary_faces(const FaceMatching& fm);

/// Violations: repeated nodes in a hex, a face in more than two hexes, an interior face used twice
/// with the same orientation, two hexes sharing more than one face, and (when `boundary` is given)
/// boundary faces that are not quads of `boundary` / quads of `boundary` not on the hex boundary.
/// Node order is compared as sets. With `require_owners`, every quad of `boundary` must be owned by a
/// surface (GeomRef dim 2) and every hex by a volume. Empty when valid.
/// `faces`: the face matching of `m` when the caller has it (else it is computed).
std::vector<std::string> check_valid(const HexMesh& m, const QuadMesh* boundary = nullptr, bool require_owners = false,
                                     const FaceMatching* faces = nullptr);

/// The boundary of a hex mesh as a quad mesh with the same node ids (hex mesh nodes copied in order).
QuadMesh boundary_quads(const HexMesh& m);

}  // namespace hexloom

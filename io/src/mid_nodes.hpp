#pragma once
// Internal to io: the higher-order nodes of one export (HEX20/27, QUAD8/9, SHELL8/9, BAR3), created once per mesh
// edge, quad face and hex, so that elements and blocks sharing an edge or face share its node.
//
// Placement on the geometry:
//   - an edge of a curve mesh (two consecutive curve nodes): the point of the curve halfway in arc length between
//     its two nodes (on a line, the chord's midpoint);
//   - another edge of a surface mesh: the chord's midpoint projected onto the surface (on a plane, not projected);
//   - a quad face of a surface mesh: the transfinite (Coons) centre of its corners and mid-edge nodes,
//     (sum of mid-edges) / 2 - (sum of corners) / 4, projected onto the surface;
//   - inside a volume: the chord's midpoint, the Coons centre of a face, and the Coons centre of a hex,
//     (sum of face centres) / 2 - (sum of mid-edges) / 4 + (sum of corners) / 8 (exact for straight-sided hexes).
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/mesh/face_key.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::io::detail {

class MidNodes {
 public:
  /// New nodes are appended to `ex.coords` and `ex.node_map` (global ids after the mesh's nodes).
  MidNodes(const ModelMesh& mesh, const geom::Model& model, ExodusModel& ex);

  /// 1-based file index of the node in the middle of edge a-b (created on the first call).
  std::int64_t edge(NodeId a, NodeId b);
  /// Centre node of a quad face (its mid-edge nodes are created too).
  std::int64_t face(const Quad& q);
  /// Centre node of a hex (its mid-edge and face nodes are created too).
  std::int64_t cell(const Hex& h);

  /// The nodes made so far (nullopt when the element types exported did not need it).
  [[nodiscard]] std::optional<std::int64_t> find_edge(NodeId a, NodeId b) const;
  [[nodiscard]] std::optional<std::int64_t> find_face(const Quad& q) const;
  [[nodiscard]] std::optional<std::int64_t> find_cell(const Hex& h) const;

 private:
  struct CurveEdge {
    int curve;
    double s0, s1;  ///< arc lengths of the two nodes from the curve's start (s0 for the smaller node id)
  };
  static std::uint64_t edge_key(NodeId a, NodeId b);
  static std::array<std::uint32_t, 8> cell_key(const Hex& h);
  std::int64_t add(const Vec3& p);
  bool straight(int curve);
  bool planar(int surface);
  [[nodiscard]] Vec3 pos(std::int64_t file_index) const { return ex_.coords[static_cast<std::size_t>(file_index - 1)]; }

  const ModelMesh& mesh_;
  const geom::Model& model_;
  ExodusModel& ex_;
  std::int64_t next_global_;
  std::unordered_map<std::uint64_t, CurveEdge> curve_edge_;
  std::unordered_map<std::uint64_t, int> surface_edge_;
  std::unordered_map<FaceKey, int, FaceKeyHash> surface_face_;
  std::unordered_map<int, bool> straight_, planar_;
  std::unordered_map<std::uint64_t, std::int64_t> edge_node_;
  std::unordered_map<FaceKey, std::int64_t, FaceKeyHash> face_node_;
  struct CellHash {
    std::size_t operator()(const std::array<std::uint32_t, 8>& k) const noexcept {
      std::size_t h = 1469598103934665603ull;
      for (auto v : k) h = (h ^ v) * 1099511628211ull;
      return h;
    }
  };
  std::unordered_map<std::array<std::uint32_t, 8>, std::int64_t, CellHash> cell_node_;
};

}  // namespace hexloom::io::detail

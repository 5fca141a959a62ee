#pragma once
/// @file placement.hpp
/// Initial positions of the interior nodes of a connectivity-only hex mesh (the weave output).
///
/// Nodes 0..k-1 are the boundary nodes at their final positions; the others are unplaced. Nodes one
/// edge away from the boundary are offset inward from the boundary nodes they touch (least-squares
/// front offset along the inward face normals, scaled by the local boundary edge length; Tautges,
/// Blacker & Mitchell 1996 leave this step open, smoothing-notes.md §5). Deeper nodes, ordered by
/// layer (graph distance to the boundary), are placed by a harmonic (graph-Laplacian) solve with the
/// first two layers fixed. Finally the interior is untangled and smoothed. Every step is built from
/// differences and averages of positions, so the result is independent of the frame (rotation,
/// translation, uniform scale) and deterministic.
#include <cstddef>
#include <memory>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/link_repair.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

struct PlacementOptions {
  double offset_scale = 1.0;  ///< layer-1 offset = offset_scale * mean boundary edge length at the node
  /// First remove node-link defects (connectivity no placement can make valid, link_repair.hpp) by local
  /// pillows; new nodes and hexes are appended, so nodes 0..k-1 stay the boundary.
  bool repair_links = true;
  bool smooth = true;         ///< untangle + shape-smooth the interior afterwards
  SmoothOptions smoothing;    ///< used when smooth (boundary nodes 0..k-1 are always fixed)
};

struct PlacementResult {
  std::size_t placed = 0;   ///< interior nodes given a position
  int max_layer = 0;        ///< deepest graph layer
  std::size_t unreachable = 0;  ///< nodes with no path to the boundary (left where they were)
  SmoothResult smoothing;   ///< what the final smoothing did (when enabled)
  LinkRepairResult links;   ///< what the link repair did (when enabled)
  /// The face matching of the placed mesh (its final connectivity, after any link repair), for the checks that
  /// follow (find_doublets, check_valid) while no hex is added.
  std::shared_ptr<const FaceMatching> faces;
};

/// Place nodes k..n-1 of `m`. @pre every node of a boundary face has an id < k.
/// Throws MeshError if a boundary-face node is not among the first k nodes.
PlacementResult place_interior_nodes(HexMesh& m, std::size_t k, const PlacementOptions& opt = {});

/// Graph layer of every node: 0 for nodes < k, else the edge distance to the nearest of them (-1 if none).
std::vector<int> node_layers(const HexMesh& m, std::size_t k);

}  // namespace hexloom::primal

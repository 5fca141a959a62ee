#pragma once
/// @file link_repair.hpp
/// Connectivity that no node placement can make valid, and its repair by local pillowing.
///
/// The link of a node v is the triangle complex of its hex corners: corner c of a hex at v is the triangle
/// of the three nodes joined to v by the corner's edges (oriented as the corner's columns). In an embedded
/// hex mesh the link of an interior node is a sphere and that of a boundary node a disk. Where it is not,
/// some directions around v are covered by two corners, so (with the boundary surface embedded and fixed,
/// which makes the covering degree 1 inside) at least one corner Jacobian is <= 0 whatever the positions:
/// - a link edge (a, b) in more than two triangles, or in two with the same orientation: two distinct faces
///   share the edges v-a and v-b (Mitchell & Tautges' face doublet, seen at v). The extreme case is a
///   "corner doublet", two hexes whose corners at v have the same three edges: their corner tets are the same
///   four points in opposite orders, so det A = -det B exactly;
/// - a link vertex w with two or more fans, one of them closed: the edge v-w is really several edges merged
///   (the hexes around it form several face-connected cycles);
/// - a link with several components, one of them closed;
/// and, beyond single links, two hexes that share nodes which are not a common edge or face of both.
/// Pillowing a shrink set S (pillow.hpp) replaces S's corners at v by a cone over their boundary, so it
/// removes such a defect when S holds the hexes of one of the faces of a face doublet, or one fan of a
/// merged edge; repair_link_defects() tries those shrink sets and keeps the one that removes most defects.
#include <cstddef>
#include <string>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/adjacency.hpp"

namespace hexloom::primal {

/// One node whose link is not a sphere (interior) or a disk (boundary).
struct LinkDefect {
  NodeId node;
  std::size_t over_shared_edges = 0;  ///< link edges in > 2 triangles or in 2 with the same orientation
  std::size_t pinched_vertices = 0;   ///< link vertices with several fans, one closed (merged mesh edges)
  std::size_t corner_doublets = 0;    ///< pairs of corners at the node with the same three edges
  bool split_link = false;            ///< several link components, one closed
  std::vector<HexId> hexes;           ///< the hexes with a corner at the node
};

struct LinkReport {
  std::vector<LinkDefect> defects;  ///< sorted by node id
  /// Hex pairs whose shared nodes are not a common edge or a common face of both (e.g. a face plus one more
  /// node): in an embedded mesh two cells meet in a node, an edge or a face, so one of them is inverted.
  std::vector<std::pair<HexId, HexId>> improper_pairs;
  [[nodiscard]] bool empty() const { return defects.empty() && improper_pairs.empty(); }
  /// "3 nodes with a non-manifold link (node 161: 3 face doublets, 1 merged edge; ...)", one-based nothing.
  [[nodiscard]] std::string to_string() const;
};

/// Nodes whose link shows that no placement can give every corner a positive Jacobian. O(#hexes).
LinkReport find_link_defects(const HexMesh& m);

struct LinkRepairOptions {
  int max_pillows = 24;  ///< at most this many local pillows
};

struct LinkRepairResult {
  std::size_t defects_before = 0, defects_after = 0;  ///< defects (link defects + improper hex pairs)
  std::size_t pillows = 0, new_hexes = 0, new_nodes = 0;
  std::vector<std::string> messages;  ///< one line per pillow
};

/// Remove link defects by local pillows (no smoothing: the caller places/smooths afterwards). Greedy: each
/// step tries the candidate shrink sets of every defect (the hexes of each face of a face doublet, each fan of
/// a merged edge, each link component, each hex of an improper pair) and keeps the pillow that lowers the
/// defect count most.
/// Node and hex ids are kept, new ones appended (so boundary nodes 0..k-1 stay first). check_valid(m) stays
/// empty; the boundary quads are unchanged.
LinkRepairResult repair_link_defects(HexMesh& m, const LinkRepairOptions& opt = {});
/// The same with m's adjacency already built (`adj` = MeshAdjacency(m), used for the first check only).
LinkRepairResult repair_link_defects(HexMesh& m, const MeshAdjacency& adj, const LinkRepairOptions& opt = {});

}  // namespace hexloom::primal

#pragma once
/// @file selection.hpp
/// What an entity list of a journal names once resolved: geometry entities, groups and mesh entities (nodes, mesh
/// edges, faces, tris, hexes), and the groups of a session (`group "bc" add node in surface 6`).
///
/// Mesh entities are kept by their nodes, not by their ids, so that a later mesh of another entity does not shift
/// them; their journal ids (`node 5`, `face 12`, `hex 7`) are numbered as hexloom numbers the mesh: a node's id is
/// its pool id + 1 (the Exodus node id), faces are counted over the surfaces in id order (the quads of each
/// surface in order), tris likewise over the trimeshed surfaces, hexes over the volumes in id order, mesh edges over the curves in id order.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::journal {

struct Selection {
  std::vector<std::pair<geom::EntityType, int>> geometry;  ///< in the order given, each once
  std::vector<int> groups;                                 ///< group ids
  std::vector<NodeId> nodes;
  std::vector<std::array<NodeId, 2>> edges;  ///< mesh edges on curves, from the curve's start side
  std::vector<Quad> faces;                   ///< oriented as on their surface
  std::vector<Hex> hexes;
  std::vector<Tri> tris;                     ///< triangles of trimeshed surfaces, oriented as on their surface
  [[nodiscard]] bool empty() const {
    return geometry.empty() && groups.empty() && nodes.empty() && edges.empty() && faces.empty() && hexes.empty() &&
           tris.empty();
  }
  /// Add what `other` holds and this does not (`add`); remove what `other` holds (`remove`).
  void add(const Selection& other);
  void remove(const Selection& other);
  /// Keep only what both hold.
  void intersect(const Selection& other);
};

/// `group "<name>" add ...`: a named, numbered collection of entities.
struct Group {
  int id = 0;
  std::string name;
  Selection members;
};

}  // namespace hexloom::journal

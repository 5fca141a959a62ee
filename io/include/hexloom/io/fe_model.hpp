#pragma once
#include <array>
/// @file fe_model.hpp
/// The finite-element model definitions of a session (blocks, node sets, side sets by geometry) and
/// their assembly with the model mesh into an ExodusModel.
#include <map>
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/mesh/geom_ref.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::io {

struct BlockDef {
  int id = 0;
  std::string name;
  std::string elem_type;          ///< empty: HEX8 for volumes, QUAD4 for surfaces, BAR2 for curves, SPHERE for
                                  ///< vertices and nodes (element_types.hpp)
  std::vector<GeomRef> entities;  ///< volumes, surfaces, curves or vertices (one dimension per block); may be empty
                                  ///< until entities are added (`block 1 element type hex20` first)
  /// Mesh elements given one by one (`block 1 add hex all in volume 1`, `block 2 add face in surface 3`): written
  /// after the entities' elements, each once. A block holds hexes (and volumes) or faces (and surfaces).
  std::vector<Hex> hexes;
  std::vector<Quad> faces;  ///< oriented as on their surface
  /// Nodes given one by one (`block 3 node 12 14`, `block 3 node in vertex 2`): one SPHERE (point) element each,
  /// written after the vertices' nodes, each node once. A block holds vertices and nodes or none of them.
  std::vector<NodeId> nodes;

  /// The dimension of what the block holds: its entities', else 3 for hexes, 2 for faces, 0 for nodes given one by
  /// one; -1 when it holds nothing yet.
  [[nodiscard]] int held_dim() const {
    if (!entities.empty()) return entities.front().dim;
    return !hexes.empty() ? 3 : !faces.empty() ? 2 : !nodes.empty() ? 0 : -1;
  }
};

struct SetDef {
  int id = 0;
  std::string name;
  std::vector<GeomRef> entities;
  /// Mesh entities given one by one: nodes of a node set (`nodeset 1 node in surface 6`), faces of a side set
  /// (`sideset 2 face in surface 3`; oriented as on their surface, the side is taken from the hex that face points
  /// out of, else from the other hex).
  std::vector<NodeId> nodes;
  std::vector<Quad> faces;
  /// Mesh edges given one by one (side sets: every exported quad or shell side on each; the journal gives the edges
  /// of a composite curve that lie on one of its member curves).
  std::vector<std::array<NodeId, 2>> edges;
};

struct FeModel {
  std::map<int, BlockDef> blocks;
  std::map<int, SetDef> node_sets;
  std::map<int, SetDef> side_sets;
  /// `set duplicate block elements on|off`: off (the default, as in CUBIT) moves an entity put in a second block
  /// out of the first; on lets it be in both (its elements are written once per block, sharing their nodes).
  bool duplicate_block_elements = false;
  void clear() { blocks.clear(); node_sets.clear(); side_sets.clear(); }
};

/// Build the Exodus model.
///
/// Blocks: the user's blocks that hold entities (a block without entities is left out, with a warning); without
/// any, one block per meshed volume (id = volume id) or, if no volume is meshed or `dimension` is 2, one per meshed
/// surface; such a default block takes the element type and name of a user block of its id that has no entities.
/// Higher-order element types (element_types.hpp) get their mid-edge, mid-face and centre nodes once per mesh edge,
/// face and hex, placed on the geometry (mid_nodes.hpp); node sets include the higher-order nodes on their entities.
/// Blocks of vertices and nodes are point elements (SPHERE, one node each: the vertex's node, each node given one by
/// one), sharing their nodes with the other blocks; they have no sides.
/// Side sets: surfaces give the faces of the hexes of the volume the surface normal points away from (or, without a
/// hex, the front side 1 of a shell on the surface); curves give the
/// edges of the exported quads and shells on the curve (every adjacent one; QUAD sides 1-4, SHELL sides 3-6).
/// `dimension` 2 writes x and y only: surface and curve blocks of a mesh in a plane z = constant, each quad
/// counter-clockwise in the xy plane.
///
/// Throws ExodusError when a block or set refers to an entity without mesh (or a node no longer in the mesh), a block's element type does not fit
/// its entities, a side set entity has no adjacent exported element (a curve next to hexes only: edges of hex faces
/// are not side sets in 3-D), or a 2-D export has volumes or is not flat.
ExodusModel assemble_exodus(const ModelMesh& mesh, const geom::Model& model, const FeModel& fe, int dimension,
                            const std::string& title);

}  // namespace hexloom::io

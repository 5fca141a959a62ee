#pragma once
/// @file model_hexes.hpp
/// A volume's part of the ModelMesh as a HexMesh with local node ids, and back.
#include <set>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::volmesh {

/// The hexes of meshed volumes as one HexMesh with local node ids (shared nodes once); l2g maps them back.
/// @throw MeshError naming a volume that is not meshed.
HexMesh volumes_hex_mesh(const ModelMesh& mesh, const std::vector<int>& volumes, std::vector<NodeId>& l2g);
/// The hexes of one meshed volume (volumes_hex_mesh of {volume}).
HexMesh volume_hex_mesh(const ModelMesh& mesh, int volume, std::vector<NodeId>& l2g);
/// Copy the node positions of a local HexMesh back into the model mesh.
void store_positions(ModelMesh& mesh, const HexMesh& m, const std::vector<NodeId>& l2g);
/// Replace a volume's hexes by `m`; nodes 0..l2g.size()-1 of `m` are the global nodes l2g, the rest are added as
/// new interior nodes of the volume. @return the global node of every node of `m`.
std::vector<NodeId> store_volume(ModelMesh& mesh, int volume, const HexMesh& m, std::vector<NodeId> l2g);
/// Delete the meshes of the given curves that no meshed surface uses any more.
void delete_unused_curve_meshes(const geom::Model& model, ModelMesh& mesh, const std::set<int>& curves);

}  // namespace hexloom::volmesh

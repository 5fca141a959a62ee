#pragma once
// Internal: moving a volume's part of the model mesh into a HexMesh and back.
#include <set>
#include <vector>

#include "hexloom/journal/session.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::journal::detail {

/// The hexes of a meshed volume as a HexMesh with local node ids; l2g maps them back.
HexMesh volume_hex_mesh(const Session& s, int volume, std::vector<NodeId>& l2g);
/// The hexes of several meshed volumes as one HexMesh (shared nodes once).
HexMesh volumes_hex_mesh(const Session& s, const std::vector<int>& volumes, std::vector<NodeId>& l2g);
/// Copy node positions of a local HexMesh back into the model mesh.
void store_positions(Session& s, const HexMesh& m, const std::vector<NodeId>& l2g);
/// Replace a volume's hexes by `m`; nodes 0..l2g.size()-1 of `m` are the global nodes l2g, the rest are
/// added as new interior nodes of the volume.
void store_volume(Session& s, int volume, const HexMesh& m, std::vector<NodeId> l2g);
/// Delete the meshes of the given curves that no meshed surface uses any more.
void delete_unused_curve_meshes(Session& s, const std::set<int>& curves);
/// Mesh volumes with their schemes (surfaces first). Prints a summary line per volume.
void mesh_volumes(Session& s, const std::vector<int>& volumes);

}  // namespace hexloom::journal::detail

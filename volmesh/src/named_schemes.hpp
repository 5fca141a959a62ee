#pragma once
// Internal to volmesh: the schemes users name (`volume <v> scheme tetprimitive|sphere|submap|polyhedron|tetmesh`).
// mesh_volumes.cpp calls mesh_named_scheme() from one dispatch hook and keeps the result as it keeps its own
// schemes' hexes (check_valid against the boundary, inversion check, store_volume, summary line).
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"
#include "hexloom/volmesh/volume_scheme.hpp"

namespace hexloom::volmesh::detail {

/// True for the schemes mesh_named_scheme() makes.
bool is_named_scheme(VolumeScheme s);

/// What a named scheme made.
struct NamedSchemeResult {
  /// Hex schemes: the hexes (nodes 0..boundary.num_nodes()-1 are `boundary`'s nodes, interior nodes follow), the
  /// volume's closed outward surface mesh and the ModelMesh node of each boundary node (volume_boundary_quads).
  HexMesh hexes;
  QuadMesh boundary;
  std::vector<NodeId> l2g;
  /// Tetmesh: the tets made (already stored in ModelMesh::volume_tets), their min and mean shape (mean ratio).
  std::size_t tets = 0;
  double min_tet_shape = 0, mean_tet_shape = 0;
  std::string method;  ///< "tetprimitive 4 x 2^3", "sphere: core 4^3, 6 layers", "tetmesh (Netgen)"
  std::vector<std::string> messages;
};

/// Mesh volume `v` (not meshed yet) with scheme `s`: its curves and surfaces first (those already meshed are used as
/// they are, so that neighbours conform), then the hexes or tets. @throw MeshError naming the volume and what is
/// wrong (the surfaces meshed by the call are kept, as for the other schemes).
NamedSchemeResult mesh_named_scheme(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v,
                                    VolumeScheme s, const SchemeOptions& options);

/// Whether surfaces a and b of volume v are whole spheres with one centre, as scheme sphere needs them for a hollow
/// sphere (scheme auto asks the same question before choosing it).
bool concentric_whole_spheres(const geom::Model& model, int v, int a, int b);

// The schemes (one file each).
NamedSchemeResult tetprimitive_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs,
                                      int v);
NamedSchemeResult sphere_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v,
                                const SchemeOptions& options);
NamedSchemeResult submap_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v);
NamedSchemeResult tetmesh_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v);
/// A whole torus (scheme_torus.cpp; chosen by scheme auto, see is_whole_torus): an O-grid of its tube revolved.
bool is_whole_torus(const geom::Model& model, int v);
NamedSchemeResult torus_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v);

/// Start a hex scheme's result: r.boundary and r.l2g from the volume's meshed surfaces (volume_boundary_quads), the
/// boundary nodes as the first nodes of r.hexes. @return the local node of each boundary ModelMesh node (by id).
std::unordered_map<std::uint32_t, NodeId> start_from_boundary(const geom::Model& model, const ModelMesh& mesh, int v,
                                                              NamedSchemeResult& r);

/// The mesh size for a volume: its size, else its interval count over the mean curve length, else the default or
/// automatic size (as the curve mesher sizes curves).
double volume_mesh_size(const geom::Model& model, const surfmesh::MeshSpecs& specs, int v);

}  // namespace hexloom::volmesh::detail

#pragma once
/// @file surface_mesher.hpp
/// Entry points of the surface-meshing layer: `mesh surface <ids>` and the surface part of
/// `mesh volume <ids>`. Curves are meshed first (after interval matching over every surface at once),
/// then each surface with its scheme. Results go into a ModelMesh: curve nodes are shared by every
/// surface of the curve and a surface mesh by every volume of the surface, so meshes conform.
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"

namespace hexloom::surfmesh {

/// Mesh every listed surface that is not meshed yet, and the unmeshed curves they need.
/// Schemes come from `specs.surfaces` (Auto if absent); Auto surfaces whose mapping constraints
/// conflict with hard intervals fall back to Pave, as in CUBIT. A volume all of whose faces are meshed by
/// this call (or were meshed before) gets the even quad count of mesh_volume_surfaces.
/// @return one report per surface meshed by this call (already meshed surfaces are skipped).
/// @throw MeshError when intervals cannot be matched (naming surface and curves) or a scheme fails.
/// @throw GeometryError for unknown ids.
std::vector<SurfaceMeshReport> mesh_surfaces(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                                             const std::vector<int>& surfaces);

/// Mesh the boundary surfaces of the volumes, with the extra interval constraint that each volume's
/// closed surface mesh has an even number of quads (needed for a hex mesh; Mitchell 1996).
/// @post for each volume v, extract_quads over model.volume_surfaces(v) with flips from
///       surface_sense(s, v) < 0 is closed and outward.
std::vector<SurfaceMeshReport> mesh_volume_surfaces(const geom::Model& model, ModelMesh& mesh, const MeshSpecs& specs,
                                                    const std::vector<int>& volumes);

/// The scheme Auto would choose for a surface from its corners and loops (Map for one loop with 4
/// ends, Submap for a rectilinear loop, Pave otherwise). Vertex type overrides in `specs` are used.
Scheme auto_scheme(const geom::Model& model, const MeshSpecs& specs, int surface);

/// Closed quad mesh of a volume's boundary from an existing ModelMesh, oriented outward
/// (quads of surfaces seen from their back are flipped). @param[out] local_to_global node map.
QuadMesh volume_boundary_quads(const geom::Model& model, const ModelMesh& mesh, int volume,
                               std::vector<NodeId>& local_to_global);

/// True when no curve bounds the surface but its seams: a whole sphere, torus or ellipsoid (not a part of one).
bool bounded_by_seams_only(const geom::Model& model, int surface);

}  // namespace hexloom::surfmesh

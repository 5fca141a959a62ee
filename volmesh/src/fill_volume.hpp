#pragma once
// The whole-volume fill (fill::fill_by_tet_dicing) applied to a volume of the model: its surface and curve meshes
// become their diced refinement in the ModelMesh, the new boundary nodes go onto their curves and surfaces.
#include <string>
#include <vector>

#include "hexloom/fill/fill.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::volmesh {

/// Why the volume's surface mesh cannot be replaced by its diced refinement (empty when it can): a surface
/// shared with another meshed volume, or a curve used by a meshed surface of another volume.
std::string fill_blocker(const geom::Model& model, const ModelMesh& mesh, int volume);

struct VolumeFill {
  HexMesh hexes;  ///< nodes: the new `qm`'s nodes first (the old ones, then the new boundary nodes), interior after
  fill::FillReport report;
  std::size_t old_quads = 0;
};

/// Fill volume `volume` from its closed surface `qm` (local ids, `l2g` their ModelMesh nodes). On return `qm` is the
/// diced boundary and `l2g` maps its nodes (the new ones were added to `mesh` with their curve or surface owners and
/// put onto the geometry); the volume's surface and curve meshes in `mesh` are the diced ones.
/// @pre fill_blocker() is empty. @throw MeshError when the tet mesher refuses the surface.
VolumeFill fill_whole_volume(const geom::Model& model, ModelMesh& mesh, int volume, QuadMesh& qm,
                             std::vector<NodeId>& l2g, const fill::FillOptions& opts);

}  // namespace hexloom::volmesh

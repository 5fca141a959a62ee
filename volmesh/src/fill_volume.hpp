#pragma once
// The whole-volume fill (fill::fill_by_tet_dicing) applied to a volume of the model: its surface and curve meshes
// become their diced refinement in the ModelMesh, the new boundary nodes go onto their curves and surfaces.
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/fill/fill.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::volmesh {


struct VolumeFill {
  HexMesh hexes;  ///< nodes: the new `qm`'s nodes first (the old ones, then the new boundary nodes), interior after
  fill::FillReport report;
  std::size_t old_quads = 0;
};

/// What the fills of volumes that share surfaces or curves have in common, so that their diced boundaries conform:
/// the diagonal each shared quad was split along, the ModelMesh node of each diced edge's midpoint and triangle's
/// centroid, and the curves whose meshes were refined already. Keys are ModelMesh node ids (sorted).
struct SharedDicing {
  std::map<std::array<std::uint32_t, 4>, std::pair<std::uint32_t, std::uint32_t>> diagonal;
  std::map<std::pair<std::uint32_t, std::uint32_t>, NodeId> edge_mid;
  std::map<std::array<std::uint32_t, 3>, NodeId> centroid;
  std::set<int> refined_curves;
};

/// Fill volume `volume` from its closed surface `qm` (local ids, `l2g` their ModelMesh nodes). On return `qm` is the
/// diced boundary and `l2g` maps its nodes (the new ones were added to `mesh` with their curve or surface owners and
/// put onto the geometry); the volume's surface and curve meshes in `mesh` are the diced ones.
/// With `shared` (volumes filled together, one after the other): quads, edges and triangles a volume filled before
/// diced are diced alike and their nodes reused (and kept where that volume left them); the others are added to it.
/// @pre no other meshed volume uses the volume's surfaces or curves, except those filled with it through `shared`
/// (volmesh/src/mesh_volumes.cpp, fill_group). @throw MeshError when the tet mesher refuses the surface.
VolumeFill fill_whole_volume(const geom::Model& model, ModelMesh& mesh, int volume, QuadMesh& qm,
                             std::vector<NodeId>& l2g, const fill::FillOptions& opts,
                             SharedDicing* shared = nullptr);

}  // namespace hexloom::volmesh

#pragma once
/// @file mesh_edit.hpp
/// Changes to a finished mesh: uniform refinement (`refine volume|surface <ids> numsplit <n>`), node moves
/// (`node <ids> move`, `nodeset <id> move`) and the skin of volumes (`skin volume <ids> make group <id>`).
#include <cstddef>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::volmesh {

/// What refine() did.
struct RefineReport {
  int split = 2;  ///< each edge split into this many
  std::size_t hexes_before = 0, hexes_after = 0;
  std::size_t quads_before = 0, quads_after = 0;  ///< of the surfaces refined
  std::size_t curves = 0;
  double min_scaled_jacobian = 1;  ///< of the refined hexes (1 when there are none)
};

/// Split every hex of `volumes` into numsplit+1 cubed sub-hexes and every quad of their surfaces and of `surfaces`
/// into (numsplit+1)^2, with the curves' intervals multiplied by numsplit+1. New nodes on curves and surfaces are
/// projected onto the geometry; those inside faces and hexes are placed by transfinite interpolation. The result
/// conforms: refused (nothing changed) when a refined surface or curve is shared with a meshed volume or surface that
/// is not refined, when a volume has tets or a surface triangles, or when a refined hex comes out inverted.
/// @pre numsplit >= 1. @throw MeshError naming the entity and why.
RefineReport refine(const geom::Model& model, ModelMesh& mesh, const std::vector<int>& volumes,
                    const std::vector<int>& surfaces, int numsplit);

/// Move nodes by `delta` (nodes given once each). Refused (nothing moved) when a hex or tet using a moved node would
/// be inverted. @throw MeshError naming the element and its volume.
void move_nodes(ModelMesh& mesh, const std::vector<NodeId>& nodes, const Vec3& delta);

/// The boundary faces of the meshes of `volumes` taken together (faces used once): quads of hexes and triangles of
/// tets, outward; two boundary tris of tets that split one quad of a quad-meshed surface (tets next to hexes) count
/// as that quad, so the face between a hex volume and a tet volume is inside the skin of both. @throw MeshError naming a volume that is not meshed.
struct Skin {
  std::vector<Quad> quads;
  std::vector<Tri> tris;
};
Skin skin(const ModelMesh& mesh, const std::vector<int>& volumes);

}  // namespace hexloom::volmesh

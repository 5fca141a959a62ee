#pragma once
/// @file surface_crossings.hpp
/// Internal: quads of a volume's surface mesh that pass through one another in 3-D. Each face is meshed in its own
/// 2-D domain, where its quads are valid; two faces meeting at a sharp dihedral angle can still cross in space, e.g. a
/// coarse quad of a cylinder whose chord cuts inside the cylinder through a plane face that leaves the rim at 27
/// degrees (Gmsh's boolean demo simple4: the tet mesher refused that volume's surface as overlapping).
#include <array>
#include <cstddef>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::surfmesh::detail {

struct QuadCrossing {
  int surface_a = 0, surface_b = 0;
  std::size_t quad_a = 0, quad_b = 0;  ///< index in ModelMesh::surface_quads of each surface
  std::array<NodeId, 4> nodes_a{}, nodes_b{};
  Vec3 at;  ///< a point where they cross
};

/// Pairs of quads of volume `volume`'s meshed surfaces that cross: an edge of one of the four triangles of either
/// diagonal split of one quad passes through the interior of such a triangle of the other (so no split of the quads
/// into triangles, as the fill makes, can cross; quads sharing nodes are tested too), or two quads share two edges and
/// fold onto each other about the node between them (reported unless that node is a geometric vertex). At most `limit` pairs, found through a uniform
/// grid of the triangles' bounding boxes (cells of the mean edge length; a quad whose box would fill more than 4096
/// cells is tested against every quad instead).
/// `outside_grid`, when given, is set to the number of such large quads.
std::vector<QuadCrossing> volume_surface_crossings(const geom::Model& model, const ModelMesh& mesh, int volume,
                                                   std::size_t limit = 16, std::size_t* outside_grid = nullptr);

}  // namespace hexloom::surfmesh::detail

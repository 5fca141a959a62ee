#pragma once
/// @file quad_collapse.hpp
/// Internal: the diagonal collapse of one quad of a meshed (unstructured) face, which changes the face's
/// quad count by one without touching any curve mesh. mesh_volume_surfaces uses it to make a volume's
/// odd surface mesh even (surface_mesher.cpp, `make_volume_even`).
#include <cstddef>
#include <optional>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::surfmesh::detail {

/// One diagonal collapse: quad `quad` of the surface's mesh loses corners `diagonal` and `diagonal + 2`, which
/// merge into one node at `at` (the first keeps its id); the quad is removed.
struct QuadCollapse {
  int surface = 0;
  std::size_t quad = 0;  ///< index in ModelMesh::surface_quads[surface]
  int diagonal = 0;      ///< 0 or 1
  Vec3 at;               ///< the merged node: the midpoint of the two, projected on the surface
  double quality = 0;    ///< the lowest scaled Jacobian (about the surface normal) of the quads at the merged node
};

/// The collapse of one quad of `surface` whose result is the best (highest `quality`) among the valid ones:
/// both merged nodes are interior to the face (owned by it, so no curve mesh changes); afterwards every interior
/// node is in at least 3 quads and every boundary node in at least 2, no quad repeats a node, no two quads share
/// two edges, no edge is in more than two quads, and no quad at the merged node is inverted.
/// @return nullopt when no quad of the face can be collapsed (or the face is not meshed).
std::optional<QuadCollapse> best_quad_collapse(const geom::Model& model, const ModelMesh& mesh, int surface);

/// Make the collapse: the face has one quad fewer; the merged-away node stays in the pool, unused.
void apply_quad_collapse(ModelMesh& mesh, const QuadCollapse& c);

}  // namespace hexloom::surfmesh::detail

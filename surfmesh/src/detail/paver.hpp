#pragma once
/// @file paver.hpp
/// Internal: unstructured all-quad meshing of a face with holes (the Pave scheme).
#include <vector>

#include "detail/boundary.hpp"

namespace hexloom::surfmesh::detail {

/// Fill the region bounded by `loops` (outer first, material on the left, every loop with an even
/// node count >= 6) with quads. Boundary nodes are kept; new nodes are added to `mesh` on the surface.
/// @param target_size desired edge length in the 2-D domain.
/// @throw MeshError naming the surface on failure.
std::vector<Quad> pave_loops(const SurfaceDomain& dom, ModelMesh& mesh, const std::vector<BoundaryLoop>& loops,
                             double target_size);

}  // namespace hexloom::surfmesh::detail

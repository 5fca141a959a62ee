#pragma once
/// @file projector.hpp
/// Boundary projection through the geometry model, for BoundaryMode::Slide.
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

/// A projector that keeps nodes on their owners: curve nodes (GeomRef dim 1) slide on their curve
/// (Model::project_to_curve), surface nodes (dim 2) on their surface (Model::project_to_surface);
/// vertex nodes and nodes without a curve/surface owner stay fixed.
/// @pre `model` and `mesh` outlive the returned function (they are captured by reference).
Projector geom_projector(const geom::Model& model, const HexMesh& mesh);

}  // namespace hexloom::primal

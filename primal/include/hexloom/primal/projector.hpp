#pragma once
/// @file projector.hpp
/// Boundary projection through the geometry model, for BoundaryMode::Slide.
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

/// A projector that keeps nodes on their owners: curve nodes (GeomRef dim 1) slide on their curve
/// (Model::project_to_curve), surface nodes (dim 2) on their surface (Model::project_to_surface);
/// vertex nodes and nodes without a curve/surface owner stay fixed.
/// @pre `model` and `mesh` outlive the returned function (they are captured by reference).
Projector geom_projector(const geom::Model& model, const HexMesh& mesh);

/// The same with the owners taken from a surface mesh whose node ids are the volume mesh's first ids (the
/// weave's and map_volume's convention: nodes 0..surface.num_nodes()-1), for pipelines that build the hex
/// mesh inside (map_volume's MapOptions::pillow.smoothing, auto_pillow's PillowOptions::smoothing). Nodes
/// with larger ids are not projected (they stay fixed if asked to slide).
/// @pre `model` and `surface` outlive the returned function.
Projector geom_projector(const geom::Model& model, const QuadMesh& surface);

}  // namespace hexloom::primal

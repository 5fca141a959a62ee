#pragma once
/// @file surface_quality.hpp
/// Quality of a surface mesh (`quality surface <ids>`): quad scaled Jacobian measured against the
/// surface normal (so folded quads are negative; Knupp 2000 / Verdict definitions otherwise), shape,
/// and the number of irregular interior nodes (valence != 4).
#include <cstddef>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::surfmesh {

struct SurfaceQuality {
  int surface = 0;
  std::size_t quads = 0;
  double min_scaled_jacobian = 0, mean_scaled_jacobian = 0;
  double min_shape = 0, mean_shape = 0;
  std::size_t inverted = 0;         ///< quads with a non-positive corner Jacobian about the surface normal
  std::size_t irregular_nodes = 0;  ///< interior nodes of valence != 4
  double max_distance_to_surface = 0;
};

/// Measure the mesh of one surface. @pre the surface is meshed.
SurfaceQuality surface_quality(const geom::Model& model, const ModelMesh& mesh, int surface);

/// Scaled Jacobian of a quad about a given unit normal (min over corners of sin of the corner angle, signed).
double quad_scaled_jacobian_about(const std::array<Vec3, 4>& p, const Vec3& normal);

}  // namespace hexloom::surfmesh

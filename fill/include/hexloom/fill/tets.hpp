#pragma once
/// @file tets.hpp
/// Tetrahedra inside a closed triangle surface whose triangles are kept as given (Netgen's nglib behind this
/// interface; no Netgen type leaves fill/src).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::fill {

/// A closed, consistently oriented (normals out of the enclosed region) triangle surface. It may have several
/// components (a ball with cavities) and any genus.
struct TriSurface {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Points 0..n-1 are the surface's points, in order and unchanged; interior points follow.
struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 4>> tets;  ///< positive volume (right-handed: (b-a)x(c-a).(d-a) > 0)
};

struct TetOptions {
  /// Largest tet edge inside (0: from the surface's mean edge length times `grading_size_factor`).
  double max_size = 0;
  double size_factor = 1.5;  ///< with max_size 0: max size = this x the surface's mean edge length
  double grading = 0.3;      ///< Netgen's grading (0 uniform .. 1 aggressive)
  int optimize_steps = 3;    ///< Netgen's 3-D optimisation steps
};

/// Why a surface is not a closed, oriented 2-manifold triangle surface (empty when it is): repeated points in a
/// triangle, edges in one triangle or in more than two, edges used twice in the same direction.
std::string check_tri_surface(const TriSurface& s);

/// Tetrahedralize the region enclosed by `s`, keeping its triangles. Throws MeshError (with the mesher's
/// reason) when the surface is not closed or the mesher refuses it (e.g. a self-intersecting surface).
TetMesh tetrahedralize(const TriSurface& s, const TetOptions& opts = {});

}  // namespace hexloom::fill

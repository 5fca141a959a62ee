#pragma once
/// @file delaunay.hpp
/// Internal: constrained Delaunay triangulation of a polygonal domain with holes, by Bowyer-Watson
/// insertion (A. Bowyer 1981; D. F. Watson 1981), boundary recovery by edge flips, and Delaunay
/// refinement by circumcentre insertion with a size field (L. P. Chew 1989; J. Ruppert 1995) that
/// never splits boundary segments (their nodes are fixed by the curve meshes).
#include <array>
#include <vector>

#include "detail/surface_domain.hpp"

namespace hexloom::surfmesh::detail {

struct Triangulation {
  std::vector<Vec2> points;
  std::vector<double> size;                 ///< target edge length at each point
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise
};

/// Triangulate the domain bounded by closed loops of point indices (outer loop counter-clockwise,
/// holes clockwise) and refine it to the size field (interpolated from the point sizes).
/// Returns false if a boundary segment cannot be recovered.
/// @param[in,out] tri points and sizes in; interior points appended; triangles out.
bool triangulate_domain(Triangulation& tri, const std::vector<std::vector<int>>& loops, bool refine = true);

}  // namespace hexloom::surfmesh::detail

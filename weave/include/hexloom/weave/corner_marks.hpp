#pragma once
/// @file corner_marks.hpp
/// Geometric corner marks of Tautges, Blacker & Mitchell 1996 (Rule 1): an edge of the surface mesh is a
/// corner when the interior dihedral angle between its two quads is convex and below a threshold.
#include <array>
#include <vector>

#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::weave {

/// Interior dihedral angle (degrees, in (0, 360)) at edge slot k of every quad: 180 is flat, 90 a convex box
/// edge, 270 a reflex edge. Computed from positions only, so it is invariant under rigid motions.
/// @pre surface is closed and consistently oriented outward.
std::vector<std::array<double, 4>> dihedral_angles(const QuadMesh& surface);

/// Corner marks: mark[q][k] is true when the dihedral angle at edge slot k of quad q is below
/// `corner_angle_deg` by more than 1e-6 degree (the paper's footnote treats 150..225 degrees as co-planar); an angle
/// equal to the threshold is not a corner whatever the rounding of the frame.
std::vector<std::array<bool, 4>> corner_marks(const QuadMesh& surface, double corner_angle_deg);

}  // namespace hexloom::weave

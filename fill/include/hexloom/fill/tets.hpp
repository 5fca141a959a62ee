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
  /// Largest tet edge inside (0: the surface's mean edge length, diagonals included, times `size_factor`).
  double max_size = 0;
  /// With max_size 0. Measured (bench/fill/fill_probe, docs/fill.md): 1.0 keeps the tets at the surface's size (a
  /// 2,400-quad sphere: 31k tets; 0.7 makes 99k, 3x the time), with min hex quality within 0.03 of 0.7's on a paved
  /// cylinder and better on the sphere; 1.5 lets Netgen grade the interior coarser and its tets get worse.
  double size_factor = 1.0;
  double grading = 0.3;      ///< Netgen's grading (0 uniform .. 1 aggressive)
  int optimize_steps = 3;    ///< Netgen's 3-D optimisation steps
};

/// Why a surface is not a closed, oriented 2-manifold triangle surface (empty when it is): repeated points in a
/// triangle, edges in one triangle or in more than two, edges used twice in the same direction.
std::string check_tri_surface(const TriSurface& s);

/// Pairs of triangles of `s` that cross each other (an edge of one passes through the other), among pairs that
/// share no point; at most `limit` pairs, each with a point of the crossing. O(n) expected (a bucket grid).
struct TriangleCrossing {
  std::uint32_t a = 0, b = 0;  ///< triangle indices, a < b
  Vec3 at;
};
std::vector<TriangleCrossing> find_crossings(const TriSurface& s, std::size_t limit = 8);

/// Sharp surface points (a cone's apex): where every tet at surface point v (3 or 4 of them) shares one interior
/// edge (v, p), the diced hexes at v have that edge and two surface edges, and their corner is as thin as the
/// surface's solid angle divided among them (on a cone of half-angle 26.6 degrees at best 0.173). Replaced by the
/// tets spanned by v and a fan of its ring of surface neighbours (plus the same fan with p), v's hexes have only
/// surface edges (about 0.46 on that cone). Done where every new tet is positive and the smallest corner quality
/// (triple product of unit edge vectors) of the tets rises by at least `min_gain`; the surface triangles stay faces.
/// Points 0..surface_points-1 are the surface's. @return the number of points opened.
std::size_t open_sharp_vertices(TetMesh& m, std::size_t surface_points, double min_gain = 0.02);

/// Tetrahedralize the region enclosed by `s`, keeping its triangles. Throws MeshError (with the mesher's
/// reason) when the surface is not closed or the mesher refuses it (e.g. a self-intersecting surface).
TetMesh tetrahedralize(const TriSurface& s, const TetOptions& opts = {});

}  // namespace hexloom::fill

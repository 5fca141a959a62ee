#pragma once
/// @file sphere_pave.hpp
/// Internal: `scheme pave` on a face covering a whole sphere (two poles, a periodic seam, no boundary).
/// The sphere is split at its equator into two one-pole domes that share the equator's nodes; each dome
/// is paved by advancing front (detail/paver.hpp) in the azimuthal equidistant domain about its pole;
/// the south dome is the mirror image of the north one, so the result is one conforming, closed mesh
/// with an even quad count (twice the dome's) whatever the parity of a dome.
#include <vector>

#include "detail/paver.hpp"

namespace hexloom::surfmesh::detail {

/// Pave the whole sphere of `dom` (a closed_sphere() domain) with `n_equator` nodes (even, >= 18) on
/// the great circle normal to `pole`: the north dome is paved, the south dome is its mirror image. New nodes are owned by the surface. The method is recorded for
/// the surface (last_pave_method): advancing front only if both domes were paved by it.
/// @param[out] used the method (indirect if either dome fell back; may be null).
/// @throw MeshError naming the surface for an odd or too small `n_equator`.
std::vector<Quad> pave_whole_sphere(const SurfaceDomain& dom, ModelMesh& mesh, int n_equator, const Vec3& pole,
                                    PaveMethod* used = nullptr);

/// Equator node count for a whole sphere of radius `radius` at edge size `size`: the circumference over
/// the size, rounded to an even count, at least 18 (so that the dome's first loop is not closed
/// directly by quads whose edges would be chords of the equator).
int sphere_equator_nodes(double radius, double size);

}  // namespace hexloom::surfmesh::detail

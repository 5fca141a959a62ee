#pragma once
/// @file map_volume.hpp
/// Mapped (structured) hex meshing of a volume whose closed surface mesh is a logical box:
/// 8 corner nodes of valence 3, every other surface node of valence 4, a*b*c hexes filled by
/// transfinite interpolation from the six boundary faces.
#include <cstddef>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::primal {

struct MapResult {
  HexMesh hexes;          ///< nodes 0..surface.num_nodes()-1 are the surface nodes, interior nodes follow
  int a = 0, b = 0, c = 0;  ///< intervals along the three logical axes
};

/// Fill a logical box. @param[in] surface closed, outward-oriented quad mesh of the volume.
/// Throws MeshError when the surface is not a structured box (naming what is wrong).
MapResult map_volume(const QuadMesh& surface);

}  // namespace hexloom::primal

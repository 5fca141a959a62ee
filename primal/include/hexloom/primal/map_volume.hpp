#pragma once
/// @file map_volume.hpp
/// Mapped (structured) hex meshing of a volume whose closed surface mesh is a logical box:
/// 8 corner nodes of valence 3, every other surface node of valence 4, a*b*c hexes filled by
/// transfinite interpolation from the six boundary faces.
#include <cstddef>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/primal/pillow.hpp"

namespace hexloom::primal {

/// What to do after the transfinite fill.
struct MapOptions {
  /// When the box's edges or corners lie on one smooth surface (a cubed sphere: the hexes along the 12 box
  /// edges have two faces on the sphere, the 8 corner hexes three), those hexes are flat whatever the node
  /// positions. Then pillow the doublet hexes (auto_pillow) and keep the result when its minimum scaled
  /// Jacobian is higher than the plain fill's.
  bool pillow_doublets = true;
  PillowOptions pillow;   ///< used when pillow_doublets
  DoubletOptions doublets;
};

struct MapResult {
  HexMesh hexes;          ///< nodes 0..surface.num_nodes()-1 are the surface nodes, interior nodes follow
  int a = 0, b = 0, c = 0;  ///< intervals along the three logical axes
  std::size_t doublet_hexes = 0;  ///< hexes of the fill with two faces on one smooth surface patch
  std::size_t pillow_hexes = 0;   ///< hexes added by pillowing (0 when not needed or not kept)
  double fill_min_sj = 0;         ///< minimum scaled Jacobian of the plain transfinite fill
};

/// Fill a logical box. @param[in] surface closed, outward-oriented quad mesh of the volume.
/// Throws MeshError when the surface is not a structured box (naming what is wrong).
/// @return a*b*c hexes, plus the pillow layer when opt.pillow_doublets found doublets and pillowing helped.
MapResult map_volume(const QuadMesh& surface, const MapOptions& opt = {});

}  // namespace hexloom::primal

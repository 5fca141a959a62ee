#pragma once
/// @file smooth.hpp
/// Untangling and shape smoothing of hex meshes.
///
/// References: Knupp, "Hexahedral and tetrahedral mesh untangling", EwC 17 (2001);
/// Knupp, "Achieving finite element mesh quality via optimization of the Jacobian matrix norm ... Part II", IJNME 48 (2000);
/// Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free maps in 50 lines of code", SIGGRAPH 2021.
///
/// Each hex is seen as its 8 corner tets (Verdict's corner matrices A_c). The energy per corner is
/// regularised with chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2 where D = det A_c / s_h (s_h = cube of the
/// hex's mean edge length at the start), so it is finite for inverted corners and a barrier once eps -> 0.
/// Nodes are relaxed one at a time (Gauss-Seidel) by a Newton step on their local energy with
/// back-tracking; each sweep is O(#hexes).
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

/// Untangle inverted elements: move free nodes until every corner Jacobian is positive.
/// @param[in,out] m  mesh; only free nodes move (boundary per options).
/// @return result with success = no hex with scaled Jacobian <= 0 remains.
SmoothResult untangle(HexMesh& m, const UntangleOptions& opt = {});

/// Improve shape by minimising the condition-number or mean-ratio energy (a barrier: corners that are
/// positive stay positive). Calls untangle() first when a corner is inverted and options say so.
SmoothResult smooth_shape(HexMesh& m, const SmoothOptions& opt = {});

/// Laplacian smoothing; with `smart` a move is kept only if the local minimum corner scaled Jacobian does not drop.
SmoothResult smooth_laplacian(HexMesh& m, const LaplacianOptions& opt = {});

/// Number of hexes with scaled Jacobian <= 0 and the minimum scaled Jacobian of the mesh.
struct InversionCount {
  std::size_t inverted = 0;
  double min_sj = 1.0;
};
InversionCount count_inverted(const HexMesh& m);

}  // namespace hexloom::primal

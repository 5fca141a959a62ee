#pragma once
/// @file worst.hpp
/// Worst-element optimisation: raise the minimum scaled Jacobian of a valid hex mesh by moving, one at a time, the
/// free (and sliding) nodes of its worst hexes to maximise the smallest scaled Jacobian of the hexes around them
/// (a max-min local optimisation, Freitag & Plassmann, "Local optimization-based simplicial mesh untangling and
/// improvement", IJNME 49, 2000; here with Verdict's hex scaled Jacobian and the analytic gradient of a soft minimum
/// over the frames around the node as the ascent direction). The smoothers minimise an average energy and leave the
/// worst hexes where the average is best; this pass works on the minimum only. A move is kept only when the local
/// minimum does not drop, so the global minimum never drops and a valid mesh stays valid. The nodes of a pass are
/// coloured (no two of a colour in one hex) and each colour's free nodes move in parallel: the result is the same for
/// any number of threads.
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

struct WorstOptions {
  BoundaryOptions boundary;
  double target = 0.35;  ///< nodes of hexes whose scaled Jacobian is below this are optimised
  int max_passes = 8;    ///< passes over those nodes (the set is recomputed each pass)
  int iterations = 25;   ///< ascent steps per node and pass
  double max_seconds = 0;  ///< 0: no limit; otherwise no pass starts after this
};

/// Raise the worst hexes' scaled Jacobian (see the file comment). Inverted meshes are left alone (untangle first).
SmoothResult improve_worst(HexMesh& m, const WorstOptions& opt = {});

}  // namespace hexloom::primal

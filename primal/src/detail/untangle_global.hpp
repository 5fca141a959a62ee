#pragma once
// Global foldover-free untangling of a region (internal; used by untangle(), see untangle_global.cpp).
#include <cstdint>
#include <vector>

#include "detail/corner_energy.hpp"
#include "detail/smooth_run.hpp"

namespace hexloom::primal::detail {

struct GlobalUntangleOptions {
  int rings = 3;                 ///< node rings around the hexes below target that move with them
  int max_outer = 100;           ///< eps updates
  int max_inner = 300;           ///< L-BFGS iterations per eps
  int memory = 8;                ///< L-BFGS memory
  double theta = 0.5;            ///< volume-term weight
  double eps_min = 1e-6;         ///< smallest eps (units of the target corner volume)
  double target_min_det = 1e-3;  ///< done when every corner det / target volume exceeds this
  std::size_t max_free_nodes = 20000;  ///< larger tangles are left to the node-by-node passes
  int stall_outer = 20;          ///< give up after this many eps updates without the worst corner improving
  double work_budget = 4e7;      ///< at most this many corner evaluations (about 1 s on this machine)
  /// and at most this many evaluations of the region's energy, so that the work of a small region is bounded by its
  /// size too (the runs that untangled the measured weaves took at most about 3,000; a hollow sphere's pillowed weave
  /// of 188 hexes ran 24,000 L-BFGS iterations on the corner budget alone and stayed tangled)
  long max_evaluations = 4000;
  double step_cap = 0.5;         ///< no node moves more than this times the mean edge length per step
};

struct GlobalUntangleResult {
  std::size_t free_nodes = 0, hexes = 0;
  int outer = 0, iterations = 0;
  double dmin_before = 0, dmin_after = 0;  ///< min corner det / target volume over the region's hexes
};

/// Move the free nodes (`mob` == kFree) within `rings` rings of the hexes with a corner det / s below
/// target, all at once, to minimise the regularised mean-ratio + volume energy (Garanzha et al. 2021).
GlobalUntangleResult untangle_global(HexMesh& m, const MeshAdjacency& adj, const std::vector<std::uint8_t>& mob,
                                     const HexTargets& t, const GlobalUntangleOptions& opt);

}  // namespace hexloom::primal::detail

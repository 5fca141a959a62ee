#pragma once
/// @file smooth_options.hpp
/// Options of the untangler and the smoothers, with their defaults in one place.
#include <functional>
#include <optional>
#include <vector>

#include "hexloom/core/ids.hpp"
#include "hexloom/core/vec3.hpp"

namespace hexloom::primal {

/// Moves a boundary node back onto its geometry. Returns the projected point, or std::nullopt when the
/// node must stay fixed (geometric vertices, unknown owner). See geom_projector() for the OCCT one.
using Projector = std::function<std::optional<Vec3>(NodeId node, const Vec3& candidate)>;

/// How boundary nodes are treated.
enum class BoundaryMode {
  Fixed,  ///< boundary nodes never move (CUBIT's default for volume smoothing)
  Slide,  ///< boundary nodes move and are projected back by `projector` (nodes it refuses stay fixed)
};

/// Shape energy minimised per corner tet (corner Jacobian A_c of Verdict's table).
enum class ShapeEnergy {
  MeanRatio,        ///< Winslow / inverse mean ratio |A|_F^2 / (3 det A^(2/3))
  ConditionNumber,  ///< Knupp's (|A|_F |A^-1|_F / 3)^2
};

/// Settings shared by every smoother.
struct BoundaryOptions {
  BoundaryMode mode = BoundaryMode::Fixed;
  Projector projector;                ///< required when mode == Slide
  std::vector<NodeId> fixed_nodes;    ///< extra nodes that never move (in addition to the boundary when Fixed)
};

/// Foldover-free untangling (Garanzha et al. 2021 energy, Knupp-style local node-by-node solve).
struct UntangleOptions {
  BoundaryOptions boundary;
  int max_passes = 60;          ///< outer passes, each at a fixed regularisation epsilon
  int sweeps_per_pass = 3;      ///< Gauss-Seidel sweeps over the free nodes per pass
  double theta = 0.5;           ///< weight of the volume term (1-theta for the Winslow shape term)
  double eps0 = 1e-4;           ///< floor of epsilon (in units of the target corner volume)
  double target_min_det = 1e-3; ///< stop when every corner det / target volume exceeds this
  int stall_passes = 8;         ///< window: if fewer than 10 % of the bad hexes get fixed in it, reset the tangled region by Laplacian
  int laplacian_resets = 2;     ///< at most this many resets
  /// When the node-by-node passes leave inverted hexes, move all free nodes within `global_rings` rings of
  /// the bad hexes together (L-BFGS on the same energy with Garanzha et al.'s eps schedule; regions of at
  /// most 20 000 free nodes, about 1 s of work), then run the passes again; the better state is kept.
  /// Gauss-Seidel alone stalls on coupled defects such as fans of thin hexes around an edge of high valence.
  bool global = true;
  int global_rings = 3;
  double global_work_budget = 4e7;  ///< corner evaluations per global region (about 1 s on the reference machine)
  /// Corner evaluations of the global run from the start when the passes have already untangled the mesh: it is then
  /// only a try for a better state (about 70 ms; 0: no try).
  double global_try_budget = 2e6;
  /// Time budget of the whole untangle() call, seconds (0: none): no pass starts after it; SmoothResult::budget_hit
  /// then says it stopped early (the hexes still inverted are left to the caller).
  double max_seconds = 0;
};

/// Shape improvement of an untangled mesh (barrier: never inverts a valid corner).
struct SmoothOptions {
  BoundaryOptions boundary;
  ShapeEnergy energy = ShapeEnergy::ConditionNumber;
  int max_sweeps = 20;          ///< Gauss-Seidel sweeps
  /// More sweeps after max_sweeps while a hex is inverted (scaled Jacobian <= 0: its centre Jacobian, which the corner
  /// barrier does not see) and the energy still drops by rel_tolerance; at most this many.
  int extra_sweeps_inverted = 10;
  double rel_tolerance = 1e-4;  ///< stop when the energy drops by less than this fraction in a sweep
  double cull_tolerance = 1e-3; ///< a node that moves less than this times its edge length is skipped until a neighbour moves
  double theta = 0.0;           ///< weight of the volume (size) term; 0 = pure shape like CUBIT
  double sj_guard = 0.0;        ///< > 0: a move may not lower a node's min corner scaled Jacobian below min(current, this)
  bool untangle_first = true;   ///< run untangle() first when a corner is inverted
  UntangleOptions untangle;     ///< used when untangle_first
};

/// Laplacian smoothing (edge-neighbour average).
struct LaplacianOptions {
  BoundaryOptions boundary;
  int max_sweeps = 10;
  double relaxation = 1.0;      ///< x <- x + w (avg - x)
  bool smart = true;            ///< accept a move only if the local minimum corner scaled Jacobian does not drop
  bool length_weighted = false; ///< weight neighbours by edge length (CUBIT length-weighted Laplacian guess)
};

/// What a smoother did.
struct SmoothResult {
  int passes = 0;                 ///< outer passes (untangle) or sweeps (smoothers) run
  std::size_t moved_nodes = 0;    ///< node moves accepted over all sweeps
  std::size_t inverted_before = 0, inverted_after = 0;  ///< hexes with scaled Jacobian <= 0
  double min_sj_before = 0, min_sj_after = 0;           ///< minimum scaled Jacobian
  double energy_before = 0, energy_after = 0;           ///< objective (smoothers only)
  double seconds = 0;
  bool success = false;           ///< untangle: no inverted hex left; smoothers: valid and converged/finished
  bool budget_hit = false;        ///< untangle: stopped by UntangleOptions::max_seconds
  /// untangle: hexes with a non-positive corner whose four nodes are all fixed (no move of the free nodes changes that
  /// corner, so they stay inverted; the passes leave them out of their goal)
  std::size_t frozen_inverted = 0;
  /// untangle: the node-by-node passes stopped early, every Laplacian reset used and no progress in a window of
  /// UntangleOptions::stall_passes passes after it
  bool gave_up = false;
};

}  // namespace hexloom::primal

#pragma once
/// @file pave_front.hpp
/// Internal: advancing-front paving (T. D. Blacker, M. B. Stephenson, "Paving: a new approach to
/// automated quadrilateral mesh generation", IJNME 32:811-847, 1991), after the structure of the FASTQ
/// paver: rows of quads from every loop, node status by angle, tucks and wedges from the size ratio of
/// the new row, seams at small angles, joining of facing fronts (loops merge or split, always even),
/// closure of the last small loops, topological cleanup and smoothing. Works in the 2-D domain of a
/// face; the caller places the nodes on the surface.
#include <array>
#include <limits>
#include <functional>
#include <string>
#include <vector>

#include "detail/pave_front_mesh.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/timer.hpp"

namespace hexloom::surfmesh::detail {

using hexloom::thread_cpu_seconds;  // CPU time of the calling thread (core/timer.hpp)

/// Settings of the advancing-front paver (angles in degrees).
struct PaveFrontOptions {
  double seam_angle = 35;        ///< seam (pinch) a free front node below this (x1.6 with >= 5 edges)
  double tuck_ratio = 0.8;       ///< tucks when the new row's edges are below this x the reference size
  double wedge_ratio = 1.25;     ///< wedges when they are above this
  double join_factor = 1.6;      ///< join facing fronts closer than this x the local size
  double min_new_quality = 0.12; ///< a new quad below this (2-D scaled Jacobian) is not built
  double accept_quality = 0.15;  ///< the final mesh must reach this minimum, else the paver fails
  int row_smooth_sweeps = 4;     ///< row smoothing sweeps after each row
  int smooth_sweeps = 40;        ///< final length-weighted Laplacian sweeps
  bool cleanup = true;           ///< doublet and diamond removal
  /// Make the quad count parity that of half the boundary node count (what interval matching assumes);
  /// false leaves it as paved (callers that mirror the mesh, e.g. the two domes of a whole sphere).
  bool match_parity = true;
  /// Seams may be made at fixed (boundary) nodes too; the driver sets it only for a loop that is stuck
  /// (no row, join or closure) before it gives up.
  bool seam_fixed = false;
  /// Size field: the relative target edge length at a 2-D point (empty: uniform). A new row node gets the
  /// reference size of its source scaled by size_scale(new) / size_scale(source), so rows grade with it
  /// (used with the conformal stereographic domain of a sphere dome, where the 2-D size must grow
  /// outwards as 1 + (r / 2R)^2 for quads of one size on the sphere).
  std::function<double(Vec2)> size_scale;
  /// A circular row that fails opens at the sharpest nodes near the problem (else at the problem node
  /// and the node opposite); row ends may then be as flat as 170 degrees (else 160).
  bool open_at_sharpest = true;
  /// Bounded time (issue 13): the paver fails ("the time budget ... ran out") once the calling thread's CPU
  /// time (thread_cpu_seconds(), not the wall clock, so a loaded machine does not change the result) passes
  /// this; pave_loops sets it from the expected quad count of the face, shared by all variants.
  double cpu_deadline = std::numeric_limits<double>::infinity();
  /// Quad budget: the paver fails when it has made more than this many times the expected quad count (face
  /// area over the mean boundary edge squared) plus 4 per boundary node (a front that no longer converges).
  double quad_budget_factor = 6.0;
  /// Called every `progress_seconds` of CPU time on a face (progress on long faces; a face that takes less says
  /// nothing: it used to be called every 1,000 quads as well, five lines for a 0.16 s face).
  std::function<void(std::size_t quads, std::size_t expected)> progress;
  double progress_seconds = 2.0;
};

/// What the paver did (for reports and tests).
struct PaveFrontStats {
  int rows = 0, tucks = 0, wedges = 0, seams = 0, joins = 0, splits = 0, closures = 0, cleanups = 0;
};

/// The paver could not finish the face (the caller may fall back to another method).
struct PaveFailure : MeshError {
  using MeshError::MeshError;
};

struct PaveFrontResult {
  std::vector<Vec2> points;                 ///< boundary nodes first, in loop order, then new nodes
  std::vector<std::array<int, 4>> quads;    ///< counter-clockwise in 2-D
  PaveFrontStats stats;
};

/// Pave the region bounded by `loops` (outer loop counter-clockwise, holes clockwise, material on the
/// left, each loop's nodes once). Boundary nodes are fixed and kept as points[0..B).
/// @throw PaveFailure when a row cannot be built, a loop cannot be closed, or the result is invalid.
PaveFrontResult pave_front(const std::vector<std::vector<Vec2>>& loops, const PaveFrontOptions& opt = {});

// ---- passes (one file each)

/// Row status of a front node from its angle, fixed flag and edge count (FASTQ ndstat).
enum class RowStatus { End, Side, Corner, Reversal };
RowStatus row_status(const PaveMesh& m, int n, double angle);

/// Build one row on loop `id` starting the search at `cursor`. Returns false if no row can be built.
/// On success `cursor` is set to the node after the row and `touched` gets the new front nodes.
bool add_row(PaveMesh& m, int id, int& cursor, const PaveFrontOptions& opt, PaveFrontStats& st,
             std::vector<int>& touched);

/// Seam small angles among `nodes` (and their neighbours); returns the number of seams.
int seam_small_angles(PaveMesh& m, std::vector<int> nodes, const PaveFrontOptions& opt, std::vector<int>& new_loops);

/// Join facing front edges near `nodes`: one bridging quad, merging two loops or splitting one.
/// @return true if a join was made; `new_loops` receives the ids of the resulting loops.
bool join_fronts(PaveMesh& m, const std::vector<int>& nodes, double factor, const PaveFrontOptions& opt,
                 PaveFrontStats& st, std::vector<int>& new_loops);

/// Close a small positive loop (2..10 nodes) with quads; false if no valid closure was found.
bool close_loop(PaveMesh& m, int id, double min_quality, PaveFrontStats& st);

/// A small loop that cannot be closed well takes back the quads behind its edges (up to 3, each
/// adding 2 loop nodes) until it can; false if it still cannot.
bool reopen_and_close(PaveMesh& m, int id, PaveFrontStats& st);

/// Best quality close_loop could reach on a polygon of 2..10 points (-2 if none).
double closure_quality(const std::vector<Vec2>& P);

/// Doublets, diamonds and edge swaps (Canann et al. 1994 style); returns the number of changes.
int cleanup_mesh(PaveMesh& m);
/// Edge swaps that lower the irregularity of free nodes (part of cleanup_mesh); new quads keep at least
/// `min_quality` (or the old quads' quality). @return swaps made.
int swap_edges(PaveMesh& m, double min_quality);
/// Change the quad count by one (the diagonal collapse that adds the fewest irregular nodes), so its
/// parity matches what interval matching assumed. False if no collapse is possible.
bool flip_parity(PaveMesh& m);

/// Local row smoothing around `nodes` (front: isoparametric with the layer thickness; others: Laplacian).
void smooth_local(PaveMesh& m, const std::vector<int>& nodes, int sweeps);
/// Global smoothing: length-weighted Laplacian with an inversion guard, then a quality-driven pass.
void smooth_global(PaveMesh& m, int sweeps);

}  // namespace hexloom::surfmesh::detail

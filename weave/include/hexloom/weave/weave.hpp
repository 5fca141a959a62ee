#pragma once
/// @file weave.hpp
/// Whisker weaving (Tautges, Blacker & Mitchell, IJNME 39, 1996): all-hex connectivity woven inward from a
/// closed quad surface mesh, as crossings of chords (whisker hexes) and chord joins (seams).
#include <cstddef>
#include <string>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/weave/stc.hpp"

namespace hexloom::weave {

/// Settings of the weave; every default lives here.
struct WeaveOptions {
  /// Rule 1: two bare whiskers may be crossed only around an edge whose interior dihedral angle is below this.
  double corner_angle_deg = 150.0;
  /// When no move applies (always the case at the start on a surface without geometric corners, such as a
  /// sphere), make one crossing that Rule 1 forbids, at the most corner-like valence-3 node, and go on
  /// (counted in WeaveStats::rule1_relaxed_seeds).
  bool relax_rule1_when_stalled = true;
  /// Upper bound on applied moves (0: the smaller of 50 x quads and 8 x the hex count suggested by the enclosed
  /// volume at the mean quad size, plus 1000): stops a weave that runs away without closing.
  std::size_t max_moves = 0;
  /// With max_moves 0: the move budget is this times the runaway guard's (at least one move).
  double move_budget_scale = 1.0;
  /// Budget of trial moves: the moves made and rolled back by the blind-chord lookaheads and closure searches of
  /// the moves (0: 20000 + 100 x the quads, times move_budget_scale). When it runs out the weave stops as a stall
  /// (WeaveResult::budget_stop says so). Measured (docs/profile.md): every weave of the tests and example journals
  /// that completes rolls back fewer than 13000 moves, while paved spheres and cylinders of 1e4 hexes rolled back
  /// 0.3-3.7 million before they stalled anyway.
  std::size_t max_trial_moves = 0;
  /// Time budget of the whole weave (moves, closure searches, constructive closure and its retries), seconds; 0:
  /// none. When it runs out the weave stops where it is, as a stall (WeaveResult::budget_stop says so).
  double max_seconds = 0;
  /// Reject a move after which a hex meets another in anything but one node, an edge or a face of both (such
  /// contacts have no valid embedding: one of the two hexes is inverted whatever the node positions).
  bool check_hex_contacts = true;
  /// Allow hexes glued onto two front faces (blind chords) when no three-chord crossing remains.
  bool allow_blind_chords = true;
  /// Blind-chord hexes are tried at front edges whose estimated dihedral angle (from the simple node placement)
  /// is below this, most convex first.
  double blind_chord_max_angle_deg = 150.0;
  /// Moves tried after a blind-chord hex before deciding whether it is kept (it must shrink the front).
  std::size_t lookahead_moves = 64;
  /// Removed-hex seams: when a new whisker repeats two edges of an interior face, take back the hex in front of
  /// that face (if nothing was built on it) and seam; otherwise the move is rolled back.
  bool removed_hex_seams = true;
  /// Knife formation (the paper's section 5): when a seam would fold a front face whose chord crosses itself
  /// onto itself (its two sheetchords adjacent), join them and leave the hex behind it in place as a knife, a
  /// hex with that face collapsed by identifying two opposite nodes (WeaveResult::knives). Off: such moves are
  /// rolled back (counted in WeaveStats::knives_prevented). A knife is not a hex: a mesh with knives is not
  /// exported until they are resolved.
  bool form_knives = false;
  /// The paper's geometric sheet-merge criteria, tried when no crossing applies: two hexes that share an edge
  /// and have nearly co-planar boundary faces there (no corner mark) get their two front faces at that edge
  /// seamed, merging their sheets.
  bool geometric_sheet_merges = true;
  /// With geometric_sheet_merges: also seam two front faces whose interior angle at their common edge (from
  /// the simple node placement) is below this: fronts that meet face to face, or a front folding onto the
  /// boundary (a ring's layers meeting the hole's faces).
  double fold_seam_angle_deg = 30.0;
  /// A move is rolled back when it leaves an interior front node in more than this many front faces (a fold).
  std::size_t max_front_valence = 6;
  /// Closure search when the front stalls with at most this many faces: a bounded depth-first search over
  /// blind-chord hexes (each followed by greedy crossings), transactional, keeping only a branch that closes.
  std::size_t closure_max_front = 64;
  int closure_depth = 3;
  std::size_t closure_budget = 20000;  ///< blind-chord attempts per search
  /// When the moves stall, try to close each remaining cavity constructively (closure.hpp: loop contraction,
  /// sheet insertion, glued hexes, seams, a cavity pillow); off: report the stall.
  bool constructive_closure = true;
  std::size_t closure_max_cavity = 2000;    ///< larger cavities are left open
  std::size_t closure_cavity_budget = 2000; ///< surfaces expanded per cavity
  /// Also search cavities whose loops cross themselves (CavityFillOptions::self_crossing). Off: at the default
  /// budget no measured stall closed this way, and each try costs seconds (docs/weave.md).
  bool closure_self_crossing = false;
  /// Advance the front in layers (a crossing's level is one more than the deepest hex behind it; every level is
  /// finished before the next). Off: depth first, newest candidate first, so fronts run ahead and meet one
  /// layer out of step; the removed-hex seams then repair what layer order avoids (a test of that construct).
  bool layer_order = true;
  /// Remember the blind-chord lookaheads that were not kept, with what they read and changed, and skip them in the
  /// next passes while none of that has changed (the same outcome: the same moves in the same order, rolled back
  /// again). A stalled front tries the same edges pass after pass; a pass keeps one hex far down its list and
  /// changes the front only near it. Only at the top level (not in the closure search), not with form_knives or
  /// check_invariants.
  bool cache_lookaheads = true;
  /// With cache_lookaheads: run every lookahead the cache would skip anyway and count the ones that were kept or
  /// made a different number of moves, and make every list of front edges from scratch too and count the ones that
  /// differ from the list kept up to date (WeaveStats::lookahead_cache_disagreements); the weave is the one without
  /// the cache. For tests.
  bool verify_lookahead_cache = false;
  /// Full validity check of the partial weave after every move (expensive, O(n) per move).
  bool check_invariants = false;
  /// Build WeaveResult::stc (the final STC) for inspection, diagrams and dumps. (After a constructive closure it
  /// is built either way, for the statistics, and kept.) Off, the weave of 1e6 hexes takes a third of the time.
  bool build_stc = true;
  /// Laplacian sweeps for the simple placement of interior nodes (boundary nodes never move).
  int smooth_iterations = 20;
};

/// Statistics, named as in the seed paper.
struct WeaveStats {
  std::size_t hexes = 0;
  std::size_t sheets = 0;                    ///< final sheets
  std::size_t merged_sheets = 0;             ///< final sheets holding two or more surface loops
  std::size_t self_intersecting_sheets = 0;  ///< final sheets crossing themselves
  std::size_t chords = 0;                    ///< final chords
  std::size_t blind_chords = 0;              ///< final chords that never reach the surface
  std::size_t self_intersecting_chords = 0;  ///< final chords whose two sheets are the same
  std::size_t seams = 0;                     ///< chord joins (pairs of faces identified)
  std::size_t removed_hex_seams = 0;         ///< seams that first took back the hex in front of a repeated STC edge
  std::size_t knives = 0;                    ///< knives left in the mesh (WeaveOptions::form_knives)
  std::size_t moves = 0;                     ///< applied moves (crossings, blind-chord hexes, removed-hex seams)
  double seconds = 0;
  // extra detail
  std::size_t crossings = 0;                 ///< three-chord whisker hexes
  std::size_t blind_chord_hexes = 0;         ///< hexes formed from two faces (each starts a blind chord)
  std::size_t sheet_merges = 0;              ///< sheet unions performed by seams
  std::size_t geometric_sheet_merges = 0;    ///< seams made by the geometric criteria (co-planar boundary faces, folded fronts)
  std::size_t rejected_moves = 0;            ///< moves rolled back (invalid connectivity detected)
  std::size_t knives_prevented = 0;          ///< moves rejected because they would have formed a knife
  std::size_t cached_lookaheads = 0;         ///< blind-chord lookaheads skipped because the cache knew their outcome
  std::size_t lookahead_cache_disagreements = 0;  ///< verify_lookahead_cache: skipped lookaheads that came out otherwise
  std::size_t closure_searches = 0;          ///< stalls closed by the closure search
  std::size_t rule1_relaxed_seeds = 0;       ///< crossings made with Rule 1 relaxed (stall fallback)
  std::size_t closed_cavities = 0;           ///< cavities filled by the constructive closure
  std::size_t closure_hexes = 0;             ///< hexes of those fills
  std::size_t closure_sheets = 0;            ///< sheets inserted by those fills (contracted loops)
  /// Earlier fronts of the same weave woven again for the closure when it could not close the last one, and those
  /// not woven again because they had more faces than the closure attempts (closure_max_cavity).
  std::size_t closure_retries = 0, closure_retries_skipped = 0;
  std::size_t initial_sheets = 0;            ///< loops on the surface
  std::size_t self_intersecting_loops = 0;   ///< loops through some quad twice
};

/// Outcome of weave().
struct WeaveResult {
  bool complete = false;  ///< no dangling whiskers
  /// Nodes 0..n-1 are the input nodes (same ids, same positions); interior nodes follow. Every input quad is
  /// the face of exactly one hex. On a stall: the hexes woven so far (a partial mesh).
  HexMesh hexes;
  /// Knives left in place (WeaveOptions::form_knives), in HEX8 order with two opposite nodes of one face equal,
  /// node ids of `hexes`; they are not in `hexes`, whose boundary then also has the base face of each knife.
  std::vector<std::array<NodeId, 8>> knives;
  WeaveStats stats;
  std::string report;  ///< on stall: the unwoven front (faces, whiskers, sheets involved), human readable
  Stc stc;             ///< final STC (WeaveOptions::build_stc, or a closure); on a stall its whiskers are the front
  std::size_t front_faces = 0;  ///< faces left on the front (0 when complete)
  /// The budgets that stopped work (one line each, with their size: the moves, the time, the closure searches);
  /// empty when none ran out.
  std::string budget_stop;
};

/// One line per statistic, "name value", in the order of WeaveStats (for `list weave`).
std::string to_string(const WeaveStats& s);

/// Weave the hex connectivity bounded by `surface`.
/// @param[in] surface closed, consistently oriented (outward) quad mesh; owners are copied to boundary nodes.
/// @param[in] opts settings.
/// @return the result; never throws on a stall (see WeaveResult::report). Throws MeshError on open input.
WeaveResult weave(const QuadMesh& surface, const WeaveOptions& opts = {});

/// Connectivity signature of a hex mesh independent of positions (sorted node lists of all hexes).
std::vector<std::array<std::uint32_t, 8>> connectivity_signature(const HexMesh& m);

/// Number of interior nodes, and how many of them have 6 edges and lie in 8 hexes (the structured grid test).
struct NodeValenceSummary {
  std::size_t interior_nodes = 0, regular_interior_nodes = 0;
};
NodeValenceSummary node_valences(const HexMesh& m, std::size_t num_boundary_nodes);

}  // namespace hexloom::weave

#pragma once
/// @file closure.hpp
/// Constructive closure of a cavity left by a stalled weave: an all-hex complex bounded by a closed, even quad
/// surface of a ball (see weaving-successors.md §1.3, §1.5, §1.10, §4.3).
///
/// A best-first search transforms the cavity surface down to the surface of a single hex. Each step puts hexes
/// outside the smaller surface, so the fill is the hexes of the path plus that last hex:
/// - loop contraction (Folwell & Mitchell, Müller-Hannemann): a simple, even dual loop is removed and its rails
///   identified; its sheet comes back as a pillow of the smaller side (one hex per quad), so the fill is an STC;
/// - a hex glued on the three faces at a valence-3 node (a flip), on one face or on two adjacent faces;
/// - a seam (the seed paper's): two adjacent faces of glued hexes are folded onto each other. Contractions and
///   glued hexes never change how often a loop crosses itself; a seam reconnects the loops through its faces, so
///   cavities whose loops cross themselves (self-intersecting sheets) can close.
/// Every surface is checked (distinct nodes per quad, manifold, oriented, valence >= 3, no two quads sharing two
/// edges, Euler characteristic 2) and so is the complex of the hexes so far (no face in three hexes, no two hexes
/// sharing two faces, also with the woven hexes behind the cavity). When a short search finds nothing, the whole
/// cavity is pillowed and the copy, free of the woven hexes' constraints, is searched with the full budget.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexloom::weave {

using CavityQuad = std::array<std::uint32_t, 4>;
using CavityHex = std::array<std::uint32_t, 8>;  ///< Exodus HEX8 order

struct CavityFillOptions {
  std::size_t max_quads = 2000;  ///< larger cavities are not attempted
  std::size_t budget = 20000;    ///< surfaces expanded by the search before giving up
  double max_seconds = 0;        ///< time budget of the whole fill_cavity call (0: none)
  bool growing_moves = true;     ///< also glue hexes on one face or two faces (the surface grows)
  bool seams = true;             ///< also fold two adjacent faces of glued hexes onto each other (a seam)
  bool pillow_fallback = true;   ///< when no fill is found (budget / 8), pillow the cavity and fill the copy
  /// Also search cavities whose loops cross themselves. Off by default: measured on the stalled fronts of the
  /// cylinder, quarter torus and transition cubes (docs/weave.md), the search found no fill that passes the
  /// checks (the seam fills all had two faces sharing two edges), and each try costs seconds.
  bool self_crossing = false;
  /// Stop a search that has made no progress: when the smallest surface it has reached (in quads, plus 4 per
  /// quad crossed twice by one loop) was reached after n surfaces and the next max(64, n) surfaces bring nothing
  /// smaller, the search ends there (CavityFill::reason says so; not a budget stop). Measured: every fill found
  /// without the self-crossing search came down to its cube without a plateau; the self-crossing fill of the
  /// prism (tests) sat 2319 surfaces on one, so the rule does not apply when self_crossing is on.
  bool stop_without_progress = true;
  /// For tests: check every child surface's complex as a whole too (the search checks it only near what the step
  /// changed) and count the disagreements in CavityFill::check_mismatches. Slow.
  bool verify_local_checks = false;
};

/// A node created by the fill: a copy of `source` (a node of the cavity surface) pushed inward; `depth` is
/// the nesting level of the sheet that created it (0 = the outermost, next to the cavity surface).
struct CavityNode {
  std::uint32_t source = 0;
  int depth = 0;
  /// When not empty, the node is placed from the mean of these cavity-surface nodes instead of `source`.
  std::vector<std::uint32_t> mean_of;
};

struct CavityFill {
  bool closed = false;
  std::vector<CavityHex> hexes;    ///< nodes: cavity surface ids, or first_new_node + i for nodes[i]
  std::vector<CavityNode> nodes;   ///< the created interior nodes
  std::size_t sheets = 0;          ///< contracted loops (sheets inserted), plus the cavity pillow if any
  bool pillowed = false;           ///< the fill starts with a pillow layer on every cavity quad
  std::size_t seams = 0;           ///< seams on the way (each folds two faces of glued hexes together)
  std::size_t surfaces_examined = 0;
  std::string reason;              ///< why it failed (empty when closed)
  bool budget_exhausted = false;   ///< a search stopped at its budget of surfaces or of seconds
  std::size_t check_mismatches = 0;  ///< CavityFillOptions::verify_local_checks: local and whole checks disagreed
};

/// Extra acceptance test of a complete fill (e.g. against the hexes around the cavity); a rejected fill makes
/// the search go on with the next alternative.
using CavityAccept = std::function<bool(const std::vector<CavityHex>&)>;

/// Fill the cavity bounded by `quads` (closed, consistently oriented with normals pointing away from the cavity,
/// even count, one connected sphere). `outside[i]`, when given, identifies the hex behind quads[i] (0xffffffff:
/// none, a boundary quad): no new hex may share two faces with one of them. Never throws; see CavityFill::reason.
CavityFill fill_cavity(const std::vector<CavityQuad>& quads, std::uint32_t first_new_node,
                       const CavityFillOptions& opts = {}, const CavityAccept& accept = {},
                       const std::vector<std::uint32_t>& outside = {});

/// Number of quads of a closed quad surface that one dual loop passes twice (self-crossings of the loops). Loop
/// contraction removes simple loops only and glued hexes keep every loop's self-crossings; only seams change them
/// (see CavityFillOptions::self_crossing).
std::size_t loop_self_crossings(const std::vector<CavityQuad>& quads);

/// Why `quads` is not a closed, oriented, simple quad sphere (empty when it is): the checks applied to every
/// surface of the search.
std::string check_cavity_surface(const std::vector<CavityQuad>& quads);

}  // namespace hexloom::weave

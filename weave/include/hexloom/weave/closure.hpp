#pragma once
/// @file closure.hpp
/// Constructive closure of a cavity left by a stalled weave: an all-hex complex bounded by a closed, even quad
/// surface of a ball, built by loop contraction (in the spirit of Folwell & Mitchell's curve contraction and
/// Müller-Hannemann's shelling; see weaving-successors.md §1.3, §1.5, §4.3).
///
/// A simple, even dual loop of the cavity surface is contracted: its ring of quads is removed and its two rails
/// are identified, which leaves a smaller closed quad surface. Recursing down to the surface of a single hex and
/// then re-inserting each contracted loop as a sheet (one hex per quad on the smaller side of the loop: a pillow
/// of that side) gives an all-hex mesh whose boundary is the cavity surface. Each insertion is a sheet of the
/// STC whose surface loop is the contracted loop, so the result is still a (woven) STC. The search over loops
/// is a bounded depth-first search; each candidate surface is checked (distinct nodes per quad, manifold and
/// oriented, node valence at least 3, no two quads sharing two edges) before descending.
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
  bool growing_moves = true;     ///< also glue hexes on one face or two faces (the surface grows)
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
  std::size_t sheets = 0;          ///< contracted loops (sheets inserted)
  std::size_t surfaces_examined = 0;
  std::string reason;              ///< why it failed (empty when closed)
};

/// Extra acceptance test of a complete fill (e.g. against the hexes around the cavity); a rejected fill makes
/// the search go on with the next alternative.
using CavityAccept = std::function<bool(const std::vector<CavityHex>&)>;

/// Fill the cavity bounded by `quads` (closed, consistently oriented with normals pointing away from the cavity,
/// even count, one connected sphere). Never throws; see CavityFill::reason on failure.
CavityFill fill_cavity(const std::vector<CavityQuad>& quads, std::uint32_t first_new_node,
                       const CavityFillOptions& opts = {}, const CavityAccept& accept = {});

/// Number of quads of a closed quad surface that one dual loop passes twice (self-crossings of the loops). Loop
/// contraction removes simple loops only and glued hexes keep every loop's self-crossings, so fill_cavity()
/// refuses a cavity with self-crossings at once.
std::size_t loop_self_crossings(const std::vector<CavityQuad>& quads);

/// Why `quads` is not a closed, oriented, simple quad sphere (empty when it is): the checks applied to every
/// surface of the search.
std::string check_cavity_surface(const std::vector<CavityQuad>& quads);

}  // namespace hexloom::weave

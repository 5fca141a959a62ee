#pragma once
/// @file knife.hpp
/// Knives: degenerate hexes left by whisker weaving (Tautges, Blacker & Mitchell 1996, "Knife
/// Formation"). A knife has the connectivity of a hex one of whose faces is collapsed by joining two
/// opposite vertices: 8 node slots in HEX8 order with exactly one repeated pair, diagonal on one face.
/// That face is the collapsed face, the opposite one the base face, and the chord through the base
/// face (the base chord) ends inside the knife.
///
/// Such elements cannot go into a HexMesh (add_hex needs 8 distinct nodes), so the weave hands them
/// over as DegenerateHex next to the mesh of its regular hexes.
///
/// Resolution by collapse (the "collapse" of Blacker, Mitchell, Tautges, Murdoch & Benzley, *Forming
/// and resolving wedges in the STC*; details re-derived here): walk the base chord from the knife
/// back to the boundary, merging in every hex on it the two nodes of the face diagonal that continues
/// the knife's collapsed diagonal. Each of those hexes and the knife then has zero volume and is
/// removed; its side faces glue pairwise and its neighbours become face neighbours. The chord ends on a
/// boundary quad, which collapses to an edge (the surface mesh loses that quad: the distortion the seed
/// warns about), or at another knife whose base face it is (the two cancel). Driving knives is not
/// implemented.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::primal {

/// A hex-like element with repeated nodes (HEX8 slot order).
struct DegenerateHex {
  std::array<NodeId, 8> nodes;
  GeomRef owner;
};

/// The local shape of a knife.
struct KnifeShape {
  int collapsed_face = -1;  ///< local face (0..5) whose diagonal is collapsed
  int base_face = -1;       ///< opposite face
  std::array<int, 2> merged{-1, -1};  ///< the two local slots (on the collapsed face) holding the same node
};

/// @return the knife shape when `e` is a knife (exactly one repeated pair, diagonal on a face), else nullopt.
std::optional<KnifeShape> knife_shape(const DegenerateHex& e);

/// Split raw elements (8-node arrays, possibly with repeated nodes) into hexes added to `m` and
/// degenerate elements returned. @param owner  owner of every element.
std::vector<DegenerateHex> add_elements(HexMesh& m, std::span<const std::array<NodeId, 8>> raw, GeomRef owner = {});

struct KnifeOptions {
  bool collapse = true;  ///< resolve by collapse (the only method implemented)
};

/// What resolve_knives did.
struct KnifeReport {
  std::size_t knives = 0;            ///< degenerate elements that are knives
  std::size_t other_degenerate = 0;  ///< degenerate elements of another shape (left unresolved)
  std::size_t collapsed = 0;         ///< knives resolved by collapsing their base chord to the boundary
  std::size_t cancelled = 0;         ///< knives resolved by meeting another knife on their base chord (counted per knife)
  std::size_t unresolved = 0;        ///< knives left in `degenerate`
  std::size_t removed_hexes = 0;     ///< regular hexes removed with the chords
  std::size_t merged_nodes = 0;      ///< node pairs merged
  std::size_t removed_boundary_quads = 0;
  std::vector<std::string> messages; ///< one line per knife: how it was resolved or why not
  [[nodiscard]] std::string to_string() const;
};

/// Resolve knives by collapse. On return `m` holds the resulting all-hex mesh with nodes renumbered
/// compactly in their old order (nodes no hex uses are dropped; node_map gives old -> new, invalid
/// for dropped ones), and `degenerate` keeps only what was not resolved (renumbered too).
/// Each knife is transactional: if its collapse would leave an invalid mesh it is skipped.
KnifeReport resolve_knives(HexMesh& m, std::vector<DegenerateHex>& degenerate, const KnifeOptions& opt = {},
                           std::vector<NodeId>* node_map = nullptr);

}  // namespace hexloom::primal

#pragma once
/// @file search.hpp
/// Hex meshes of small closed quad surfaces by search (guaranteed-fill issue, item 1; closure-constructions.md §3).
///
/// The region to fill is bounded by a closed quad surface, every quad counter-clockwise seen from outside (outward
/// normals, as a QuadMesh of a solid). One move glues a hex inside the region onto k >= 1 of its surface quads that
/// can be faces of one hex (one quad, two sharing an edge, three at a valence-3 node or in a row, ...): those k
/// quads leave the surface and the hex's 6 - k other faces join it (count change 6 - 2k). A move is taken only when
/// the new surface is again a closed, oriented, simple quad sphere (every edge in two quads, every node in at least
/// three, one fan of quads per node, no two quads sharing two edges, Euler characteristic 2) and no two hexes share
/// two faces. The search is best-first on a score of the surface (its quad count and how far its node valences are
/// from 4), with a visited set of canonical codes (the surface up to relabelling, rotation and mirror image), until
/// the surface is empty. Everything is deterministic; budgets bound the work.
///
/// Purely combinatorial: the result is connectivity; positions are the caller's (template embedding, untangling).
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hexloom::hexsearch {

using SQuad = std::array<std::uint32_t, 4>;  ///< counter-clockwise seen from outside the region
using SHex = std::array<std::uint32_t, 8>;   ///< Exodus HEX8 order (nodes 0-3 bottom, 4-7 top)

class MeshTable;

/// How hexes may be glued to each other (from weakest to strictest):
/// - weak: only a simple quad sphere after each move, no face in three hexes, no two hexes sharing two faces; the
///   results may be gluings of cubes that no geometry realises (docs/hexsearch.md);
/// - manifold_links: also, after every move, the link of every node (one vertex per edge at it, one edge per face,
///   one triangle per hex corner) is a sphere at a node no more hexes can reach, a disc at a boundary node (or one
///   still on the surface with one fan of hexes), never has a digon (two hexes sharing two edges at a node share the
///   face they span) and never a closed piece beside others: a necessary condition for positive corner Jacobians
///   with straight edges. Two hexes may share nodes that are no common edge or face elsewhere;
/// - complex: every hex meets every other in one face, one edge, one node or not at all (a polyhedral complex).
///   It does not check links (a complex may still be non-manifold at an edge), so it is not a superset of
///   manifold_links; it is the default and the rule of every result before manifold_links existed.
/// - links_faces: manifold_links, and two hexes that share 3 or more nodes share exactly a face of both (between
///   manifold_links and complex: two hexes may still touch at two separate nodes, or at a node and an edge's end).
enum class Rule { weak, manifold_links, complex, links_faces };
const char* rule_name(Rule r);  ///< "weak", "manifold_links", "complex", "links_faces"

struct SearchOptions {
  std::size_t max_expanded = 200000;  ///< surfaces taken from the queue before giving up
  std::size_t max_quads = 60;         ///< surfaces larger than this are not kept
  std::size_t max_hexes = 200;        ///< paths longer than this are not extended
  double seconds = 30.0;              ///< wall-clock limit
  double valence_weight = 0.5;        ///< score = quads + valence_weight * sum |valence - 4| + hex_weight * hexes
  double hex_weight = 0.05;
  /// Surfaces known to be meshable (meet in the middle): the search stops at the first surface of its path that is
  /// in the table and completes the mesh with the table's. Not owned.
  const MeshTable* table = nullptr;
  /// The gluing rule enforced on every move and by the final check_mesh_of(..., rule). The table, when given, must
  /// have been built with the same rule (a weak search takes any table).
  Rule rule = Rule::complex;
  /// The rule from geometry, on when not empty: the positions of the input's nodes, indexed by node id (at least
  /// first_new_node entries), quads outward. Every move must then place the new nodes of its hex (a deterministic
  /// local search from a few starts: parallelogram completion, or the base quad offset inward) so that all 8 corner
  /// scaled Jacobians of the hex exceed min_corner, with its new nodes and its centre inside the region that is left
  /// (winding number of the surface); nodes never move once placed. The table is not used in this mode.
  std::vector<std::array<double, 3>> positions;
  double min_corner = 0.05;
  /// With positions: depth first, branching on the moves of the quad with the fewest admissible moves (a heuristic:
  /// a hex that has to come later is not among them).
  bool depth_first = false;
  /// Best first with a table: go on after a mesh is found until this many are (SearchResult::alternatives holds
  /// all but the last, the result).
  std::size_t max_results = 1;
  /// Depth first: print the moves (hex, smallest corner Jacobian) of the surfaces above this depth to stderr.
  int trace_depth = 0;
};

struct SearchResult {
  bool closed = false;
  std::vector<SHex> hexes;          ///< input node ids, and first_new_node + i for interior node i
  std::uint32_t new_nodes = 0;      ///< interior nodes created
  std::size_t expanded = 0;         ///< surfaces expanded
  std::size_t visited = 0;          ///< distinct surfaces seen
  double seconds = 0;
  std::string reason;               ///< why it failed (empty when closed)
  /// with SearchOptions::positions: every node's position (input nodes as given, interior nodes as placed)
  std::vector<std::array<double, 3>> positions;
  std::size_t rejected_by_geometry = 0;  ///< moves refused by the rule from geometry
  std::vector<std::vector<SHex>> alternatives;  ///< with max_results > 1: the other meshes found, each checked
};

/// A table of meshed surfaces: every closed quad sphere of at most `max_quads` quads that is reached from one hex by
/// gluing hexes onto its outside without the boundary ever exceeding `max_quads` quads (breadth first, so each with
/// the fewest hexes of those paths), stored by canonical code with its hex mesh.
class MeshTable {
 public:
  struct Options {
    std::size_t max_quads = 14;
    std::size_t max_entries = 500000;
    double seconds = 120.0;
    Rule rule = Rule::complex;  ///< as SearchOptions::rule
  };
  static MeshTable build(const Options& opts);
  MeshTable();
  MeshTable(MeshTable&&) noexcept;
  MeshTable& operator=(MeshTable&&) noexcept;
  ~MeshTable();

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] bool complete() const;  ///< false when a budget stopped the enumeration
  /// Entries by quad count, and the largest hex count among them.
  [[nodiscard]] std::map<std::size_t, std::size_t> histogram() const;
  [[nodiscard]] std::size_t max_hexes() const;
  /// A hex mesh bounded by `quads` (outward), on its node ids, interior nodes from first_new_node (their number in
  /// *new_nodes), or nullopt when the surface is not in the table.
  [[nodiscard]] std::optional<std::vector<SHex>> lookup(const std::vector<SQuad>& quads, std::uint32_t first_new_node,
                                                        std::uint32_t* new_nodes = nullptr) const;
  [[nodiscard]] bool contains_code(const std::string& code) const;
  [[nodiscard]] Rule rule() const;  ///< the rule it was built with

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Why `quads` is not a closed, oriented, simple quad sphere (empty when it is).
std::string check_sphere(const std::vector<SQuad>& quads);

/// One more than the largest node id of `quads` (the first id free for new nodes).
std::uint32_t next_free_node(const std::vector<SQuad>& quads);

/// A code of the surface (a closed quad sphere, connected) that is the same for every relabelling of its nodes,
/// every rotation of its quads' node lists and (with `mirror`) its mirror image; two surfaces have the same code iff
/// they are isomorphic (as oriented surfaces, or up to reflection with `mirror`).
std::string canonical_code(const std::vector<SQuad>& quads, bool mirror = true);

/// Search a hex mesh bounded by `quads` (node ids below first_new_node). Never throws; see SearchResult::reason.
SearchResult search_hex_mesh(const std::vector<SQuad>& quads, std::uint32_t first_new_node,
                             const SearchOptions& opts = {});

/// Why `hexes` is not a hex mesh bounded exactly by `quads` (empty when it is): every hex has 8 distinct nodes,
/// no face is in more than two hexes, no two hexes share two faces, two hexes meet in one face, one edge, one node
/// or not at all, and the faces in one hex only are exactly the quads (as oriented faces). Rule::weak skips the
/// "meet in one face, one edge, one node or not at all" condition; Rule::manifold_links replaces it by: the link of
/// every node is a sphere (inside) or a disc (a node of `quads`) without a digon (the message names the node).
std::string check_mesh_of(const std::vector<SHex>& hexes, const std::vector<SQuad>& quads, Rule rule = Rule::complex);

/// A random closed quad sphere of `quads` quads (even, >= 6): a cube's surface grown by node splits (a node of
/// valence >= 4 opened into two joined by a new quad, the inverse of a diagonal collapse; +1 quad each) and mixed by
/// edge flips, every step kept only when the surface stays a simple quad sphere. Deterministic in `seed`.
std::vector<SQuad> random_sphere(std::size_t quads, std::uint32_t seed, int flips = 20);

/// Known small surfaces (closure-constructions.md §4). Node ids from 0.
std::vector<SQuad> hex_surface();          ///< 6 quads: one hex
std::vector<SQuad> diced_tet_surface();    ///< 12 quads: a diced tetrahedron (4 hexes)
std::vector<SQuad> cube_2x2_surface();     ///< 24 quads: a cube split 2x2 on every face (8 hexes)
std::vector<SQuad> apex_cell_surface();    ///< 8 quads: the cell a pyramid's apex leaves in a cubical subdivision
std::vector<SQuad> schneiders_surface();   ///< 16 quads: Schneiders' pyramid
/// 18 quads: the slab cell S of the boundary-preserving fill (docs/hexsearch.md), the unit cube [0,1]^3 with its top
/// z = 1 split 2x2, each side split into two full-height quads at its midpoint, and its bottom z = 0 split by the
/// diagonal (0,0)-(1,1) into two triangles, each diced. Node ids 0..19 (positions: slab_cell_nodes()):
/// bottom 0 a(0,0) 1 b(1,0) 2 c(1,1) 3 e(0,1) 4 m1(.5,0) 5 m2(1,.5) 6 m3(.5,1) 7 m4(0,.5) 8 d(.5,.5) 9 cA(2/3,1/3)
/// 10 cB(1/3,2/3); top 11 (0,0) 12 (1,0) 13 (1,1) 14 (0,1) 15 (.5,0) 16 (1,.5) 17 (.5,1) 18 (0,.5) 19 (.5,.5).
/// mirror = true: the mirror image in the plane x = 1/2 (its bottom diagonal is (1,0)-(0,1); same node meaning
/// with x -> 1 - x, quads reoriented). S is achiral: the image is S turned by 90 degrees about the vertical axis.
std::vector<SQuad> slab_cell_surface(bool mirror = false);
/// The canonical positions of slab_cell_surface(mirror)'s 20 nodes (x, y, z). fold > 0 raises the bottom's two
/// corners off the diagonal to height fold (and the bottom's other nodes with their triangles, linearly): the two
/// triangles then meet along the diagonal in a valley seen from inside (the interior dihedral angle there below
/// 180 degrees), which the fill can give every inner face.
std::vector<std::array<double, 3>> slab_cell_nodes(bool mirror = false, double fold = 0.0);

}  // namespace hexloom::hexsearch

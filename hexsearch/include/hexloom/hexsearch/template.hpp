#pragma once
/// @file template.hpp
/// Hex mesh templates of small cells (guaranteed-fill issue, item 2): the uniform 2x2x2 refinement of a hex mesh
/// given as connectivity, and a small text format for a template (nodes in canonical coordinates, boundary quads,
/// hexes) with its reader and writer.
///
/// The text format (".hxt"), whitespace separated, '#' starts a comment to the end of the line:
///
///     hxt 1
///     name <word>
///     nodes <N>        then N lines "x y z"
///     quads <Q>        then Q lines of 4 node ids (0-based), counter-clockwise seen from outside the cell
///     hexes <H>        then H lines of 8 node ids (Exodus HEX8 order)
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch {

/// The uniform refinement of a hex mesh: every hex into 8, one new node per edge (keyed by its two nodes), per face
/// (its four nodes) and per hex; the old nodes keep their ids, the new ones follow from `first_new_node`. `quads`
/// (faces of the hexes, outward) become their 2x2 refinements on the same new nodes.
struct Refinement {
  std::vector<SHex> hexes;
  std::vector<SQuad> quads;
  /// parents[n - first_new_node]: the old nodes whose centre node n is (2 for an edge, 4 for a face, 8 for a hex)
  std::vector<std::vector<std::uint32_t>> parents;
  std::uint32_t first_new_node = 0;
  std::uint32_t node_count = 0;  ///< old and new
  std::string error;             ///< a surface quad that is not a face of any hex (empty when fine)
};
Refinement refine_2x2x2(const std::vector<SHex>& hexes, const std::vector<SQuad>& quads);

/// The 2x2 refinement of a closed quad surface (one node per edge and per quad), new ids from next_free_node.
std::vector<SQuad> refine_surface_2x2(const std::vector<SQuad>& quads);

struct HexTemplate {
  std::string name;
  std::vector<std::array<double, 3>> nodes;  ///< canonical coordinates
  std::vector<SQuad> quads;                  ///< the cell's boundary, outward
  std::vector<SHex> hexes;
};

/// Parse a template; on a syntax error returns false and says where in *error ("line 12: ...").
bool parse_template(const std::string& text, HexTemplate& out, std::string* error);
/// Read a template file (false with *error naming the file when it cannot be read or parsed).
bool load_template(const std::string& path, HexTemplate& out, std::string* error);
/// The text of a template (parse_template reads it back exactly; coordinates with 17 significant digits).
std::string format_template(const HexTemplate& t, const std::string& comment = {});

}  // namespace hexloom::hexsearch

#pragma once
/// @file element_types.hpp
/// The Exodus element types a block can take (`block <id> element type <t>`), defined once: which entities they
/// hold, how many nodes, which higher-order nodes (mid-edge, mid-face, centre), and how many nodes each side has
/// (the side-set distribution factors).
///
/// Exodus node orders (1-based; corners first, as HEX8 / QUAD4 / BAR2, then):
///   HEX20  9-12 bottom edges 1-2 2-3 3-4 4-1, 13-16 vertical edges 1-5 2-6 3-7 4-8, 17-20 top edges 5-6 6-7 7-8 8-5
///   HEX27  HEX20, then 21 the centre, 22 face -z (1234), 23 +z (5678), 24 -x (1584), 25 +x (2376), 26 -y (1265),
///          27 +y (3487)
///   QUAD8 / SHELL8  5-8 edges 1-2 2-3 3-4 4-1;  QUAD9 / SHELL9  QUAD8 and 9 the centre
///   BAR3  3 the middle
///   TETRA10  5-10 edges 1-2 2-3 3-1 1-4 2-4 3-4;  TRI6 / TRISHELL6  4-6 edges 1-2 2-3 3-1
///   SPHERE   one node (a point element: a block of vertices or nodes; CUBIT's default type for them)
/// TETRA sides 1-4 are the faces 124, 234, 143, 132.
/// Side numbers: HEX sides 1-6 (hexdesc faces); QUAD sides 1-4 are the edges 1-2 .. 4-1; SHELL sides 1 and 2 are
/// the faces (front, back), 3-6 the edges 1-2 .. 4-1.
#include <optional>
#include <string>

namespace hexloom::io {

enum class ElementFamily { Hex, Quad, Shell, Bar, Tet, Tri, TriShell, Sphere };

struct ElementType {
  std::string name;              ///< Exodus topology name ("HEX20")
  ElementFamily family = ElementFamily::Hex;
  int dim = 3;                   ///< dimension of the entities the block holds (3 volumes, 2 surfaces, 1 curves,
                                 ///< 0 vertices and nodes)
  int nodes = 8;                 ///< nodes per element
  bool mid_edges = false;        ///< a node at the middle of every edge
  bool mid_faces = false;        ///< a node at the centre of every quad face
  bool centre = false;           ///< a node at the centre of every hex
  [[nodiscard]] bool higher_order() const { return mid_edges || mid_faces || centre; }
};

/// The element type of a name as journals write it (any case; `hex` = HEX8, `quad` = QUAD4, `shell` = SHELL4,
/// `bar`/`beam`/`truss` = BAR2/BEAM2/TRUSS2). nullopt for a name that is not supported.
std::optional<ElementType> element_type(const std::string& name);

/// The default element type of a block holding entities of dimension `dim` (HEX8, QUAD4, BAR2, SPHERE).
ElementType default_element_type(int dim);
/// The default element type of a block of tets (TETRA4) or triangles (TRI3), `dim` 3 or 2.
ElementType default_simplex_type(int dim);
/// True for the tet and triangle types.
bool is_simplex(const ElementType& t);

/// The supported names for blocks of dimension `dim`, for error messages ("HEX8, HEX20, HEX27").
std::string element_type_names(int dim);
/// The same for blocks of tets or triangles (`simplex`) or of hexes and quads.
std::string element_type_names(int dim, bool simplex);

/// Nodes on side `side` (1-based) of an element of Exodus type `elem_type` with `nodes_per_elem` nodes (the side
/// set's distribution factors per side). 0 for a type this table does not know.
int side_node_count(const std::string& elem_type, int nodes_per_elem, int side);

}  // namespace hexloom::io

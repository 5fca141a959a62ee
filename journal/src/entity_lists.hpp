#pragma once
// Internal: the kinds of entity a journal list can name, and the resolver of entity lists (entity_lists.cpp).
#include <optional>
#include <string>
#include <vector>

#include "hexloom/journal/selection.hpp"
#include "hexloom/journal/session.hpp"

namespace hexloom::journal::detail {

/// Geometry kinds first, with the values of geom::EntityType.
enum class Kind { Vertex = 0, Curve = 1, Surface = 2, Volume = 3, Body = 4, Group, Node, Edge, Face, Tri, Hex };

/// Kind from a word (`node`, `face`, `hex`, `group`, `surf`, ...), by unambiguous prefix; nullopt otherwise.
std::optional<Kind> kind_word(const Token& t);
std::string kind_name(Kind k);
inline bool is_geometry(Kind k) { return static_cast<int>(k) <= 4; }
inline geom::EntityType to_geom(Kind k) { return static_cast<geom::EntityType>(static_cast<int>(k)); }
inline Kind to_kind(geom::EntityType t) { return static_cast<Kind>(static_cast<int>(t)); }

/// Parse the ids after a type word (`1 2 4 to 6`, `all except 3`, `in volume 2`, `with not is_merged`,
/// `(at 1 0 0 ordinal 1)`, names, ...). Checks existence; the result is empty only for a bare `all` of nothing
/// (a filter or `in` that selects nothing is an error naming the list).
std::vector<int> parse_kind_ids(Session& s, Args& a, Kind k);
/// The same for one typed list (`node in surface 6`, `(surface with is_merged)`), as a Selection.
Selection parse_typed_selection(Session& s, Args& a);
/// Every group's members, recursively, merged into the selection (the groups themselves removed).
Selection expand_groups(const Session& s, const Selection& sel);
/// Journal ids of a selection's entities of one kind (mesh entities no longer in the mesh are an error).
std::vector<int> selection_ids(Session& s, const Selection& sel, Kind k, const std::string& cmd);

}  // namespace hexloom::journal::detail

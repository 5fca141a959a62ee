#pragma once
// Internal: what `block|nodeset|sideset <id> [add|remove] <lists>` puts in a definition (commands_groups.cpp):
// geometry of the allowed types, groups (expanded), and mesh entities (hexes and faces in blocks; nodes, and the
// nodes of edges, faces and hexes, in node sets; faces in side sets). The mesh entities are put in (or taken out of)
// the definition; the geometry is returned, groups expanded and types checked, for the caller to add or remove.
// Throws before changing anything.
#include <initializer_list>

#include "hexloom/io/fe_model.hpp"
#include "hexloom/journal/session.hpp"

namespace hexloom::journal::detail {

std::vector<GeomRef> apply_members(Session& s, io::BlockDef& d, const Selection& sel, bool remove,
                                   std::initializer_list<geom::EntityType> allowed);
std::vector<GeomRef> apply_members(Session& s, io::SetDef& d, const Selection& sel, bool remove,
                                   std::initializer_list<geom::EntityType> allowed, bool node_set);

}  // namespace hexloom::journal::detail

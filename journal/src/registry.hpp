#pragma once
// Internal: each commands_*.cpp contributes its declarations to the one command table.
#include <vector>

#include "hexloom/journal/session.hpp"

namespace hexloom::journal::detail {
void register_core_commands(std::vector<CommandDef>& t);
void register_geometry_commands(std::vector<CommandDef>& t);
void register_mesh_commands(std::vector<CommandDef>& t);
void register_fe_commands(std::vector<CommandDef>& t);
void register_construct_commands(std::vector<CommandDef>& t);
/// `delete vertex|curve|surface <ids>`: free vertices and curves, sheet surfaces (commands_construct.cpp).
void delete_free_entities(Session& s, const EntityList& e);
void register_group_commands(std::vector<CommandDef>& t);
/// `tweak curve ... fillet|chamfer`, `modify curve ... blend` (commands_tweak.cpp).
void register_tweak_commands(std::vector<CommandDef>& t);

/// Entity type from a word ("vol", "surface", ...), or nullopt.
std::optional<geom::EntityType> entity_word(const Token& t);
std::string entity_name(geom::EntityType t);
/// Three numbers (x y z) of a command, each named `what` in an error.
Vec3 three_numbers(Args& a, const char* what);
}  // namespace hexloom::journal::detail

#pragma once
// Internal: each commands_*.cpp contributes its declarations to the one command table.
#include <vector>

#include "hexloom/journal/session.hpp"
#include "hexloom/io/fe_model.hpp"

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
/// `composite create|delete ...`, `set composite ...` (commands_composite.cpp).
void register_composite_commands(std::vector<CommandDef>& t);
/// Before surfaces are meshed: refuse members of composites, run the automatic composite pass (unless `set composite
/// auto off`) and print its lines. @return the surfaces to mesh (composites in place of the members they took).
std::vector<int> composite_before_meshing(Session& s, const std::vector<int>& surfaces);
/// Blocks and sets that name members of composites (hidden in the topology, not meshed themselves) get the mesh
/// entities of the composite that lie on the member, one by one (faces, nodes). Throws naming the set and the
/// entity where that is not possible (a member curve in a side set or block, a hidden vertex or inner curve).
void resolve_composite_members(Session& s, io::FeModel& fe);
/// Volumes of an entity list (bodies expand to their volumes); other types are an error naming `cmd`.
std::vector<int> volumes_of(Session& s, const EntityList& e, const std::string& cmd);
/// Refuse to change meshed geometry: the mesh would no longer match it.
void require_unmeshed(Session& s, const std::vector<int>& vols, const std::string& cmd);
/// 2-D sheet primitives, webcut (every form), split and imprint with curves (commands_cuts.cpp).
void register_cut_commands(std::vector<CommandDef>& t);
/// A plane of a command: `xplane|yplane|zplane [offset d]`, `normal nx ny nz [offset d | point <loc>]`,
/// `vertex a [vertex] b [vertex] c [offset d]`, `surface <s>`, and the general forms `location <loc> location <loc>
/// location <loc>` (three points), `location <loc> {direction|normal} <dir>` and `direction <dir> location <loc>`
/// (a point and the normal) (commands_construct.cpp).
geom::Plane plane_spec(Session& s, Args& a, const std::string& cmd);
/// A location: `[position] <x> <y> <z>` or `vertex <id>`.
Vec3 location_spec(Session& s, Args& a, const std::string& cmd);
/// A direction: `x|y|z|xaxis|yaxis|zaxis`, `-x|-y|-z`, `<dx> <dy> <dz>`, `vertex <a> [vertex] <b>` (from a to b), or
/// `[normal [of]] surface <id>` (a planar surface's normal). Never zero.
Vec3 direction_spec(Session& s, Args& a, const std::string& cmd);

/// Entity type from a word ("vol", "surface", ...), or nullopt.
std::optional<geom::EntityType> entity_word(const Token& t);
std::string entity_name(geom::EntityType t);
/// Three numbers (x y z) of a command, each named `what` in an error.
Vec3 three_numbers(Args& a, const char* what);
/// "1 2 5": ids for messages.
std::string id_list(const std::vector<int>& ids);
}  // namespace hexloom::journal::detail

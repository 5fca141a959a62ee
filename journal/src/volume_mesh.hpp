#pragma once
// Internal: `mesh volume` (the strategy is volmesh's, hexloom/volmesh/mesh_volumes.hpp).
#include <vector>

#include "hexloom/journal/session.hpp"

namespace hexloom::journal::detail {

/// Mesh volumes with their schemes and the session's settings (volmesh::mesh_volumes), print its report, keep the
/// weave records for `list weave`, and throw the error of a volume that failed.
void mesh_volumes(Session& s, const std::vector<int>& volumes);

/// `nodeset <id> move <dx> <dy> <dz>` (commands_edit.cpp), from the cursor at the nodeset id.
void nodeset_move(Session& s, Args& a);
/// The mesh editing commands (refine, node move), registered with the meshing commands.
void register_edit_commands(std::vector<CommandDef>& t);

}  // namespace hexloom::journal::detail

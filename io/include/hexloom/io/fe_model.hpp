#pragma once
/// @file fe_model.hpp
/// The finite-element model definitions of a session (blocks, node sets, side sets by geometry) and
/// their assembly with the model mesh into an ExodusModel.
#include <map>
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/mesh/geom_ref.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::io {

struct BlockDef {
  int id = 0;
  std::string name;
  std::string elem_type;          ///< empty: HEX8 for volumes, QUAD4 for surfaces
  std::vector<GeomRef> entities;  ///< volumes or surfaces (one dimension per block)
};

struct SetDef {
  int id = 0;
  std::string name;
  std::vector<GeomRef> entities;
};

struct FeModel {
  std::map<int, BlockDef> blocks;
  std::map<int, SetDef> node_sets;
  std::map<int, SetDef> side_sets;
  void clear() { blocks.clear(); node_sets.clear(); side_sets.clear(); }
};

/// Build the Exodus model. Without user blocks: one block per meshed volume (id = volume id), or,
/// if no volume is meshed, one per meshed surface. Throws ExodusError when a block or set refers to
/// an entity without mesh or a side set surface has no adjacent exported element.
ExodusModel assemble_exodus(const ModelMesh& mesh, const geom::Model& model, const FeModel& fe, int dimension,
                            const std::string& title);

}  // namespace hexloom::io

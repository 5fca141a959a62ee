#pragma once
// Internal helpers shared by construct.cpp (bottom-up creation) and sweeps.cpp (sweeps of surfaces and curves).
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>

#include <map>
#include <utility>
#include <vector>

#include "model_impl.hpp"

namespace hexloom::geom::detail {

/// Id presets for a new shape: its sub-shapes of type t that coincide with the given entities' shapes take
/// their ids (Model::Impl::commit's `preset`).
void match_ids(const Model::Impl& m, const TopoDS_Shape& result, EntityType t, const std::vector<int>& ids,
               std::vector<std::pair<TopoDS_Shape, int>>& presets);

/// Owner keys (free keys or sheet volume ids) that hold only the given free entity (a free vertex's own key, a
/// free curve's own key, a sheet surface's sheet volume): the owners that building from the entity consumes.
/// 0 when the entity is not consumable (it belongs to a solid or to a larger free shape).
int consumable_owner(const Model::Impl& m, EntityType t, int id);

/// True when every alias of the id lives in a free owner or a sheet volume (no solid uses it).
bool free_id(const Model::Impl& m, EntityType t, int id);

/// Length scale of the model (for tolerances): 1 + the diagonal of its bounding box and the given points.
double model_scale(const Model::Impl& m);

/// Register a new sheet body from a face (or shell) with the given presets. @return the new volume id.
int add_sheet(Model::Impl& m, const TopoDS_Shape& face, const std::vector<int>& removed,
              const std::vector<std::pair<TopoDS_Shape, int>>& presets);

/// The face of a surface id as a sheet can use it, with the normal the user sees (orientation kept).
const TopoDS_Face& surface_face(const Model::Impl& m, int s);

}  // namespace hexloom::geom::detail

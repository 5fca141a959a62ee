#pragma once
// Internal helpers shared by construct.cpp (bottom-up creation) and sweeps.cpp (sweeps of surfaces and curves).
#include <Standard_Failure.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <fmt/format.h>

#include <map>
#include <string>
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

/// Bounding box of every volume, sheet and free entity of the model (empty box for an empty model).
BBox model_extent(const Model::Impl& m, bool exact);
/// Length scale of the model (for tolerances): 1 + the diagonal of model_extent.
double model_scale(const Model::Impl& m);

/// Run an OCCT construction, turning its exceptions into a GeometryError naming the command.
template <class F>
auto guarded(const std::string& cmd, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("{}: OpenCASCADE failed: {}", cmd, e.GetMessageString()));
  }
}

/// The spine of a sweep along a curve (BRepOffsetAPI_MakePipe): a wire of a copy of the curve's edge. Throws
/// "<cmd>: path curve <id> does not exist" for an unknown curve.
TopoDS_Wire path_spine(const Model::Impl& m, int curve, const std::string& cmd);

/// Register a new sheet body from a face (or shell) with the given presets. @return the new volume id.
int add_sheet(Model::Impl& m, const TopoDS_Shape& face, const std::vector<int>& removed,
              const std::vector<std::pair<TopoDS_Shape, int>>& presets);

/// The face of a surface id as a sheet can use it, with the normal the user sees (orientation kept).
const TopoDS_Face& surface_face(const Model::Impl& m, int s);

}  // namespace hexloom::geom::detail

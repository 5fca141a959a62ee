// `volume <v> scheme submap`: not built yet; a clear error that says what meshes such volumes today.
#include <fmt/format.h>

#include "hexloom/core/error.hpp"
#include "named_schemes.hpp"

namespace hexloom::volmesh::detail {

NamedSchemeResult submap_volume(const geom::Model&, ModelMesh&, const surfmesh::MeshSpecs&, int v) {
  throw MeshError(fmt::format("volume {}: volume scheme submap is not available in hexloom yet; an extruded L, T or U "
                              "shape meshes with scheme sweep (or auto), a box with map",
                              v));
}

}  // namespace hexloom::volmesh::detail

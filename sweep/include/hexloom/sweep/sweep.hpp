#pragma once
/// @file sweep.hpp
/// One-to-one translational sweeping (CUBIT's `volume <v> scheme sweep source <s> target <t>`): the quad mesh
/// of a planar source surface is copied layer by layer along a straight path onto the target surface, which
/// must be the source translated; every other surface of the volume is a linking surface swept by a source
/// curve. Extrusions (cylinders, prisms, plates with holes, extruded profiles) mesh this way with the source
/// quads' quality in every layer.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"

namespace hexloom::sweep {

/// A translational sweep of one volume.
struct SweepPlan {
  int volume = 0, source = 0, target = 0;
  Vec3 delta;                       ///< target = source + delta
  std::vector<int> linking_curves;  ///< curves from a source vertex to its target vertex (seams included)
};

/// Find the sweep of `volume`: source and target may be given (0 = search every pair of planar faces).
/// @return nullopt with `why` set when no face pair is related by a translation that maps every vertex and
///         curve of one onto the other.
std::optional<SweepPlan> plan_sweep(const geom::Model& model, int volume, int source = 0, int target = 0,
                                    std::string* why = nullptr);

/// Result of sweep_volume(): hexes over ModelMesh node ids, except ids >= kInterior, which are
/// `interior[id - kInterior]` (volume nodes the caller adds).
struct SweptVolume {
  static constexpr std::uint32_t kInterior = 0x80000000u;
  std::vector<std::array<std::uint32_t, 8>> hexes;
  std::vector<Vec3> interior;
  int layers = 0;
};

/// Sweep the meshed source surface of `plan` through `layers` layers. Creates the meshes of the target
/// surface, the linking surfaces, the target curves and vertices and the linking curves in `mesh`.
/// @pre the source surface is meshed, the target and linking surfaces are not.
/// @throw MeshError naming the surface when a swept node is off its surface (not a straight extrusion) or when
///        a surface to be swept is already meshed.
SweptVolume sweep_volume(const geom::Model& model, ModelMesh& mesh, const SweepPlan& plan, int layers);

}  // namespace hexloom::sweep

#pragma once
/// @file sweep.hpp
/// One-to-one sweeping (CUBIT's `volume <v> scheme sweep source <s> target <t>`): the quad mesh of a planar
/// source surface is copied layer by layer onto the target surface, which must be the source translated
/// (extrusions: cylinders, prisms, plates with holes) or rotated about an axis (revolutions: a quarter torus, a
/// sector of a ring); every other surface of the volume is a linking surface swept by a source curve. Every
/// layer keeps the source quads' shape.
#include <array>
#include <map>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::sweep {

/// A sweep of one volume along a straight path (translation) or about an axis (rotation).
struct SweepPlan {
  int volume = 0, source = 0, target = 0;
  bool rotation = false;
  Vec3 delta;                       ///< translation: target = source + delta
  Vec3 axis_point, axis_dir;        ///< rotation: target = source rotated by `angle` (radians) about this axis
  double angle = 0;
  double path_length = 0;           ///< length of the path of the source's centre (for the layer count)
  std::vector<int> linking_curves;  ///< curves from a source vertex to its target vertex (seams included), in the
                                    ///< order of the source's vertices
  std::map<int, int> target_vertex; ///< source vertex -> its image on the target
  std::map<int, int> target_curve;  ///< source curve (seams aside) -> its image on the target
};

/// Position of `p` moved by the fraction `t` (0..1) of the sweep.
Vec3 sweep_position(const SweepPlan& plan, const Vec3& p, double t);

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

/// The swept hexes over the volume's boundary quad mesh (the convention of the volume meshers: nodes 0..n-1 are
/// `boundary`'s nodes, whose model-mesh ids are `local_to_global`; the interior nodes follow).
/// @throw MeshError if a swept boundary node is not a node of `boundary`.
HexMesh swept_hex_mesh(const SweptVolume& swept, const QuadMesh& boundary, const std::vector<NodeId>& local_to_global);

}  // namespace hexloom::sweep

#pragma once
/// @file composite_auto.hpp
/// The automatic virtual-topology pass run before surface meshing (CUBIT's small-feature handling): curves much
/// shorter than the local size and sliver faces much narrower than it are composited with a neighbour, so that they
/// do not force tiny elements. The pass changes the geometry model's topology view only (geom/composite.hpp).
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"

namespace hexloom::surfmesh {

/// One composite made by the pass.
struct AutoComposite {
  geom::EntityType type = geom::EntityType::Curve;
  int id = 0;                ///< the new composite's id
  std::vector<int> members;  ///< its members (the curves or surfaces it replaces)
  int small = 0;             ///< the small curve (or sliver surface) that caused it
  double measure = 0;        ///< its length (curve) or width (surface: 2 area / perimeter)
  double size = 0;           ///< the local size it was compared with
  std::string message;       ///< "composite curve 41 from curves 12 13 (curve 13 is 0.02 long, size 0.5)"
};

/// Composite, on the given surfaces (and their curves) that are not meshed yet:
/// 1. sliver faces: a surface whose width 2 A / P is below `fraction` times its size (the mean of its curves'
///    length / target intervals, curve_target()) with the neighbour (same volumes, not meshed) across its longest
///    shared curve that geom accepts (geom::composite_surfaces: connected, projectable without folding);
/// 2. short curves: a curve shorter than `fraction` times the local size (the size its longest neighbour across a
///    vertex asks for) with that neighbour, across a vertex that only the two curves use (geom::composite_curves).
/// Curves with a hard interval count or already meshed are left alone, as are their surfaces' meshed curves.
/// Candidates geom refuses are skipped (not an error). @return the composites made, in order.
std::vector<AutoComposite> auto_composite(geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs,
                                          const std::vector<int>& surfaces, double fraction = 0.25);

}  // namespace hexloom::surfmesh

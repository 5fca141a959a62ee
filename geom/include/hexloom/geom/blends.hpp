#pragma once
/// @file blends.hpp
/// Fillets and chamfers of the edges of solids (CUBIT's `tweak curve <ids> fillet|chamfer radius <r>`), on a
/// geom::Model. No OCCT type appears here (geom/src/blends.cpp, OCCT's BRepFilletAPI_MakeFillet / MakeChamfer).
///
/// Ids: each volume keeps its id and body; surfaces, curves and vertices that the blend leaves alone or only trims
/// keep their ids; the new blend faces and the curves and vertices they bring get fresh ids from the model's
/// registry (the same rule as booleans: docs/geometry.md). The blended curves vanish.
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"

namespace hexloom::geom {

/// `tweak curve <ids> fillet radius r`: round the curves (edges of solids) with a constant radius. Curves of several
/// volumes are filleted volume by volume. Throws GeometryError naming the curves and volume when a curve is not an
/// edge of exactly one solid (free, a sheet's, or merged between volumes), when r <= 0, or when OCCT cannot build the
/// blend (typically a radius larger than the faces next to the curves allow). @return the changed volume ids.
std::vector<int> fillet_curves(Model& m, const std::vector<int>& curves, double radius);

/// `tweak curve <ids> chamfer radius d`: cut the curves with a symmetric chamfer, distance d on both faces.
/// Same rules and errors as fillet_curves. @return the changed volume ids.
std::vector<int> chamfer_curves(Model& m, const std::vector<int>& curves, double distance);

}  // namespace hexloom::geom

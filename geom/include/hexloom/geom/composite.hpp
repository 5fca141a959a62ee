#pragma once
/// @file composite.hpp
/// Virtual topology, as CUBIT's `composite create curve|surface <ids>`: a composite curve is an ordered chain of
/// curves joined at vertices that only those curves use; a composite surface is a connected patch of faces of the
/// same volumes. A composite gets the next free id of its kind; the topology queries of geom::Model then show the
/// composite instead of its members (volume_curves, surface_loops, vertex_curves, ids, count, ...), so meshers see
/// one curve / one surface, while the members (and the hidden vertices and inner curves) stay addressable by id
/// (`exists`, evaluation, sets). A composite curve is parametrised by arc length: parameter range [0, length].
/// A composite surface evaluates through its first member (surface_point, surface_normal, uv) and projects onto
/// the closest member. Geometry operations that change a member drop the composite; compress_ids drops all.
/// docs/geometry.md section 2.10.
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"

namespace hexloom::geom {

/// `composite create curve <ids>`: @return the new curve id. Throws GeometryError (model unchanged) naming the
/// curves for: fewer than two curves, unknown or hidden ids, curves already in a composite, closed curves, curves
/// that do not form one chain, a joining vertex used by another curve, curves on different surfaces.
int composite_curves(Model& model, const std::vector<int>& curves);

/// `composite create surface <ids>`: @return the new surface id. Throws GeometryError (model unchanged) for: fewer
/// than two surfaces, unknown ids, surfaces already in a composite, periodic faces (seams) and faces with
/// degenerate edges, surfaces of different volumes, a patch that is not connected through shared curves (or only
/// touches at a vertex), orientations that disagree, and a patch that cannot be projected to one plane without
/// folding (normals more than 80 degrees from the mean normal, unless the member is below 2 % of the patch area).
int composite_surfaces(Model& model, const std::vector<int>& surfaces);

/// `composite delete curve|surface <id>`: the members come back. Throws if the id is not a composite (or a composite
/// curve still bounds a composite surface's loop... no: curves may be deleted independently).
void delete_composite(Model& model, EntityType type, int id);

/// True for the id of a composite curve or surface.
[[nodiscard]] bool is_composite(const Model& model, EntityType type, int id);
/// Members of a composite (curves in chain order; surfaces in the order given); empty if not a composite.
[[nodiscard]] std::vector<int> composite_members(const Model& model, EntityType type, int id);
/// The composite that hides an entity: a member curve or surface, a vertex inside a composite curve (Curve) or
/// surface (Surface), a curve inside a composite surface. 0 when the entity is not hidden.
[[nodiscard]] int composite_of(const Model& model, EntityType type, int id);
/// The member of a composite closest to p (a member curve or surface id).
[[nodiscard]] int composite_member_at(const Model& model, EntityType type, int composite, const Vec3& p);
/// Ids of all composites of a type (sorted).
[[nodiscard]] std::vector<int> composite_ids(const Model& model, EntityType type);
/// Mean normal of a composite surface (unit, oriented like surface_normal of its first member) and whether all
/// members lie in one plane.
[[nodiscard]] Vec3 composite_normal(const Model& model, int surface);
[[nodiscard]] bool composite_planar(const Model& model, int surface);
/// Unit normal of a composite surface at the closest point of its members to p (first volume's orientation).
[[nodiscard]] Vec3 composite_normal_at(const Model& model, int surface, const Vec3& p);

}  // namespace hexloom::geom

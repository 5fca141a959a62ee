#pragma once
/// @file construct.hpp
/// Bottom-up geometry (CUBIT's `create vertex|curve|surface|volume ...`) and sweeps of surfaces and curves
/// (`sweep surface|curve ...`), on a geom::Model. No OCCT type appears here (geom/src/construct.cpp,
/// geom/src/sweeps.cpp).
///
/// Free entities: a vertex or curve that no volume uses is *free*. It has an id in its type's id space like any
/// other (model.ids(), exists(), vertex_position(), curve_length(), ...). A surface made from vertices or curves is a
/// *sheet body*: a new body with one volume whose shape is the surface (volume_measure 0, surfaces = the sheet).
///
/// Ids (docs/geometry.md, "Bottom-up geometry"): free vertices and curves used to build a curve or a surface are
/// consumed and keep their ids; entities of volumes used as input are copied (new ids) and the volumes stay. New
/// curves and vertices are numbered in the order the new surface's loops meet them (cubit-ids.md R4). A sweep of a
/// sheet surface turns its sheet body into the solid (body, volume, the surface and its curves and vertices keep
/// their ids); a sweep of a surface of a solid builds a new body and leaves the solid alone.
#include <optional>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/geom/options.hpp"

namespace hexloom::geom {

/// `create vertex x y z`. @return the new vertex id.
int create_vertex(Model& m, const Vec3& p);

/// `create curve vertex a b`: a straight line. @return the new curve id. Throws if a == b or they coincide.
int create_line(Model& m, int a, int b);

/// `create curve arc three vertex a b c [full]`: the circular arc from a through b to c, or the full circle
/// through the three (starting at a). @return the curve id. Throws if the points are collinear.
int create_arc_three(Model& m, int a, int b, int c, bool full);

/// `create curve arc center vertex c a b [radius r] [normal nx ny nz] [full]`: the arc about centre c from
/// the direction of a to the direction of b, counter-clockwise about the normal (default: (a-c) x (b-c), the
/// shorter arc; required when a, c, b are collinear). The radius defaults to |a - c|. @return the curve id.
int create_arc_center(Model& m, int center, int a, int b, std::optional<double> radius,
                      std::optional<Vec3> normal, bool full);

/// `create curve spline vertex <ids>`: the B-spline interpolating the vertices in order (a closed spline when
/// the first and last id are equal). @return the curve id.
int create_spline(Model& m, const std::vector<int>& vertices);

/// `create curve circle radius r [center x y z] [normal nx ny nz]`: a full circle. @return the curve id.
int create_circle(Model& m, double radius, const Vec3& center, const Vec3& normal);

/// `create curve arc radius r center location x y z normal nx ny nz start angle a0 stop angle a1` (degrees,
/// measured from the x axis projected on the plane, or from the plane's first axis). @return the curve id.
int create_arc_radius(Model& m, double radius, const Vec3& center, const Vec3& normal, double start_deg,
                      double stop_deg);

/// `create surface vertex <ids>`: the planar polygon through the vertices in order. @return the surface id
/// (one new sheet body).
int create_surface_from_vertices(Model& m, const std::vector<int>& vertices);

/// `create surface curve <ids>`: the curves are joined into closed loops; nested planar loops make one surface
/// with holes per outer loop; a single non-planar loop is filled (OCCT's plate filling). @return the new surface
/// ids (one sheet body each), in the order of the loops' lowest curve id.
std::vector<int> create_surfaces_from_curves(Model& m, const std::vector<int>& curves);

/// `create planar surface with plane ...`: a rectangle on the plane covering the model's bounding box projected
/// onto it, extended by 10 % of its size on each side (a 2 x 2 square about the plane's point when the model is
/// empty). @return the surface id.
int create_planar_surface(Model& m, const Plane& plane);

/// `create midsurface volume <v> surface <a> <b>`: the mid surface of a plate between two parallel planar
/// surfaces a and b of volume v: the section of the volume by the plane halfway between them (a sheet body).
/// Other pairs are refused (OpenCASCADE has no general midsurface extraction). @return the new surface ids.
std::vector<int> create_midsurface(Model& m, int volume, int a, int b);

/// `create volume surface <ids> [heal]`: sew the surfaces into a closed solid (tolerance: the model's merge
/// tolerance, larger with heal). Sheet surfaces are consumed (their sheet bodies are replaced; ids kept), surfaces
/// of solids are copied. @return the new volume id.
int create_volume_from_surfaces(Model& m, const std::vector<int>& surfaces, bool heal);

/// `delete vertex|curve|surface <ids>`: free vertices, free curves (with their vertices that nothing else uses)
/// and sheet surfaces (their sheet bodies). Throws, naming the entity and its volume, for anything a solid uses.
void delete_free(Model& m, EntityType type, const std::vector<int>& ids);

/// True when no volume uses the vertex or curve (a free entity); a surface is free when it is a sheet body's.
[[nodiscard]] bool is_free(const Model& m, EntityType type, int id);
/// True when the volume is a sheet body's (no solid).
[[nodiscard]] bool is_sheet_volume(const Model& m, int volume);

/// How a sweep moves its profile.
struct SweepPath {
  enum class Kind { Vector, Perpendicular, Curve, Axis } kind = Kind::Vector;
  Vec3 vector;         ///< Vector: the direction (its length when distance is not given)
  std::optional<double> distance;  ///< Vector / Perpendicular: the distance along the direction / normal
  int curve = 0;       ///< Curve: the path curve id
  Vec3 point;          ///< Axis: a point of the axis
  Vec3 axis{0, 0, 1};  ///< Axis: the axis direction
  double angle_deg = 360;  ///< Axis: the angle (right-hand rule about `axis`)
};

/// `sweep surface <ids> {vector ... | perpendicular distance d | along curve c | axis p d angle a}`: each
/// surface becomes a volume. @return the volume ids (in surface order).
std::vector<int> sweep_surfaces(Model& m, const std::vector<int>& surfaces, const SweepPath& path);

/// `sweep curve <ids> {vector ... | along curve c | axis ...}`: each curve becomes a sheet surface (perpendicular
/// is refused: a curve has no normal). @return the new surface ids.
std::vector<int> sweep_curves(Model& m, const std::vector<int>& curves, const SweepPath& path);

}  // namespace hexloom::geom

#pragma once
/// @file sheets.hpp
/// 2-D models and the cuts beyond a plane: sheet primitives (`create surface rectangle|circle|ellipse`), webcuts
/// with a sphere, a tool body, a sheet or a surface extended, splits of surfaces and curves, and imprints of
/// curves on volumes. No OCCT type appears here (geom/src/sheets.cpp, geom/src/cuts.cpp).
///
/// A sheet body is a body whose volume is a face or a shell, no solid (construct.hpp): every Model transform,
/// boolean, webcut, imprint and merge takes it like a solid volume (the result of a boolean or a cut of a sheet is
/// sheets again, one body per connected piece).
#include <optional>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/construct.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/geom/options.hpp"

namespace hexloom::geom {

/// `create surface rectangle width w [height h] [xplane|yplane|zplane]`: a w x h rectangle centred at the origin in
/// the plane normal to `plane` (default zplane), its normal along +axis; width and height run along the plane's
/// two axes in cyclic order (zplane: x, y; xplane: y, z; yplane: z, x). @return the surface id (a new sheet body).
int create_surface_rectangle(Model& m, double width, double height, Axis plane = Axis::Z);

/// `create surface circle radius r [plane]`: a disk centred at the origin (1 surface, 1 curve, 1 vertex).
int create_surface_circle(Model& m, double radius, Axis plane = Axis::Z);

/// `create surface ellipse major radius a minor radius b [plane]`: an elliptic disk centred at the origin, the
/// major axis along the plane's first axis (zplane: x). Requires a >= b > 0.
int create_surface_ellipse(Model& m, double major_radius, double minor_radius, Axis plane = Axis::Z);

/// `webcut volume <ids> with sphere radius r [center x y z]`: per volume the piece outside the sphere keeps the id,
/// the pieces inside get new ids (new bodies). @return all resulting volume ids.
std::vector<int> webcut_sphere(Model& m, const std::vector<int>& volumes, double radius, const Vec3& center = {},
                               const WebcutOptions& options = {});

/// `webcut volume <ids> with tool [body] <tool>`: split by the tool volumes' boundaries (the tool stays). Per
/// volume the piece outside the tools keeps the id, the pieces inside get new ids.
std::vector<int> webcut_tool(Model& m, const std::vector<int>& volumes, const std::vector<int>& tool_volumes,
                             const WebcutOptions& options = {});

/// A primitive tool of `webcut ... with brick|cone|torus`, placed as CUBIT places its primitives (`brick`,
/// `frustum`/`cone`, `torus`) and then moved to `center`: a brick centred on `center` with its edges along x, y, z;
/// a frustum whose axis runs along `axis` from center - height/2 (the base, `radius`) to center + height/2 (the top,
/// `top_radius`; 0 is a cone); a torus about `axis` through `center`.
struct ToolPrimitive {
  enum class Kind { Brick, Frustum, Torus } kind = Kind::Brick;
  Vec3 center;
  Vec3 axis{0, 0, 1};  ///< frustum and torus
  Vec3 size;           ///< brick: the extents along x, y, z
  double radius = 0, top_radius = 0, height = 0;  ///< frustum
  double major_radius = 0, minor_radius = 0;      ///< torus
};

/// `webcut volume <ids> with brick|cone|torus ...`: split by the primitive's boundary, as `with tool` by a volume
/// of that shape (nothing is added to the model). Per volume the piece outside keeps the id (R10, result 1 = body -
/// tool); the pieces inside get new volumes in new bodies. Throws, naming the size, for a degenerate primitive.
std::vector<int> webcut_primitive(Model& m, const std::vector<int>& volumes, const ToolPrimitive& tool,
                                  const WebcutOptions& options = {});

/// Where the sweep of a webcut ends: where the path ends (Path: a vector's distance, or through_all without one; the
/// whole curve), at a surface (`stop surface <id>`: the surface's underlying surface, extended over the sweep as
/// `sheet extended` does) or at the next surface of each volume cut (`up_to_next`).
struct SweepStop {
  enum class Kind { Path, Surface, UpToNext } kind = Kind::Path;
  int surface = 0;  ///< Kind::Surface
};

/// `webcut volume <ids> sweep surface <ids> {vector <x> <y> <z> [distance <d>] [through_all] | along curve <id>}
/// [stop surface <id> | up_to_next]`: split by the solid that the surfaces sweep along the path. A vector path
/// (SweepPath::Kind::Vector) goes over its distance or, without one (through_all, the default), through everything
/// cut; a curve path (Kind::Curve) is a pipe along the whole curve (the surfaces should sit at the curve's start, as
/// for `sweep surface ... along curve`). Other path kinds are refused. With a stop (no distance then), the swept
/// solid is cut by the stop surface, or for each volume by that volume's surfaces, and only its part next to the
/// swept surface is kept (up_to_next: the sweep ends at the first surface of the volume it meets after leaving the
/// swept surface; a swept surface outside a volume therefore ends at the volume's near side and leaves it uncut).
/// Per volume the piece outside the swept solid keeps the id (R10); the pieces inside get new ids. The surfaces
/// and the curve stay.
std::vector<int> webcut_sweep(Model& m, const std::vector<int>& volumes, const std::vector<int>& surfaces,
                              const SweepPath& path, const SweepStop& stop = {}, const WebcutOptions& options = {});

/// `webcut volume <ids> with sheet {body|surface} <ids>`: split by the surfaces as they are (the sheets stay; a
/// sheet that does not cut a volume through leaves it unchanged). Per volume the piece on the positive side of the
/// first surface's normal keeps the id. With `extended`, each surface is first extended to its whole underlying
/// surface, as CUBIT's `with sheet extended from surface <id>`: planes, and cylinders and cones along their axis, as
/// far as the volume reaches (a cone up to its apex); spheres, tori and B-splines over their whole parameter range.
std::vector<int> webcut_sheet(Model& m, const std::vector<int>& volumes, const std::vector<int>& surfaces,
                              bool extended, const WebcutOptions& options = {});

/// `split surface <id> across location position <p1> location position <p2>` / `across pair vertex <a> <b>`: split
/// the surface along the curve between two points of its boundary (the straight line in the surface's parameter
/// plane: a straight segment on a plane). Every volume the surface bounds is rebuilt (merges kept); the boundary
/// curves the ends fall inside are split too. Ids: as the model's commit gives them (Model::Impl::commit). Throws, naming the
/// point, when an end is not on the surface's boundary or when the line does not split the surface.
/// @return the ids of the pieces.
std::vector<int> split_surface(Model& m, int surface, const Vec3& p1, const Vec3& p2);

/// `split curve <id> at position x y z` (the closest point of the curve) or `split curve <id> fraction f` (of its
/// length from the start vertex): the curve becomes two new curves meeting at a new vertex, in every volume or sheet
/// that uses it. Free curves are refused. @return the ids of the two pieces.
std::vector<int> split_curve(Model& m, int curve, const Vec3& at);

/// `imprint volume <ids> with curve <ids>`: imprint the curves on the volumes (solids or sheets): faces a curve
/// lies on are split where it runs across them, curves it crosses are split at the crossing. The curves stay.
void imprint_curves(Model& m, const std::vector<int>& volumes, const std::vector<int>& curves);

}  // namespace hexloom::geom

#pragma once
/// @file model.hpp
/// The geometry model: OpenCASCADE solids behind CUBIT-style integer ids. No OCCT type appears in
/// this header; the rest of hexloom sees ids and plain queries (the meshers' interface).
///
/// Ids: each entity type (body, volume, surface, curve, vertex) has its own id space starting at 1.
/// A body holds one or more volumes; primitives create one body with one volume of the same id.
/// Seam curves of periodic faces (and vertices used only by seams) get negative "hidden" ids: they are
/// not listed by ids()/count()/volume_curves()/surface_curves(), matching CUBIT's counts (cylinder 3/2/2,
/// sphere 1/0/0, torus 1/0/0), but they appear in surface_loops() and every curve query accepts them.
/// Merged entities: one id shared by several volumes (surface_volumes() lists them). See docs/geometry.md.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/options.hpp"

namespace hexloom::geom {

enum class EntityType { Body = 4, Volume = 3, Surface = 2, Curve = 1, Vertex = 0 };
std::string to_string(EntityType t);

/// Surface kinds as far as meshers care.
enum class SurfaceKind { Plane, Cylinder, Cone, Sphere, Torus, BSpline, Other };
enum class CurveKind { Line, Circle, Ellipse, BSpline, Other };

/// A curve used by a surface loop, in the loop's direction.
struct CurveUse {
  int curve = 0;
  bool forward = true;  ///< true when the loop runs from the curve's start vertex to its end vertex
};

struct UVBox { double u0 = 0, u1 = 0, v0 = 0, v1 = 0; };

/// Closest-point projection onto a surface or curve.
struct Projection {
  Vec3 point;
  double u = 0, v = 0;  ///< surface (u,v), or curve parameter in u
  double distance = 0;
  /// Composite surfaces: the member face the point lies on and its (u, v) there (u, v above are on the first member).
  int member = 0;
  double member_u = 0, member_v = 0;
};

class Model {
 public:
  Model();
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// Remove everything; ids restart at 1.
  void reset();

  // ---- creation (each returns the new volume id) ----
  /// Brick centred at the origin. Surface ids 1 +z, 2 -z, 3 -y, 4 -x, 5 +y, 6 +x.
  int brick(double x, double y, double z);

  // ---- topology ----
  [[nodiscard]] std::vector<int> ids(EntityType t) const;
  [[nodiscard]] bool exists(EntityType t, int id) const;
  /// Surfaces bounding a volume, in id order.
  [[nodiscard]] std::vector<int> volume_surfaces(int volume) const;
  /// Curves of a volume / surface, vertices of a volume / surface / curve (sorted ids).
  [[nodiscard]] std::vector<int> volume_curves(int volume) const;
  [[nodiscard]] std::vector<int> surface_curves(int surface) const;
  [[nodiscard]] std::vector<int> volume_vertices(int volume) const;
  [[nodiscard]] std::vector<int> surface_vertices(int surface) const;
  /// Start and end vertex of a curve (equal for a closed curve).
  [[nodiscard]] std::array<int, 2> curve_vertices(int curve) const;
  /// Volumes a surface bounds (two after a merge), surfaces a curve bounds, curves at a vertex.
  [[nodiscard]] std::vector<int> surface_volumes(int surface) const;
  [[nodiscard]] std::vector<int> curve_surfaces(int curve) const;
  [[nodiscard]] std::vector<int> vertex_curves(int vertex) const;
  /// Loops of a surface, outer loop first; each loop counter-clockwise about the surface normal.
  /// Seam curves of periodic faces appear twice (once each way); degenerate curves are left out.
  [[nodiscard]] std::vector<std::vector<CurveUse>> surface_loops(int surface) const;
  /// +1 when the surface's normal (as returned by surface_normal) points out of the volume, -1 if into it.
  [[nodiscard]] int surface_sense(int surface, int volume) const;
  /// The body that holds a volume.
  [[nodiscard]] int volume_body(int volume) const;

  // ---- measures ----
  [[nodiscard]] double volume_measure(int volume) const;
  [[nodiscard]] double surface_area(int surface) const;
  [[nodiscard]] double curve_length(int curve) const;
  [[nodiscard]] BBox bbox(EntityType t, int id) const;
  [[nodiscard]] BBox model_bbox() const;

  // ---- evaluation (the meshers' interface) ----
  [[nodiscard]] Vec3 vertex_position(int vertex) const;
  [[nodiscard]] CurveKind curve_kind(int curve) const;
  /// Point at arc length s from the curve's start vertex (0 <= s <= length).
  [[nodiscard]] Vec3 curve_point_at_length(int curve, double s) const;
  /// Arc length from the start vertex to the closest point of the curve to p.
  [[nodiscard]] double curve_length_at_point(int curve, const Vec3& p) const;
  [[nodiscard]] Projection project_to_curve(int curve, const Vec3& p) const;
  [[nodiscard]] SurfaceKind surface_kind(int surface) const;
  [[nodiscard]] UVBox surface_uv_bounds(int surface) const;
  [[nodiscard]] Vec3 surface_point(int surface, double u, double v) const;
  /// Unit normal at (u,v), oriented as the face is used in its first volume (outward there).
  [[nodiscard]] Vec3 surface_normal(int surface, double u, double v) const;
  /// Closest point on the (trimmed) surface; u is normalised into the face's UV range on periodic faces.
  [[nodiscard]] Projection project_to_surface(int surface, const Vec3& p) const;
  /// The same, starting the search from `previous`, the projection of a point nearby (a node's before a smoothing
  /// step): a Newton step from its (u, v) instead of the global search over the surface, which on a B-spline face
  /// costs a scan of its sample grid per call; the global search when the step fails. On a composite surface the step
  /// is on the member of `previous`, and the global search over the members when its foot leaves that member's trim.
  [[nodiscard]] Projection project_to_surface_near(int surface, const Vec3& p, const Projection& previous) const;
  /// UV of a point on the surface (fast inverse; handles periodic and singular surfaces).
  [[nodiscard]] std::array<double, 2> surface_uv(int surface, const Vec3& p) const;
  [[nodiscard]] bool surface_u_periodic(int surface) const;
  [[nodiscard]] bool surface_v_periodic(int surface) const;
  /// Interior angle (radians) of a surface loop at a vertex, measured on the surface.
  [[nodiscard]] double vertex_angle(int surface, int vertex) const;

  // ---- more primitives (centred at the origin, axis along z; each returns the new volume id) ----
  /// `cylinder height h radius r`. Surface ids: 1 top (+z), 2 bottom (-z), 3 lateral.
  int cylinder(double height, double radius);
  /// `cylinder height h major radius a minor radius b`: elliptic, a along x, b along y.
  int cylinder(double height, double major_radius, double minor_radius);
  /// `sphere radius r [inner radius ri] [xpositive|xnegative] [ypositive|...] [zpositive|...]`.
  int sphere(double radius, const SphereOptions& options = {});
  /// `torus major radius R minor radius r` about the z axis (requires R > r > 0).
  int torus(double major_radius, double minor_radius);
  /// `frustum height h radius r [top t]` (t = 0: cone). Surface ids: 1 top (if t>0), then bottom, lateral.
  int frustum(double height, double radius, double top);
  /// `frustum height h major radius a minor radius b top t`: elliptic; the top ellipse is scaled by t/a.
  int frustum(double height, double major_radius, double minor_radius, double top);
  /// `prism height h sides n radius r`: regular n-gon (circumradius r, a vertex on +x) extruded along z.
  int prism(double height, int sides, double radius);
  /// `prism height h sides n major radius a minor radius b`: the n-gon scaled by a along x and b along y.
  int prism(double height, int sides, double major_radius, double minor_radius);
  /// `pyramid height h sides n radius r [top t]`: bottom n-gon of circumradius r, top n-gon of radius t (0: apex).
  int pyramid(double height, int sides, double radius, double top);
  /// `pyramid height h sides n major a minor b [top t]`: top scaled by t/a.
  int pyramid(double height, int sides, double major_radius, double minor_radius, double top);

  // ---- bodies ----
  /// Volumes of a body (sorted). Throws GeometryError if the body does not exist.
  [[nodiscard]] std::vector<int> body_volumes(int body) const;
  /// Volumes of several bodies (sorted, unique): convert `body <ids>` to volume ids for every command below.
  [[nodiscard]] std::vector<int> bodies_volumes(const std::vector<int>& bodies) const;

  // ---- transforms (volume ids; use bodies_volumes() for bodies). Each returns the transformed volume ids:
  // ---- the copies (new ids) when options.copy, else the moved volumes (include_merged ones included).
  /// `move x dx y dy z dz` (relative).
  std::vector<int> move(const std::vector<int>& volumes, const Vec3& delta, const TransformOptions& options = {});
  /// `move ... location x y z`: translate so the centre of the volumes' bounding box lands on `location`.
  std::vector<int> move_to(const std::vector<int>& volumes, const Vec3& location,
                           const TransformOptions& options = {});
  /// `rotate ... angle a about x|y|z` (degrees, right-hand rule, axis through `center`, default origin).
  std::vector<int> rotate(const std::vector<int>& volumes, double angle_deg, Axis axis, const Vec3& center = {},
                          const TransformOptions& options = {});
  /// `rotate ... about <dx dy dz> angle a` / `about origin <p> direction <d>`: arbitrary axis through `center`.
  std::vector<int> rotate(const std::vector<int>& volumes, double angle_deg, const Vec3& axis_direction,
                          const Vec3& center = {}, const TransformOptions& options = {});
  /// `reflect x|y|z` / `reflect nx ny nz`: mirror in the plane through `point` (default origin) normal to `normal`.
  std::vector<int> reflect(const std::vector<int>& volumes, const Vec3& normal, const Vec3& point = {},
                           const TransformOptions& options = {});
  /// `scale s [about x y z]`: uniform scale about a point (default origin). s > 0.
  std::vector<int> scale(const std::vector<int>& volumes, double factor, const Vec3& about = {},
                         const TransformOptions& options = {});
  /// `scale x sx y sy z sz [about ...]`: per-axis scale (planes stay planes; curved faces become B-splines).
  std::vector<int> scale(const std::vector<int>& volumes, const Vec3& factors, const Vec3& about,
                         const TransformOptions& options = {});
  /// `volume <ids> copy`: in-place copies, each source body -> one new body. @return new volume ids.
  std::vector<int> copy(const std::vector<int>& volumes);
  /// The volumes merged with the given ones, transitively, including them (what include_merged moves).
  [[nodiscard]] std::vector<int> merged_closure(const std::vector<int>& volumes) const;

  // ---- booleans (volume ids) ----
  /// `subtract <tools> from <blanks> [keep|keep_tool] [imprint]`: each blank minus all tools. A blank keeps its
  /// id (unless keep), extra pieces get the next ids; tools are deleted unless keep/keep_tool. @return result ids.
  std::vector<int> subtract(const std::vector<int>& tools, const std::vector<int>& blanks,
                            const BooleanOptions& options = {});
  /// `unite <ids> [with <ids>] [keep]`: one body; the result gets the next free id (see BooleanOptions).
  std::vector<int> unite(const std::vector<int>& volumes, const BooleanOptions& options = {});
  /// `intersect <ids> [keep]`: common part; keeps the lowest input id unless keep.
  std::vector<int> intersect(const std::vector<int>& volumes, const BooleanOptions& options = {});

  // ---- webcut ----
  /// `webcut volume <ids> [with] plane ...`: split by the plane. Per volume, the piece on the positive side of
  /// the normal keeps the id, the other piece gets the next id in a new body. @return all resulting volume ids.
  std::vector<int> webcut(const std::vector<int>& volumes, const Plane& plane, const WebcutOptions& options = {});
  /// `webcut volume <ids> [with] cylinder radius r axis <dir> [center x y z]`: split by an infinite cylinder.
  /// Per volume, the piece outside the cylinder keeps the id; pieces inside get the next ids (new bodies).
  std::vector<int> webcut_cylinder(const std::vector<int>& volumes, double radius, const Vec3& axis,
                                   const Vec3& center = {}, const WebcutOptions& options = {});
  /// The plane of a planar surface (`webcut ... plane surface <id>`), oriented like surface_normal; nullopt if
  /// the surface is not planar.
  [[nodiscard]] std::optional<Plane> surface_plane(int surface) const;

  // ---- imprint / merge ----
  /// `imprint volume <ids>`: split faces/edges where the volumes touch (overlapping volumes are an error).
  void imprint(const std::vector<int>& volumes);
  /// `imprint all`.
  void imprint_all();
  /// `merge volume <ids>`: give coincident surfaces, curves and vertices of different volumes one id each.
  /// @return the number of surface merges made.
  int merge(const std::vector<int>& volumes);
  /// `merge all`.
  int merge_all();
  /// `merge surface|curve|vertex <ids>` (and `merge all surface` with all ids): merge each listed entity with
  /// its coincident match in another volume; a surface brings its curves and vertices, a curve its vertices.
  /// Body/Volume forward to merge(). @return the number of surface merges made.
  int merge_entities(EntityType type, const std::vector<int>& ids);
  /// `<type> <ids> merge off|on`: exclude (or re-admit) entities from every later merge. Body/Volume apply to
  /// all their surfaces, curves and vertices.
  void set_mergeable(EntityType type, const std::vector<int>& ids, bool mergeable);
  /// `merge tolerance t` (default 5e-4, floor 1e-6 as CUBIT).
  void set_merge_tolerance(double tolerance);
  [[nodiscard]] double merge_tolerance() const;
  /// `unmerge all`: every volume gets its own ids for formerly shared entities.
  void unmerge_all();

  // ---- CAD exchange ----
  /// `import step|iges|brep "<file>" [heal|noheal]`. The model keeps the file's length unit (numbers as written
  /// in the file). Throws GeometryError naming the file if it is missing, unreadable or holds no solid.
  ImportResult import_file(const std::string& path, const ImportOptions& options = {});
  /// `export step|iges|brep "<file>" [overwrite]`: the given volumes (all if empty), written to a temporary file
  /// then renamed. Throws if the file exists and !overwrite, or on write failure.
  void export_file(const std::string& path, const std::vector<int>& volumes = {}, const ExportOptions& options = {});
  /// Length unit of the model ("" until a file with a unit is imported; exports use "MM" then).
  [[nodiscard]] std::string model_unit() const;

  // ---- ids, names, deletion, listing ----
  /// Number of (visible) entities of a type: `NumVolumes()` etc.
  [[nodiscard]] int count(EntityType t) const;
  /// Id of the last created entity of a type (`Id("volume")`), 0 if none yet.
  [[nodiscard]] int last_id(EntityType t) const;
  /// `compress ids`: renumber every id space densely 1..n keeping the order (hidden ids -1..-m). @return old id ->
  /// new id of every visible entity, per type (index int(EntityType)), so that what refers to ids outside the model
  /// (groups, blocks, side sets, mesh settings) can follow its entities.
  std::array<std::map<int, int>, 5> compress_ids();
  /// `delete volume <ids>`: removes the volumes (and bodies left empty) and entities no longer used.
  void delete_volumes(const std::vector<int>& volumes);
  /// `delete body <ids>`.
  void delete_bodies(const std::vector<int>& bodies);
  /// `<type> <id> name "<name>"`: names are case-insensitive; valid = [A-Za-z_][A-Za-z0-9._@]*. If another
  /// entity of the type has the name, the new one gets name@A, name@B, ... @return the name given.
  /// `name "default"` or an empty name removes the name.
  std::string set_name(EntityType t, int id, const std::string& name);
  /// Name of an entity ("" if none).
  [[nodiscard]] std::string name(EntityType t, int id) const;
  /// Id of the entity with this name (case-insensitive), if any.
  [[nodiscard]] std::optional<int> find_by_name(EntityType t, const std::string& name) const;
  /// True if `name` is a valid entity name.
  [[nodiscard]] static bool valid_name(const std::string& name);
  /// `list volume|surface|curve|vertex|body <id>`: multi-line description (type, bbox, measure, owners, children).
  [[nodiscard]] std::string describe(EntityType t, int id) const;
  /// One line for `list <type> all` (docs/ids.md): id, name, kind, centroid (surfaces: and the normal at an
  /// interior point, oriented out of the first volume; curves: the midpoint), size and owner volumes.
  [[nodiscard]] std::string summary(EntityType t, int id) const;
  /// Volumes an entity belongs to (several for a merged one; free curves and vertices: none).
  [[nodiscard]] std::vector<int> owner_volumes(EntityType t, int id) const;
  /// `list model`: counts and one line per body/volume.
  [[nodiscard]] std::string describe_model() const;

  // ---- more meshers' queries ----
  /// Hidden seam curves (negative ids) of a surface; empty for non-periodic faces.
  [[nodiscard]] std::vector<int> surface_seams(int surface) const;
  /// True for a seam (a curve used twice by one face, hidden id).
  [[nodiscard]] bool curve_is_seam(int curve) const;
  /// Degenerate edges of a face (sphere poles, cone apex). Such edges have no curve id.
  [[nodiscard]] std::vector<SurfaceSingularity> surface_singularities(int surface) const;
  /// Period in u / v (0 if not periodic).
  [[nodiscard]] double surface_u_period(int surface) const;
  [[nodiscard]] double surface_v_period(int surface) const;
  /// Classify a UV point against the trimmed face.
  [[nodiscard]] PointClass classify_uv(int surface, double u, double v) const;
  /// Classify a 3D point against a volume (tolerance `tol` for On).
  [[nodiscard]] PointClass classify_point(int volume, const Vec3& p, double tol = 1e-7) const;
  /// Curve parameter range [t0, t1] and point / unit tangent at parameter t (FORWARD sense).
  [[nodiscard]] std::array<double, 2> curve_parameter_range(int curve) const;
  [[nodiscard]] Vec3 curve_point(int curve, double t) const;
  [[nodiscard]] Vec3 curve_tangent(int curve, double t) const;
  /// Parameter of the closest point of the curve to p.
  [[nodiscard]] double curve_parameter(int curve, const Vec3& p) const;
  /// Arc length between two parameters.
  [[nodiscard]] double curve_length_between(int curve, double t0, double t1) const;
  /// True when the curve's start and end vertices are the same (full circle, seam of a torus).
  [[nodiscard]] bool curve_is_closed(int curve) const;
  /// UV of a curve point at parameter t on a surface, using the pcurve of the given use (`forward` picks the
  /// side of a seam: forward use / reversed use as listed by surface_loops).
  [[nodiscard]] std::array<double, 2> curve_uv_on_surface(int curve, int surface, double t, bool forward = true) const;
  /// An interior point of the face (UV and 3D), e.g. for sense tests.
  [[nodiscard]] Projection surface_interior_point(int surface) const;
  /// Derivatives dS/du, dS/dv at (u,v) (for Jacobians; zero length at a singular point).
  [[nodiscard]] std::array<Vec3, 2> surface_derivatives(int surface, double u, double v) const;
  /// Unit normal pointing out of `volume` at (u,v) of `surface` (= surface_normal * surface_sense).
  [[nodiscard]] Vec3 surface_normal_out_of(int surface, int volume, double u, double v) const;

  /// Opaque access for geom-internal code (the OCCT shapes). Not usable outside geom/.
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Consistency of the model: every solid passes BRepCheck, every sub-shape has an id, merged aliases coincide,
/// ids are unique within a volume. @return the list of problems (empty when valid).
std::vector<std::string> check_valid(const Model& model);

}  // namespace hexloom::geom

namespace hexloom {
/// `hexloom::check_valid(model)`, next to the mesh overloads.
using geom::check_valid;
}  // namespace hexloom

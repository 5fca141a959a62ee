// 2-D models and cuts: `create surface rectangle|circle|ellipse`, `webcut` in every form (plane, the short
// `webcut body all xplane`, cylinder, sphere, tool, sheet, extended sheet). The work is done by geom::Model and
// hexloom/geom/sheets.hpp; this file only parses the CUBIT syntax.
#include <fmt/format.h>

#include <algorithm>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/construct.hpp"
#include "hexloom/geom/sheets.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

using geom::Axis;
using geom::EntityType;

namespace {

/// `[xplane|yplane|zplane]` at the end of a sheet primitive (default zplane).
Axis plane_word(Args& a, std::optional<Axis>& plane) {
  int k = a.choose({"xplane", "yplane", "zplane"});
  if (k < 0) return plane.value_or(Axis::Z);
  plane = static_cast<Axis>(k);
  return *plane;
}

/// The webcut tool forms after the volumes (and an optional `with`).
struct WebcutSpec {
  enum class Kind { Plane, Cylinder, Sphere, Tool, Sheet, Sweep, Primitive } kind = Kind::Plane;
  geom::Plane plane;
  double radius = 0;
  Vec3 axis{0, 0, 1}, center;
  std::vector<int> tools;  ///< tool volumes, or sheet surfaces
  bool extended = false;
  geom::SweepPath sweep;  ///< the sweep's path (a vector, distance none: through_all; or a curve)
  geom::SweepStop stop;   ///< where the sweep stops
  geom::ToolPrimitive primitive;
};

/// `brick|cone|torus` tool options, in any order, up to the first word that is not one (the webcut options):
/// brick `[center|location <loc>] {width|x} <w> [{depth|y} <d>] [{height|z} <h>]` (a cube when only the width is
/// given, as `brick x <w>`); cone `[center|location <loc>] [axis|direction <dir>] {height|z} <h> radius <r>
/// [top [radius] <t>]` (CUBIT's frustum; top 0 by default: a cone); torus `[center|location <loc>] [axis|direction
/// <dir>] major [radius] <R> minor [radius] <r>`.
geom::ToolPrimitive primitive_spec(Session& s, Args& a, geom::ToolPrimitive::Kind kind, const std::string& cmd) {
  using K = geom::ToolPrimitive::Kind;
  geom::ToolPrimitive t;
  t.kind = kind;
  std::optional<double> w, d, h, r, R;
  while (!a.done()) {
    int o = a.choose({"center", "location", "axis", "direction", "width", "x", "depth", "y", "height", "z", "radius",
                      "top", "major", "minor"});
    if (o == 0 || o == 1) t.center = location_spec(s, a, cmd);
    else if ((o == 2 || o == 3) && kind != K::Brick) t.axis = direction_spec(s, a, cmd);
    else if ((o == 4 || o == 5) && kind == K::Brick) w = a.number("width");
    else if ((o == 6 || o == 7) && kind == K::Brick) d = a.number("depth");
    else if ((o == 8 || o == 9) && kind != K::Torus) h = a.number("height");
    else if (o == 10 && kind == K::Frustum) r = a.number("radius");
    else if (o == 11 && kind == K::Frustum) { a.accept("radius"); t.top_radius = a.number("top radius"); }
    else if (o == 12 && kind == K::Torus) { a.accept("radius"); R = a.number("major radius"); }
    else if (o == 13 && kind == K::Torus) { a.accept("radius"); r = a.number("minor radius"); }
    else if (o >= 0) {
      a.back();
      a.unexpected(kind == K::Brick ? "center, width, depth or height" : kind == K::Frustum
                   ? "center, axis, height, radius or top" : "center, axis, major radius or minor radius");
    } else break;  // the webcut options
  }
  if (kind == K::Brick) {
    if (!w) throw JournalError(fmt::format("{}: missing 'width <w>' of the brick", cmd));
    t.size = {*w, d.value_or(*w), h.value_or(*w)};
  } else if (kind == K::Frustum) {
    if (!h || !r) throw JournalError(fmt::format("{}: the cone needs 'height <h>' and 'radius <r>'", cmd));
    t.height = *h;
    t.radius = *r;
  } else {
    if (!R || !r) throw JournalError(fmt::format("{}: the torus needs 'major radius <R>' and 'minor radius <r>'", cmd));
    t.major_radius = *R;
    t.minor_radius = *r;
  }
  return t;
}

WebcutSpec webcut_spec(Session& s, Args& a, const std::string& cmd) {
  WebcutSpec w;
  a.accept("with");
  int k = a.choose({"plane", "xplane", "yplane", "zplane", "cylinder", "sphere", "tool", "sheet", "sweep", "general",
                    "brick", "cone", "torus"});
  if (k == 0 || k == 9) {  // `[general] plane <plane>`
    if (k == 9) a.expect("plane");
    w.plane = plane_spec(s, a, cmd);
  } else if (k >= 1 && k <= 3) {  // the short form: `webcut body all xplane [offset d]`
    double off = a.accept("offset") ? a.number("offset") : 0.0;
    w.plane = geom::Plane::axis_plane(static_cast<Axis>(k - 1), off);
  } else if (k == 4 || k == 5) {
    w.kind = k == 4 ? WebcutSpec::Kind::Cylinder : WebcutSpec::Kind::Sphere;
    bool have_r = false;
    while (!a.done()) {
      int o = a.choose({"radius", "axis", "center"});
      if (o == 0) { w.radius = a.number("radius"); have_r = true; }
      else if (o == 1 && k == 4) w.axis = direction_spec(s, a, cmd);
      else if (o == 2) { a.accept("location"); w.center = three_numbers(a, "center"); }
      else break;  // the options
    }
    if (!have_r) throw JournalError(fmt::format("{}: missing 'radius <r>' of the {}", cmd, k == 4 ? "cylinder" : "sphere"));
  } else if (k == 6) {
    w.kind = WebcutSpec::Kind::Tool;
    EntityType t = EntityType::Body;
    int e = a.choose({"body", "volume"});
    if (e == 1) t = EntityType::Volume;
    w.tools = volumes_of(s, s.parse_ids(a, t), cmd);
  } else if (k == 7) {
    w.kind = WebcutSpec::Kind::Sheet;
    if (a.accept("extended")) {
      w.extended = true;
      a.accept("from");
      a.expect("surface");
      w.tools = s.parse_ids(a, EntityType::Surface).ids;
    } else {
      int e = a.choose({"body", "volume", "surface"});
      if (e < 0) a.unexpected("body, volume, surface or extended");
      if (e == 2) {
        w.tools = s.parse_ids(a, EntityType::Surface).ids;
      } else {
        for (int v : volumes_of(s, s.parse_ids(a, e == 0 ? EntityType::Body : EntityType::Volume), cmd)) {
          if (!geom::is_sheet_volume(s.model, v))
            throw JournalError(fmt::format("{}: volume {} is a solid, not a sheet body (use 'with tool volume {}')", cmd,
                                           v, v));
          for (int f : s.model.volume_surfaces(v)) w.tools.push_back(f);
        }
      }
    }
    if (w.tools.empty()) throw JournalError(fmt::format("{}: the sheet has no surface", cmd));
  } else if (k == 8) {
    // `sweep surface <ids> vector <x> <y> <z> [distance <d>] [through_all]`
    w.kind = WebcutSpec::Kind::Sweep;
    a.expect("surface");
    w.tools = s.parse_ids(a, EntityType::Surface).ids;
    int f = a.choose({"vector", "along", "direction"});
    if (f == 1) {
      a.expect("curve");
      w.sweep.kind = geom::SweepPath::Kind::Curve;
      w.sweep.curve = a.integer("path curve id");  // geom says when it does not exist
    } else if (f >= 0) {
      w.sweep.vector = three_numbers(a, "sweep vector");
      if (norm(w.sweep.vector) == 0) throw JournalError(fmt::format("{}: the sweep vector is zero", cmd));
    } else {
      a.unexpected("vector <x> <y> <z> or along curve <id>");
    }
    while (!a.done()) {
      int o = a.choose({"distance", "through_all", "stop", "up_to_next"});
      if (o == 0 && f == 1) throw JournalError(fmt::format("{}: a sweep along a curve has no distance", cmd));
      if (o == 0) w.sweep.distance = a.number("sweep distance");
      else if (o == 1) w.sweep.distance.reset(), w.stop = {};
      else if (o == 2) {
        a.expect("surface");
        w.stop = {geom::SweepStop::Kind::Surface, a.integer("stop surface id")};
      } else if (o == 3) w.stop = {geom::SweepStop::Kind::UpToNext, 0};
      else break;  // the options
    }
  } else if (k >= 10) {  // brick, cone, torus
    w.kind = WebcutSpec::Kind::Primitive;
    using PK = geom::ToolPrimitive::Kind;
    w.primitive = primitive_spec(s, a, k == 10 ? PK::Brick : k == 11 ? PK::Frustum : PK::Torus, cmd);
  } else {
    a.unexpected("plane, xplane, yplane, zplane, cylinder, sphere, tool, sheet or sweep");
  }
  return w;
}

/// `group_results`: a new group holding the result volumes. @return its id.
int group_results(Session& s, const std::vector<int>& vols) {
  const int id = s.next_group_id++;
  Group g{id, fmt::format("webcut_group{}", id), {}};
  for (int v : vols) g.members.geometry.push_back({EntityType::Volume, v});
  s.groups[id] = g;
  return id;
}

}  // namespace

void register_cut_commands(std::vector<CommandDef>& t) {
  t.push_back({{"create", "surface", "rectangle"},
               "create surface rectangle width <w> [height <h>] [xplane|yplane|zplane]",
               "A w x h rectangle centred at the origin (a sheet body; a width alone makes a square) in the plane "
               "normal to the axis (default zplane), its normal along +axis; width and height run along x, y "
               "(zplane), y, z (xplane) or z, x (yplane).",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> w, h;
                 std::optional<Axis> plane;
                 while (!a.done()) {
                   int k = a.choose({"width", "height", "xplane", "yplane", "zplane"});
                   if (k == 0) w = a.number("width");
                   else if (k == 1) h = a.number("height");
                   else if (k >= 2) plane = static_cast<Axis>(k - 2);
                   else a.unexpected("width, height, xplane, yplane or zplane");
                 }
                 if (!w) throw JournalError("create surface rectangle: missing 'width <w>'");
                 int f = geom::create_surface_rectangle(s.model, *w, h.value_or(*w), plane.value_or(Axis::Z));
                 log::info("geom", "Created surface {} (body {})", f, s.model.volume_body(s.model.surface_volumes(f)[0]));
               }});
  t.push_back({{"create", "surface", "circle"}, "create surface circle radius <r> [xplane|yplane|zplane]",
               "A disk of radius r centred at the origin (a sheet body: one surface, one curve, one vertex) in the "
               "plane normal to the axis (default zplane).",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> r;
                 std::optional<Axis> plane;
                 while (!a.done()) {
                   if (a.accept("radius")) { r = a.number("radius"); continue; }
                   std::optional<Axis> before = plane;
                   plane_word(a, plane);
                   if (plane == before) a.unexpected("radius, xplane, yplane or zplane");
                 }
                 if (!r) throw JournalError("create surface circle: missing 'radius <r>'");
                 int f = geom::create_surface_circle(s.model, *r, plane.value_or(Axis::Z));
                 log::info("geom", "Created surface {}", f);
               }});
  t.push_back({{"create", "surface", "ellipse"},
               "create surface ellipse major [radius] <a> minor [radius] <b> [xplane|yplane|zplane]",
               "An elliptic disk centred at the origin (a sheet body), the major axis along the plane's first axis "
               "(x for zplane, y for xplane, z for yplane).",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> ma, mi;
                 std::optional<Axis> plane;
                 while (!a.done()) {
                   int k = a.choose({"major", "minor", "xplane", "yplane", "zplane"});
                   if (k == 0) { a.accept("radius"); ma = a.number("major radius"); }
                   else if (k == 1) { a.accept("radius"); mi = a.number("minor radius"); }
                   else if (k >= 2) plane = static_cast<Axis>(k - 2);
                   else a.unexpected("major radius, minor radius or a plane");
                 }
                 if (!ma || !mi) throw JournalError("create surface ellipse: needs 'major radius <a>' and 'minor radius <b>'");
                 int f = geom::create_surface_ellipse(s.model, *ma, *mi, plane.value_or(Axis::Z));
                 log::info("geom", "Created surface {}", f);
               }});

  t.push_back({{"webcut"},
               "webcut {volume|body} <ids> [with] {[general] plane <plane> [rotate <a> about x|y|z [center <x> <y> <z>]] | "
               "xplane|yplane|zplane [offset <d>] | cylinder radius <r> axis <dir> [center <x> <y> <z>] "
               "| sphere radius <r> [center <x> <y> <z>] | brick [center <loc>] width <w> [depth <d>] [height <h>] | "
               "cone [center <loc>] [axis <dir>] height <h> radius <r> [top <t>] | torus [center <loc>] [axis <dir>] "
               "major [radius] <R> minor [radius] <r> | tool [body|volume] <ids> | sheet {body|volume|surface} <ids> | "
               "sheet extended [from] surface <ids> | sweep surface <ids> {vector <x> <y> <z> [distance <d>] | "
               "along curve <id>} [through_all | stop surface <id> | up_to_next]} "
               "[imprint|noimprint] [merge|nomerge] [group_results]",
               "Split volumes (solids or sheet bodies). <plane> is xplane|yplane|zplane [offset <d>], normal <nx> <ny> "
               "<nz> [offset <d> | point <loc>], normal to curve <id> {fraction <f> | distance <d>} [[from] vertex <v>] | "
               "position <x> <y> <z> | close_to vertex <v>} (through that point of the curve, normal to it), vertex <a> [vertex] <b> [vertex] <c> [offset <d>] (normal "
               "(b-a)x(c-a)), surface <id> (its plane and normal), location <loc> location <loc> location <loc> (three "
               "points, the same normal), or location <loc> {direction|normal} <dir> / direction <dir> location <loc> "
               "(a point and the normal). <loc> is [position] <x> <y> <z> or vertex <id>; <dir> is x|y|z|-x|-y|-z, "
               "<dx> <dy> <dz>, vertex <a> vertex <b> or [normal of] surface <id>. brick, cone (CUBIT's frustum, top 0 "
               "by default) and torus are tools placed as CUBIT's primitives, centred on <loc>, the cone and torus "
               "about <dir> (default z); nothing is added to the model. A sweep goes through_all by default; stop "
               "surface ends it at that surface (extended), up_to_next at the first surface of each volume it meets "
               "after leaving the swept surface. Per volume, the piece on the plane's (or first "
               "sheet surface's) positive side, outside the cylinder, sphere, primitive, tool or swept solid keeps the id; the "
               "others get new volumes in new bodies. Tools and sheets stay; `extended` cuts with the sheet's whole underlying "
               "surface. imprint / merge: imprint / merge the results together; group_results: a new group "
               "(webcut_group<id>) holding the result volumes.",
               [](Session& s, Args& a, const EntityList*) {
                 EntityList e = s.parse_entities(a, {EntityType::Volume, EntityType::Body});
                 const std::string cmd = "webcut";
                 auto vols = volumes_of(s, e, cmd);
                 WebcutSpec w = webcut_spec(s, a, cmd);
                 geom::WebcutOptions o;
                 bool group = false;
                 while (!a.done()) {
                   int k = a.choose({"rotate", "imprint", "noimprint", "merge", "nomerge", "group_results", "preview",
                                     "include_neighbors"});
                   if (k == 0) {
                     if (w.kind != WebcutSpec::Kind::Plane) a.unexpected("imprint, merge or group_results");
                     double ang = a.number("rotation angle");
                     a.expect("about");
                     int ax = a.choose({"x", "y", "z"});
                     if (ax < 0) a.unexpected("x, y or z");
                     Vec3 c;
                     if (a.accept("center")) c = three_numbers(a, "center");
                     w.plane = w.plane.rotated(ang, static_cast<Axis>(ax), c);
                   } else if (k == 1) o.imprint = true;
                   else if (k == 2) o.imprint = false;
                   else if (k == 3) o.merge = true;
                   else if (k == 4) o.merge = false;
                   else if (k == 5) group = true;
                   else if (k == 6) throw JournalError("webcut: 'preview' is not supported in batch mode");
                   else if (k == 7) {}  // imprint include_neighbors: the imprint covers the results only
                   else a.unexpected("imprint, noimprint, merge, nomerge or group_results");
                 }
                 // the tools and sheets are not cut (`webcut volume all with tool volume 3` cuts the others)
                 std::vector<int> keep;
                 if (w.kind == WebcutSpec::Kind::Tool) keep = w.tools;
                 if (w.kind == WebcutSpec::Kind::Sheet)
                   for (int f : w.tools)
                     for (int v : s.model.surface_volumes(f)) keep.push_back(v);
                 vols.erase(std::remove_if(vols.begin(), vols.end(), [&](int v) {
                              return std::find(keep.begin(), keep.end(), v) != keep.end();
                            }), vols.end());
                 if (vols.empty()) throw JournalError("webcut: nothing to cut besides the tool");
                 require_unmeshed(s, vols, cmd);
                 std::vector<int> out;
                 switch (w.kind) {
                   case WebcutSpec::Kind::Plane: out = s.model.webcut(vols, w.plane, o); break;
                   case WebcutSpec::Kind::Cylinder: out = s.model.webcut_cylinder(vols, w.radius, w.axis, w.center, o); break;
                   case WebcutSpec::Kind::Sphere: out = geom::webcut_sphere(s.model, vols, w.radius, w.center, o); break;
                   case WebcutSpec::Kind::Tool: out = geom::webcut_tool(s.model, vols, w.tools, o); break;
                   case WebcutSpec::Kind::Sheet: out = geom::webcut_sheet(s.model, vols, w.tools, w.extended, o); break;
                   case WebcutSpec::Kind::Sweep: out = geom::webcut_sweep(s.model, vols, w.tools, w.sweep, w.stop, o); break;
                   case WebcutSpec::Kind::Primitive: out = geom::webcut_primitive(s.model, vols, w.primitive, o); break;
                 }
                 log::info("geom", "Webcut result volume{}: {}", out.size() == 1 ? "" : "s", id_list(out));
                 if (group) log::info("geom", "Created group {}", group_results(s, out));
               }});

  t.push_back({{"split", "surface"},
               "split surface <id> across {location [position] <x> <y> <z> location [position] <x> <y> <z> | "
               "location vertex <a> location vertex <b> | pair vertex <a> <b>}",
               "Split a surface along the line between two points of its boundary (straight on a plane; on a curved "
               "surface, straight in its parameters). Every volume or sheet the surface bounds keeps its id; the two "
               "pieces and the boundary curves the ends split are new.",
               [](Session& s, Args& a, const EntityList*) {
                 auto ids = s.parse_ids(a, EntityType::Surface).ids;
                 if (ids.size() != 1)
                   throw JournalError(fmt::format("split surface: give one surface ({} given)", ids.size()));
                 const std::string cmd = fmt::format("split surface {}", ids[0]);
                 a.expect("across");
                 Vec3 p[2];
                 if (a.accept("pair")) {
                   a.expect("vertex");
                   for (int i = 0; i < 2; ++i) {
                     a.accept("vertex");
                     int v = a.integer("vertex id");
                     if (!s.model.exists(EntityType::Vertex, v))
                       throw JournalError(fmt::format("{}: vertex {} does not exist", cmd, v));
                     p[i] = s.model.vertex_position(v);
                   }
                 } else {
                   for (int i = 0; i < 2; ++i) {
                     a.expect("location");
                     p[i] = location_spec(s, a, cmd);
                   }
                 }
                 a.accept("preview");
                 a.finish();
                 std::vector<int> vols = s.model.surface_volumes(ids[0]);
                 require_unmeshed(s, vols, cmd);
                 auto out = geom::split_surface(s.model, ids[0], p[0], p[1]);
                 log::info("geom", "Split surface {} into surfaces {}", ids[0], id_list(out));
               }});
  t.push_back({{"split", "curve"},
               "split curve <id> {[at] {position|location} <x> <y> <z> | at vertex <v> | fraction <f> [from vertex <v>] | "
               "distance <d> [from vertex <v>]}",
               "Split a curve in two at the closest point to a position, or at a fraction or distance of its length "
               "from its start vertex (or the vertex given). The volumes and sheets keep their ids; the two pieces "
               "are new curves.",
               [](Session& s, Args& a, const EntityList*) {
                 // one curve: a plain id is read here (an entity list would take `at x y z` for an IDless reference)
                 int c = 0;
                 if (!a.done() && a.peek().is_number()) {
                   c = a.integer("curve id");
                   if (!s.model.exists(EntityType::Curve, c))
                     throw JournalError(fmt::format("split curve: curve {} does not exist", c));
                 } else {
                   auto ids = s.parse_ids(a, EntityType::Curve).ids;
                   if (ids.size() != 1)
                     throw JournalError(fmt::format("split curve: give one curve ({} given)", ids.size()));
                   c = ids[0];
                 }
                 const std::string cmd = fmt::format("split curve {}", c);
                 a.accept("at");
                 Vec3 p;
                 int k = a.choose({"position", "location", "vertex", "fraction", "distance"});
                 if (k == 0 || k == 1) {
                   a.accept("position");  // `location position x y z`
                   p = three_numbers(a, "position");
                 } else if (k == 2) {
                   a.back();  // `vertex <v>`
                   p = location_spec(s, a, cmd);
                 } else if (k == 3 || k == 4) {
                   const double x = a.number(k == 3 ? "fraction" : "distance");
                   const double len = s.model.curve_length(c);
                   double at = k == 3 ? x * len : x;
                   if (k == 3 && !(x > 0 && x < 1))
                     throw JournalError(fmt::format("{}: fraction {} must be between 0 and 1", cmd, x));
                   if (k == 4 && !(x > 0 && x < len))
                     throw JournalError(fmt::format("{}: distance {} must be between 0 and the curve's length {}", cmd, x,
                                                    len));
                   if (a.accept("from")) {
                     a.expect("vertex");
                     int v = a.integer("vertex id");
                     auto ends = s.model.curve_vertices(c);
                     if (v != ends[0] && v != ends[1])
                       throw JournalError(fmt::format("{}: vertex {} is not an end of the curve", cmd, v));
                     if (v == ends[1] && v != ends[0]) at = len - at;
                   }
                   p = s.model.curve_point_at_length(c, at);
                 } else {
                   a.unexpected("position, vertex, fraction or distance");
                 }
                 a.finish();
                 for (int sf : s.model.curve_surfaces(c)) require_unmeshed(s, s.model.surface_volumes(sf), cmd);
                 if (s.mesh.is_meshed(GeomRef::curve(c)))
                   throw JournalError(fmt::format("{}: the curve is meshed; 'delete mesh' first", cmd));
                 auto out = geom::split_curve(s.model, c, p);
                 log::info("geom", "Split curve {} into curves {}", c, id_list(out));
               }});
  t.push_back({{"<entities>", "merge"}, "{body|volume|surface|curve|vertex} <ids> merge {off|on}",
               "Keep the entities (for volumes and bodies: all their surfaces, curves and vertices) out of every later "
               "merge (off: coincident surfaces stay apart, as faults), or admit them again (on, the default).",
               [](Session& s, Args& a, const EntityList* e) {
                 int k = a.choose({"off", "on"});
                 if (k < 0) a.unexpected("off or on");
                 a.finish();
                 s.model.set_mergeable(e->type, e->ids, k == 1);
               }});
}

}  // namespace hexloom::journal::detail

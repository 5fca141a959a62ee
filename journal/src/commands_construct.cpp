// Bottom-up geometry and sweeps: `create vertex|curve|surface|volume|planar surface|midsurface ...`,
// `sweep surface|curve ...`, and the free-entity side of `delete vertex|curve|surface`. The work is done by
// hexloom/geom/construct.hpp (geom/src/construct.cpp, geom/src/sweeps.cpp); this file only parses the syntax.
#include <fmt/format.h>

#include <algorithm>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/construct.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

using geom::EntityType;

namespace {

void created(const char* what, const std::vector<int>& ids) {
  if (ids.empty()) return;
  log::info("geom", "Created {}{} {}", what, ids.size() == 1 ? "" : "s", id_list(ids));
}

/// `[vertex] <ids>`: vertex ids in the order written, repeats kept (`1 2 3`, `1,2,3`, `1 to 4`, `1 2 3 1`);
/// other forms (`all`, names, `in ...`) go through the session's entity lists.
std::vector<int> vertex_ids(Session& s, Args& a) {
  a.accept("vertex");
  if (a.done() || !a.peek().is_number()) return s.parse_ids(a, EntityType::Vertex).ids;
  std::vector<int> out;
  while (!a.done() && a.peek().is_number()) {
    int first = a.integer("vertex id");
    int last = a.accept("to") ? a.integer("range end") : first;
    for (int i = first; i <= last; ++i) {
      if (!s.model.exists(EntityType::Vertex, i))
        throw JournalError(fmt::format("{}: vertex {} does not exist", a.command(), i));
      out.push_back(i);
    }
    a.accept("vertex");
  }
  return out;
}

/// The path of `sweep surface|curve <ids> ...`.
geom::SweepPath sweep_path(Args& a, const std::string& cmd) {
  geom::SweepPath p;
  bool have = false;
  bool flip = false;
  while (!a.done()) {
    int k = a.choose({"vector", "direction", "perpendicular", "distance", "along", "axis", "xaxis", "yaxis", "zaxis",
                      "angle", "switchside", "reverse", "keep", "rigid", "make_solid"});
    if (k == 0 || k == 1) {
      p.kind = geom::SweepPath::Kind::Vector;
      p.vector = three_numbers(a, "sweep vector");
      have = true;
    } else if (k == 2) {
      p.kind = geom::SweepPath::Kind::Perpendicular;
      have = true;
    } else if (k == 3) {
      p.distance = a.number("sweep distance");
    } else if (k == 4) {
      a.expect("curve");
      p.kind = geom::SweepPath::Kind::Curve;
      p.curve = a.integer("path curve id");  // geom says when it does not exist
      have = true;
    } else if (k == 5) {
      p.kind = geom::SweepPath::Kind::Axis;
      int w = a.choose({"xaxis", "yaxis", "zaxis", "x", "y", "z"});
      if (w >= 0) {
        p.point = {};
        p.axis = geom::axis_vector(static_cast<geom::Axis>(w % 3));
      } else {
        p.point = three_numbers(a, "axis point");
        p.axis = three_numbers(a, "axis direction");
      }
      have = true;
    } else if (k >= 6 && k <= 8) {
      p.kind = geom::SweepPath::Kind::Axis;
      p.point = {};
      p.axis = geom::axis_vector(static_cast<geom::Axis>(k - 6));
      have = true;
    } else if (k == 9) {
      p.angle_deg = a.number("sweep angle");
    } else if (k == 10 || k == 11) {
      flip = true;
    } else if (k == 12) {
      throw JournalError(fmt::format("{}: 'keep' is not supported (a sheet surface is always consumed, a surface "
                                     "of a solid always kept)", cmd));
    } else if (k >= 13) {
      // rigid / make_solid: the sweeps here are rigid and make solids already
    } else {
      a.unexpected("vector, direction, perpendicular, distance, along curve, axis or angle");
    }
  }
  if (!have) throw JournalError(fmt::format("{}: give how to sweep: vector, perpendicular, along curve or axis", cmd));
  if (flip) {
    if (p.kind == geom::SweepPath::Kind::Vector) p.vector = -p.vector;
    else if (p.kind == geom::SweepPath::Kind::Perpendicular && p.distance) p.distance = -*p.distance;
    else if (p.kind == geom::SweepPath::Kind::Axis) p.angle_deg = -p.angle_deg;
  }
  return p;
}

void require_unmeshed_surfaces(Session& s, const std::vector<int>& surfaces, const std::string& cmd) {
  for (int f : surfaces)
    if (s.mesh.is_meshed(GeomRef::surface(f)))
      throw JournalError(fmt::format("{}: surface {} is meshed; 'delete mesh surface {}' first", cmd, f, f));
}

}  // namespace

Vec3 location_spec(Session& s, Args& a, const std::string& cmd) {
  if (a.accept("vertex")) {
    int v = a.integer("vertex id");
    if (!s.model.exists(EntityType::Vertex, v)) throw JournalError(fmt::format("{}: vertex {} does not exist", cmd, v));
    return s.model.vertex_position(v);
  }
  a.accept("position");
  return three_numbers(a, "location");
}

Vec3 direction_spec(Session& s, Args& a, const std::string& cmd) {
  int k = a.choose({"x", "y", "z", "xaxis", "yaxis", "zaxis", "-x", "-y", "-z", "vertex", "normal", "surface"});
  if (k >= 0 && k < 6) return geom::axis_vector(static_cast<geom::Axis>(k % 3));
  if (k >= 6 && k < 9) return -geom::axis_vector(static_cast<geom::Axis>(k - 6));
  Vec3 d;
  if (k == 9) {
    int v[2];
    for (int i = 0; i < 2; ++i) {
      if (i > 0) a.accept("vertex");
      v[i] = a.integer("vertex id");
      if (!s.model.exists(EntityType::Vertex, v[i]))
        throw JournalError(fmt::format("{}: vertex {} does not exist", cmd, v[i]));
    }
    d = s.model.vertex_position(v[1]) - s.model.vertex_position(v[0]);
    if (!(norm(d) > 0))
      throw JournalError(fmt::format("{}: vertices {} and {} coincide; they give no direction", cmd, v[0], v[1]));
    return d;
  }
  if (k == 10 || k == 11) {
    if (k == 10) {
      a.accept("of");
      a.expect("surface");
    }
    auto ids = s.parse_ids(a, EntityType::Surface).ids;
    if (ids.size() != 1)
      throw JournalError(fmt::format("{}: give one surface for the direction ({} given)", cmd, ids.size()));
    auto p = s.model.surface_plane(ids[0]);
    if (!p) throw JournalError(fmt::format("{}: surface {} is not planar; it has no one normal", cmd, ids[0]));
    return p->normal;
  }
  if (a.done() || !a.peek().is_number()) a.unexpected("x, y, z, -x, -y, -z, <dx> <dy> <dz>, vertex or surface");
  d = three_numbers(a, "direction");
  if (!(norm(d) > 0)) throw JournalError(fmt::format("{}: the direction is zero", cmd));
  return d;
}

/// A plane: `xplane|yplane|zplane [offset d]`, `normal nx ny nz [offset d | point <loc>]`, `normal to curve c
/// {fraction f | distance d} [[from] vertex v] | position x y z | close_to vertex v` (through that point of the
/// curve, normal to its tangent),
/// `vertex a [vertex] b [vertex] c [offset d]`, `surface s` (an id or a name), `location <loc> location <loc>
/// location <loc>`, `location <loc> {direction|normal} <dir>`, `direction <dir> location <loc>`.
geom::Plane plane_spec(Session& s, Args& a, const std::string& cmd) {
  int k = a.choose({"xplane", "yplane", "zplane", "normal", "vertex", "surface", "location", "direction"});
  geom::Plane pl;
  if (k >= 0 && k < 3) {
    double off = a.accept("offset") ? a.number("offset") : 0.0;
    pl = geom::Plane::axis_plane(static_cast<geom::Axis>(k), off);
  } else if (k == 3 && a.accept("to")) {
    // normal to curve <id> {fraction <f> | distance <d>} [[from] vertex <v>] | position <x> <y> <z> | close_to vertex <v>
    a.accept("curve");
    const int c = a.integer("curve id");
    if (!s.model.exists(EntityType::Curve, c)) throw JournalError(fmt::format("{}: curve {} does not exist", cmd, c));
    const double L = s.model.curve_length(c);
    const auto ends = s.model.curve_vertices(c);
    double at = 0;  // arc length from the curve's start vertex
    int w = a.choose({"fraction", "distance", "position", "close_to"});
    if (w == 0 || w == 1) {
      const double x = a.number(w == 0 ? "fraction" : "distance");
      const double d = w == 0 ? x * L : x;
      if (d < 0 || d > L * (1 + 1e-12))
        throw JournalError(fmt::format("{}: {} {} is off curve {} (length {:g})", cmd, w == 0 ? "fraction" : "distance",
                                       x, c, L));
      at = d;
      const bool from = a.accept("from");
      if (from) a.expect("vertex");
      if (from || a.accept("vertex")) {
        const int v = a.integer("vertex id");
        if (v != ends[0] && v != ends[1])
          throw JournalError(fmt::format("{}: vertex {} is not an end of curve {} (its ends are {} and {})", cmd, v, c,
                                         ends[0], ends[1]));
        if (v == ends[1] && v != ends[0]) at = L - d;
      }
    } else if (w == 2) {
      at = s.model.curve_length_at_point(c, three_numbers(a, "position"));
    } else if (w == 3) {
      a.expect("vertex");
      const int v = a.integer("vertex id");
      if (!s.model.exists(EntityType::Vertex, v)) throw JournalError(fmt::format("{}: vertex {} does not exist", cmd, v));
      at = s.model.curve_length_at_point(c, s.model.vertex_position(v));
    } else {
      a.unexpected("fraction, distance, position or close_to");
    }
    const Vec3 p = s.model.curve_point_at_length(c, std::clamp(at, 0.0, L));
    const Vec3 n = s.model.curve_tangent(c, s.model.curve_parameter(c, p));
    if (!(norm(n) > 0)) throw JournalError(fmt::format("{}: curve {} has no tangent there", cmd, c));
    pl = geom::Plane::through(p, n);
  } else if (k == 3) {
    Vec3 n = three_numbers(a, "plane normal");
    if (norm(n) == 0) throw JournalError(fmt::format("{}: the plane normal is zero", cmd));
    if (a.accept("point") || a.accept("location")) pl = geom::Plane::through(location_spec(s, a, cmd), n);
    else pl = geom::Plane::general(n, a.accept("offset") ? a.number("offset") : 0.0);
  } else if (k == 4) {
    int v[3];
    for (int i = 0; i < 3; ++i) {
      if (i > 0) a.accept("vertex");
      v[i] = a.integer("vertex id");
      if (!s.model.exists(EntityType::Vertex, v[i])) throw JournalError(fmt::format("{}: vertex {} does not exist", cmd, v[i]));
    }
    Vec3 p0 = s.model.vertex_position(v[0]), p1 = s.model.vertex_position(v[1]), p2 = s.model.vertex_position(v[2]);
    if (norm(cross(p1 - p0, p2 - p0)) == 0)
      throw JournalError(fmt::format("{}: vertices {} {} {} are collinear; they do not define a plane", cmd, v[0], v[1], v[2]));
    pl = geom::Plane::from_points(p0, p1, p2);
    if (a.accept("offset")) pl.point = pl.point + pl.normal * a.number("offset");
  } else if (k == 5) {
    auto ids = s.parse_ids(a, EntityType::Surface).ids;
    if (ids.size() != 1) throw JournalError(fmt::format("{}: give one surface for the plane ({} given)", cmd, ids.size()));
    const int id = ids[0];
    auto p = s.model.surface_plane(id);
    if (!p) throw JournalError(fmt::format("{}: surface {} is not planar", cmd, id));
    pl = *p;
  } else if (k == 6) {
    const Vec3 p0 = location_spec(s, a, cmd);
    if (a.accept("location")) {  // three points
      const Vec3 p1 = location_spec(s, a, cmd);
      a.expect("location");
      const Vec3 p2 = location_spec(s, a, cmd);
      if (!(norm(cross(p1 - p0, p2 - p0)) > 0))
        throw JournalError(fmt::format("{}: the three locations are collinear; they do not define a plane", cmd));
      pl = geom::Plane::from_points(p0, p1, p2);
    } else if (a.accept("direction") || a.accept("normal")) {
      pl = geom::Plane::through(p0, direction_spec(s, a, cmd));
    } else {
      a.unexpected("'location <loc> location <loc>' or 'direction <dir>' after the first location");
    }
  } else if (k == 7) {
    const Vec3 n = direction_spec(s, a, cmd);
    a.expect("location");
    pl = geom::Plane::through(location_spec(s, a, cmd), n);
  } else {
    a.unexpected("xplane, yplane, zplane, normal, vertex, surface, location or direction");
  }
  return pl;
}

void register_construct_commands(std::vector<CommandDef>& t) {
  t.push_back({{"create", "vertex"}, "create vertex [x] <x> [[y] <y> [[z] <z>]]",
               "A free vertex at the point (missing coordinates are 0; `x 1 z 2` gives (1, 0, 2)).",
               [](Session& s, Args& a, const EntityList*) {
                 Vec3 p;
                 int positional = 0;
                 while (!a.done()) {
                   int k = a.choose({"x", "y", "z", "on", "color"});
                   if (k >= 0 && k < 3) { p[k] = a.number("coordinate"); continue; }
                   if (k >= 3) throw JournalError(fmt::format("create vertex: '{}' is not supported", k == 3 ? "on" : "color"));
                   if (positional >= 3) a.unexpected();
                   p[positional++] = a.number("coordinate");
                 }
                 created("vertex", {geom::create_vertex(s.model, p)});
               }});
  t.push_back({{"create", "curve", "vertex"}, "create curve vertex <a> <b>", "A straight line between two vertices.",
               [](Session& s, Args& a, const EntityList*) {
                 auto v = vertex_ids(s, a);
                 a.finish();
                 if (v.size() != 2)
                   throw JournalError(fmt::format("create curve vertex: give two vertices ({} given); for more use "
                                                  "'create curve spline vertex'", v.size()));
                 created("curve", {geom::create_line(s.model, v[0], v[1])});
               }});
  t.push_back({{"create", "curve", "spline"}, "create curve spline [location] vertex <ids>",
               "The B-spline through the vertices in order (closed when the last id repeats the first).",
               [](Session& s, Args& a, const EntityList*) {
                 a.accept("location");
                 auto v = vertex_ids(s, a);
                 a.finish();
                 created("curve", {geom::create_spline(s.model, v)});
               }});
  t.push_back({{"create", "curve", "arc"},
               "create curve arc {three vertex <a> <b> <c> [full] | center vertex <c> <a> <b> [radius <r>] "
               "[normal <nx> <ny> <nz>] [full] | radius <r> center location <x> <y> <z> normal <nx> <ny> <nz> "
               "[start angle <a0>] [stop angle <a1>]}",
               "A circular arc: through three vertices (from a through b to c; `full`: the whole circle), about a "
               "centre vertex from the direction of a to that of b (counter-clockwise about the normal, default "
               "(a-c)x(b-c)), or by radius, centre and angles (degrees from the plane's x axis).",
               [](Session& s, Args& a, const EntityList*) {
                 int k = a.choose({"three", "center", "radius"});
                 if (k == 0) {
                   auto v = vertex_ids(s, a);
                   bool full = a.accept("full");
                   a.finish();
                   if (v.size() != 3)
                     throw JournalError(fmt::format("create curve arc three: give three vertices ({} given)", v.size()));
                   created("curve", {geom::create_arc_three(s.model, v[0], v[1], v[2], full)});
                 } else if (k == 1) {
                   auto v = vertex_ids(s, a);
                   if (v.size() != 3)
                     throw JournalError(fmt::format("create curve arc center: give the centre, start and end vertices "
                                                    "({} given)", v.size()));
                   std::optional<double> r;
                   std::optional<Vec3> n;
                   bool full = false;
                   while (!a.done()) {
                     int w = a.choose({"radius", "normal", "full"});
                     if (w == 0) r = a.number("radius");
                     else if (w == 1) n = three_numbers(a, "normal");
                     else if (w == 2) full = true;
                     else a.unexpected("radius, normal or full");
                   }
                   created("curve", {geom::create_arc_center(s.model, v[0], v[1], v[2], r, n, full)});
                 } else if (k == 2) {
                   double r = a.number("radius");
                   Vec3 c, n{0, 0, 1};
                   double a0 = 0, a1 = 360;
                   while (!a.done()) {
                     int w = a.choose({"center", "normal", "start", "stop"});
                     if (w == 0) { a.accept("location"); c = three_numbers(a, "center"); }
                     else if (w == 1) n = three_numbers(a, "normal");
                     else if (w == 2) { a.accept("angle"); a0 = a.number("start angle"); }
                     else if (w == 3) { a.accept("angle"); a1 = a.number("stop angle"); }
                     else a.unexpected("center, normal, start angle or stop angle");
                   }
                   created("curve", {geom::create_arc_radius(s.model, r, c, n, a0, a1)});
                 } else {
                   a.unexpected("three, center or radius");
                 }
               }});
  t.push_back({{"create", "curve", "circle"},
               "create curve circle radius <r> [center [location] <x> <y> <z> | center vertex <v>] "
               "[normal <nx> <ny> <nz> | xplane | yplane | zplane]",
               "A full circle (default centre the origin, in the z plane).",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> r;
                 Vec3 c, n{0, 0, 1};
                 while (!a.done()) {
                   int w = a.choose({"radius", "center", "normal", "xplane", "yplane", "zplane"});
                   if (w == 0) r = a.number("radius");
                   else if (w == 1) {
                     if (a.accept("vertex")) {
                       int v = a.integer("centre vertex id");
                       if (!s.model.exists(EntityType::Vertex, v))
                         throw JournalError(fmt::format("create curve circle: vertex {} does not exist", v));
                       c = s.model.vertex_position(v);
                     } else {
                       a.accept("location");
                       c = three_numbers(a, "center");
                     }
                   } else if (w == 2) n = three_numbers(a, "normal");
                   else if (w >= 3) n = geom::axis_vector(static_cast<geom::Axis>(w - 3));
                   else a.unexpected("radius, center, normal or a plane");
                 }
                 if (!r) throw JournalError("create curve circle: missing 'radius <r>'");
                 created("curve", {geom::create_circle(s.model, *r, c, n)});
               }});
  t.push_back({{"create", "surface", "vertex"}, "create surface vertex <ids>",
               "The planar polygon through the vertices in order (a sheet body); commas may separate the ids.",
               [](Session& s, Args& a, const EntityList*) {
                 auto v = vertex_ids(s, a);
                 a.finish();
                 created("surface", {geom::create_surface_from_vertices(s.model, v)});
               }});
  t.push_back({{"create", "surface", "curve"}, "create surface curve <ids|all>",
               "Surfaces bounded by the curves (a sheet body each): closed loops; a loop inside another is a hole; "
               "a single non-planar loop is filled.",
               [](Session& s, Args& a, const EntityList*) {
                 auto c = s.parse_ids(a, EntityType::Curve).ids;
                 a.finish();
                 created("surface", geom::create_surfaces_from_curves(s.model, c));
               }});
  t.push_back({{"create", "planar"},
               "create planar surface [with] plane {xplane|yplane|zplane [offset <d>] | normal <nx> <ny> <nz> "
               "[offset <d> | point <x> <y> <z>] | vertex <a> <b> <c> | surface <s>}",
               "A planar sheet on the plane, covering the model's bounding box projected onto it plus 10 % per side.",
               [](Session& s, Args& a, const EntityList*) {
                 a.expect("surface");
                 a.accept("with");
                 a.expect("plane");
                 geom::Plane pl = plane_spec(s, a, "create planar surface");
                 a.finish();
                 created("surface", {geom::create_planar_surface(s.model, pl)});
               }});
  t.push_back({{"create", "volume", "surface"}, "create volume surface <ids> [heal]",
               "A volume from surfaces that close it (sheet surfaces are consumed, surfaces of solids copied).",
               [](Session& s, Args& a, const EntityList*) {
                 auto ids = s.parse_ids(a, EntityType::Surface).ids;
                 bool heal = false;
                 while (!a.done()) {
                   int w = a.choose({"heal", "noheal", "keep"});
                   if (w == 0) heal = true;
                   else if (w == 1) heal = false;
                   else if (w == 2) throw JournalError("create volume surface: 'keep' is not supported");
                   else a.unexpected("heal");
                 }
                 int v = geom::create_volume_from_surfaces(s.model, ids, heal);
                 log::info("geom", "Created volume {}", v);
               }});
  t.push_back({{"create", "midsurface"}, "create midsurface volume <id> surface <a> <b>",
               "The mid surface of a plate between two parallel planar surfaces (the section by the plane halfway "
               "between them, a sheet body); other pairs are refused (OpenCASCADE has no general midsurface extraction).",
               [](Session& s, Args& a, const EntityList*) {
                 a.expect("volume");
                 int v = a.integer("volume id");
                 a.expect("surface");
                 auto f = s.parse_ids(a, EntityType::Surface).ids;
                 a.finish();
                 if (f.size() != 2)
                   throw JournalError(fmt::format("create midsurface: give two surfaces ({} given)", f.size()));
                 created("surface", geom::create_midsurface(s.model, v, f[0], f[1]));
               }});
  t.push_back({{"sweep", "<entities>"},
               "sweep {surface|curve} <ids> {vector <x> <y> <z> [distance <d>] | perpendicular distance <d> | "
               "along curve <id> | axis {<px> <py> <pz> <dx> <dy> <dz> | xaxis | yaxis | zaxis} angle <a>} "
               "[switchside]",
               "Sweep surfaces into volumes or curves into surfaces: along a vector (its length unless a distance is "
               "given), along the surface normal, along a path curve, or about an axis (revolve, degrees). A sheet "
               "surface's body becomes the volume (ids kept); a surface of a solid is copied into a new body.",
               [](Session& s, Args& a, const EntityList* e) {
                 const std::string cmd = fmt::format("sweep {}", entity_name(e->type));
                 geom::SweepPath p = sweep_path(a, cmd);
                 if (e->type == EntityType::Surface) {
                   require_unmeshed_surfaces(s, e->ids, cmd);
                   auto v = geom::sweep_surfaces(s.model, e->ids, p);
                   log::info("geom", "Created volume{} {}", v.size() == 1 ? "" : "s", id_list(v));
                 } else if (e->type == EntityType::Curve) {
                   created("surface", geom::sweep_curves(s.model, e->ids, p));
                 } else {
                   throw JournalError(fmt::format("{}: only surfaces and curves can be swept", cmd));
                 }
               }});
}

void delete_free_entities(Session& s, const EntityList& e) {
  for (int id : e.ids)
    if (s.mesh.is_meshed(e.type == EntityType::Surface ? GeomRef::surface(id) : GeomRef::curve(id)))
      throw JournalError(fmt::format("delete {} {}: it is meshed; 'delete mesh' first", entity_name(e.type), id));
  geom::delete_free(s.model, e.type, e.ids);
}

}  // namespace hexloom::journal::detail

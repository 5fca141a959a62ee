// Geometry commands: primitives, transforms, booleans, webcuts, imprint/merge, CAD exchange, ids and names.
// The work is done by geom::Model (docs/geometry.md); this file only parses the CUBIT syntax.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <type_traits>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/construct.hpp"
#include "hexloom/geom/sheets.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

using geom::Axis;
using geom::EntityType;

/// Volumes of an entity list (bodies expand to their volumes).
std::vector<int> volumes_of(Session& s, const EntityList& e, const std::string& cmd) {
  if (e.type == EntityType::Volume) return e.ids;
  if (e.type == EntityType::Body) return s.model.bodies_volumes(e.ids);
  throw JournalError(fmt::format("{}: only volumes and bodies can be used here, not {}s", cmd, entity_name(e.type)));
}

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (int i : ids) {
    if (!s.empty()) s += ' ';
    s += std::to_string(i);
  }
  return s;
}

/// Refuse to change meshed geometry (CUBIT does the same): the mesh would no longer match it.
void require_unmeshed(Session& s, const std::vector<int>& vols, const std::string& cmd) {
  for (int v : vols) {
    if (s.mesh.is_meshed(GeomRef::volume(v)))
      throw JournalError(fmt::format("{}: volume {} is meshed; 'delete mesh volume {}' first", cmd, v, v));
    for (int f : s.model.volume_surfaces(v))
      if (s.mesh.is_meshed(GeomRef::surface(f)))
        throw JournalError(fmt::format("{}: surface {} of volume {} is meshed; 'delete mesh' first", cmd, f, v));
  }
}

namespace {

/// After `compress`: what the session keeps by id follows its entities, as in CUBIT, where groups, blocks, side
/// sets and mesh settings hold the entities themselves (cubit-ids R3: groups are compressed too, first). Entries of
/// entities that no longer exist (composites, which compress drops) are dropped.
void follow_compressed_ids(Session& s, const std::array<std::map<int, int>, 5>& maps) {
  auto to = [&](EntityType t, int id) {
    const auto& mp = maps[size_t(int(t))];
    auto it = mp.find(id);
    return it == mp.end() ? 0 : it->second;
  };
  auto rekey = [&](auto& by_id, EntityType t) {
    std::decay_t<decltype(by_id)> out;
    for (auto& [id, v] : by_id)
      if (int n = to(t, id)) out.emplace(n, std::move(v));
    by_id = std::move(out);
  };
  rekey(s.specs.curves, EntityType::Curve);
  rekey(s.specs.surfaces, EntityType::Surface);
  rekey(s.specs.volumes, EntityType::Volume);
  for (auto& [c, cs] : s.specs.curves)
    if (cs.bias_start_vertex) {
      if (int n = to(EntityType::Vertex, *cs.bias_start_vertex)) cs.bias_start_vertex = n;
      else cs.bias_start_vertex.reset();
    }
  for (auto& [f, fs] : s.specs.surfaces) rekey(fs.vertex_types, EntityType::Vertex);
  rekey(s.volume_schemes, EntityType::Volume);
  rekey(s.scheme_options, EntityType::Volume);
  rekey(s.smooth_schemes, EntityType::Volume);
  rekey(s.weaves, EntityType::Volume);
  rekey(s.sweep_surfaces, EntityType::Volume);
  for (auto& [v, st] : s.sweep_surfaces)
    for (int& f : st) f = f ? to(EntityType::Surface, f) : 0;
  std::set<int> tri;
  for (int f : s.trimesh_surfaces)
    if (int n = to(EntityType::Surface, f)) tri.insert(n);
  s.trimesh_surfaces = std::move(tri);
  auto refs = [&](std::vector<GeomRef>& es) {
    std::vector<GeomRef> out;
    for (const GeomRef& g : es)
      if (g.valid())
        if (int n = to(EntityType(g.dim), g.id)) out.push_back({g.dim, n});
    es = std::move(out);
  };
  for (auto& [id, b] : s.fe.blocks) refs(b.entities);
  for (auto& [id, d] : s.fe.node_sets) refs(d.entities);
  for (auto& [id, d] : s.fe.side_sets) refs(d.entities);
  // groups: 1..n in id order, their geometry and the groups they hold renumbered
  std::map<int, int> gmap;
  for (auto& [id, g] : s.groups) gmap[id] = int(gmap.size()) + 1;
  std::map<int, Group> groups;
  for (auto& [id, g] : s.groups) {
    Group h = g;
    h.id = gmap.at(id);
    h.members.geometry.clear();
    for (auto [t, e] : g.members.geometry)
      if (int n = to(t, e)) h.members.geometry.push_back({t, n});
    h.members.groups.clear();
    for (int sub : g.members.groups)
      if (gmap.count(sub)) h.members.groups.push_back(gmap.at(sub));
    groups.emplace(h.id, std::move(h));
  }
  s.groups = std::move(groups);
  s.next_group_id = int(s.groups.size()) + 1;
}

void created(Session& s, const std::vector<int>& vols, const char* what = "Created") {
  if (vols.empty()) return;
  std::string list;
  for (int v : vols) { if (!list.empty()) list += " "; list += std::to_string(v); }
  log::info("geom", "{} volume{}: {}", what, vols.size() == 1 ? "" : "s", list);
  (void)s;
}

/// `[volume|body] <ids>`, body when no type word is given (CUBIT's boolean default).
EntityList body_or_volume(Session& s, Args& a) {
  if (!a.done()) {
    auto e = entity_word(a.peek());
    if (e && (*e == EntityType::Volume || *e == EntityType::Body)) {
      a.next();
      return s.parse_ids(a, *e);
    }
  }
  return s.parse_ids(a, EntityType::Body);
}

Axis axis_word(Args& a, const char* what) {
  int i = a.choose({"x", "y", "z"});
  if (i < 0) a.unexpected(what);
  return static_cast<Axis>(i);
}

/// What a transform moves: volumes, bodies, or the sheet bodies of surfaces (`surface 1 move 0 -0.5`): a surface
/// must be a sheet body's, and every surface of that sheet must be listed (a sheet moves as one body).
std::vector<int> transform_targets(Session& s, const EntityList& e, const std::string& cmd) {
  if (e.type != EntityType::Surface) return volumes_of(s, e, cmd);
  std::vector<int> vols;
  for (int f : e.ids) {
    auto owners = s.model.surface_volumes(f);
    if (owners.size() != 1 || !geom::is_sheet_volume(s.model, owners[0]))
      throw JournalError(fmt::format("{}: surface {} belongs to the solid volume {}; only the surfaces of sheet bodies "
                                     "move on their own (transform volume {})", cmd, f,
                                     owners.empty() ? 0 : owners[0], owners.empty() ? 0 : owners[0]));
    for (int g : s.model.volume_surfaces(owners[0]))
      if (std::find(e.ids.begin(), e.ids.end(), g) == e.ids.end())
        throw JournalError(fmt::format("{}: surface {} is one of the surfaces of sheet volume {} with surface {}; "
                                       "transform volume {} (or list all its surfaces)", cmd, f, owners[0], g, owners[0]));
    vols.push_back(owners[0]);
  }
  std::sort(vols.begin(), vols.end());
  vols.erase(std::unique(vols.begin(), vols.end()), vols.end());
  return vols;
}

/// The transform part of `<entities> [copy] move|rotate|reflect|scale ...`.
void transform(Session& s, Args& a, const EntityList& e, int op) {
  const std::string cmd = a.command();
  std::vector<int> vols = transform_targets(s, e, cmd);
  geom::TransformOptions opt;
  if (op == 4) { opt.copy = true; op = a.choose({"move", "rotate", "reflect", "scale"}); }
  if (op < 0) {
    if (opt.copy && a.done()) {
      created(s, s.model.copy(vols));
      return;
    }
    a.unexpected("move, rotate, reflect or scale");
  }
  // options may come anywhere: collect them while parsing
  auto option = [&]() {
    int o = a.choose({"copy", "include_merged", "preview", "nomesh"});
    if (o == 0) opt.copy = true;
    if (o == 1) opt.include_merged = true;
    return o >= 0;
  };
  if (!opt.copy) require_unmeshed(s, vols, cmd);
  std::vector<int> out;
  if (op == 0) {  // move
    Vec3 d;
    std::optional<Vec3> loc;
    int positional = 0;
    while (!a.done()) {
      if (option()) continue;
      int k = a.choose({"x", "y", "z", "location", "distance"});
      if (k >= 0 && k < 3) { d[k] = a.number("offset"); continue; }
      if (k == 3) {
        Vec3 p;
        p.x = a.number("location x");
        if (auto v = a.maybe_number()) p.y = *v;
        if (auto v = a.maybe_number()) p.z = *v;
        loc = p;
        continue;
      }
      if (k == 4) a.unexpected("x, y, z offsets (move ... distance is not supported)");
      if (a.peek().is_number() && positional < 3) { d[positional++] = a.number("offset"); continue; }
      a.unexpected();
    }
    out = loc ? s.model.move_to(vols, *loc, opt) : s.model.move(vols, d, opt);
  } else if (op == 1) {  // rotate
    std::optional<double> angle;
    std::optional<Axis> ax;
    std::optional<Vec3> dir;
    Vec3 center;
    while (!a.done()) {
      if (option()) continue;
      int k = a.choose({"angle", "about", "center"});
      if (k == 0) { angle = a.number("angle"); continue; }
      if (k == 1) {
        if (a.accept("origin")) {
          center = three_numbers(a, "origin");
          a.expect("direction");
          dir = three_numbers(a, "direction");
        } else if (a.peek().is_number()) {
          dir = three_numbers(a, "axis direction");
        } else {
          ax = axis_word(a, "x, y, z or an axis direction");
        }
        continue;
      }
      if (k == 2) { center = three_numbers(a, "center"); continue; }
      if (!angle && a.peek().is_number()) { angle = a.number("angle"); continue; }
      a.unexpected();
    }
    if (!angle) throw JournalError(fmt::format("{}: missing value for angle", cmd));
    if (!ax && !dir) throw JournalError(fmt::format("{}: missing axis ('about x|y|z')", cmd));
    out = ax ? s.model.rotate(vols, *angle, *ax, center, opt) : s.model.rotate(vols, *angle, *dir, center, opt);
  } else if (op == 2) {  // reflect
    std::optional<Vec3> n;
    Vec3 point;
    while (!a.done()) {
      if (option()) continue;
      if (a.peek().is_number() && !n) { n = three_numbers(a, "reflection normal"); continue; }
      int k = a.choose({"x", "y", "z", "origin"});
      if (k >= 0 && k < 3 && !n) { n = geom::axis_vector(static_cast<Axis>(k)); continue; }
      if (k == 3) { point = three_numbers(a, "origin"); continue; }
      a.unexpected();
    }
    if (!n) throw JournalError(fmt::format("{}: missing reflection axis (x|y|z or a normal)", cmd));
    out = s.model.reflect(vols, *n, point, opt);
  } else {  // scale
    std::optional<double> f;
    std::optional<Vec3> fx;
    Vec3 about;
    while (!a.done()) {
      if (option()) continue;
      int k = a.choose({"x", "y", "z", "about"});
      if (k >= 0 && k < 3) {
        if (!fx) fx = Vec3{1, 1, 1};
        (*fx)[k] = a.number("scale factor");
        continue;
      }
      if (k == 3) { about = three_numbers(a, "scale centre"); continue; }
      if (!f && a.peek().is_number()) { f = a.number("scale factor"); continue; }
      a.unexpected();
    }
    if (!f && !fx) throw JournalError(fmt::format("{}: missing scale factor", cmd));
    out = fx ? s.model.scale(vols, *fx, about, opt) : s.model.scale(vols, *f, about, opt);
  }
  if (opt.copy) created(s, out);
}

void primitive_done(Session& s, int v) { created(s, {v}); }

}  // namespace

Vec3 three_numbers(Args& a, const char* what) {
  Vec3 v;
  v.x = a.number(what);
  v.y = a.number(what);
  v.z = a.number(what);
  return v;
}


void register_geometry_commands(std::vector<CommandDef>& t) {
  t.push_back({{"brick"}, "[create] brick {x|width} <w> [{y|depth} <d>] [{z|height} <h>]",
               "Brick centred at the origin; a width alone makes a cube. Surfaces 1 +z, 2 -z, 3 -y, 4 -x, 5 +y, 6 +x.",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> d[3];
                 while (!a.done()) {
                   int k = a.choose({"x", "width", "y", "depth", "z", "height"});
                   if (k < 0) a.unexpected("x, y or z");
                   d[k / 2] = a.number(k / 2 == 0 ? "x" : k / 2 == 1 ? "y" : "z");
                 }
                 if (!d[0]) throw JournalError("brick: missing value for x (width)");
                 primitive_done(s, s.model.brick(*d[0], d[1].value_or(*d[0]), d[2].value_or(*d[0])));
               }});
  t.push_back({{"cylinder"}, "[create] cylinder [height|z] <h> {radius <r> | major [radius] <a> minor [radius] <b>}",
               "Cylinder along z centred at the origin (elliptic with major/minor).",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> h, r, ma, mi;
                 while (!a.done()) {
                   int k = a.choose({"height", "z", "radius", "major", "minor"});
                   if (k == 0 || k == 1) h = a.number("height");
                   else if (k == 2) r = a.number("radius");
                   else if (k == 3) { a.accept("radius"); ma = a.number("major radius"); }
                   else if (k == 4) { a.accept("radius"); mi = a.number("minor radius"); }
                   else if (!h && a.peek().is_number()) h = a.number("height");
                   else a.unexpected("height, radius, major or minor");
                 }
                 if (!h) throw JournalError("cylinder: missing value for height");
                 if (ma || mi) {
                   if (!ma || !mi) throw JournalError("cylinder: major and minor radius go together");
                   primitive_done(s, s.model.cylinder(*h, *ma, *mi));
                 } else {
                   if (!r) throw JournalError("cylinder: missing value for radius");
                   primitive_done(s, s.model.cylinder(*h, *r));
                 }
               }});
  t.push_back({{"sphere"}, "[create] sphere radius <r> [inner [radius] <ri>] [xpositive|xnegative] [ypositive|ynegative] "
               "[zpositive|znegative]",
               "Sphere centred at the origin, optionally hollow or cut to half/quarter/octant portions.",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> r;
                 geom::SphereOptions o;
                 while (!a.done()) {
                   int k = a.choose({"radius", "inner", "xpositive", "xnegative", "ypositive", "ynegative", "zpositive",
                                     "znegative", "delete"});
                   if (k == 0) r = a.number("radius");
                   else if (k == 1) { a.accept("radius"); o.inner_radius = a.number("inner radius"); }
                   else if (k == 2 || k == 3) o.x = k == 2 ? 1 : -1;
                   else if (k == 4 || k == 5) o.y = k == 4 ? 1 : -1;
                   else if (k == 6 || k == 7) o.z = k == 6 ? 1 : -1;
                   else if (k == 8) {}
                   else a.unexpected("radius, inner, xpositive, ...");
                 }
                 if (!r) throw JournalError("sphere: missing value for radius");
                 primitive_done(s, s.model.sphere(*r, o));
               }});
  t.push_back({{"torus"}, "[create] torus major [radius] <R> minor [radius] <r>", "Torus about the z axis.",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> R, r;
                 while (!a.done()) {
                   int k = a.choose({"major", "minor"});
                   if (k < 0) a.unexpected("major or minor");
                   a.accept("radius");
                   (k == 0 ? R : r) = a.number(k == 0 ? "major radius" : "minor radius");
                 }
                 if (!R || !r) throw JournalError("torus: needs major radius and minor radius");
                 primitive_done(s, s.model.torus(*R, *r));
               }});
  auto cone_like = [](bool pyramid) {
    return [pyramid](Session& s, Args& a, const EntityList*) {
      const char* cmd = pyramid ? "pyramid" : "frustum";
      std::optional<double> h, r, ma, mi, top;
      std::optional<int> sides;
      while (!a.done()) {
        int k = a.choose({"height", "z", "radius", "major", "minor", "top", "sides"});
        if (k == 0 || k == 1) h = a.number("height");
        else if (k == 2) r = a.number("radius");
        else if (k == 3) { a.accept("radius"); ma = a.number("major radius"); }
        else if (k == 4) { a.accept("radius"); mi = a.number("minor radius"); }
        else if (k == 5) { a.accept("radius"); top = a.number("top radius"); }
        else if (k == 6 && pyramid) sides = a.integer("sides");
        else if (!h && a.peek().is_number()) h = a.number("height");
        else a.unexpected();
      }
      if (!h) throw JournalError(fmt::format("{}: missing value for height", cmd));
      if (pyramid && !sides) throw JournalError("pyramid: missing value for sides");
      if ((ma || mi) && !(ma && mi)) throw JournalError(fmt::format("{}: major and minor radius go together", cmd));
      if (!ma && !r) throw JournalError(fmt::format("{}: missing value for radius", cmd));
      double t = top.value_or(pyramid ? 0.0 : (ma ? *ma : *r));
      int v = pyramid ? (ma ? s.model.pyramid(*h, *sides, *ma, *mi, t) : s.model.pyramid(*h, *sides, *r, t))
                      : (ma ? s.model.frustum(*h, *ma, *mi, t) : s.model.frustum(*h, *r, t));
      primitive_done(s, v);
    };
  };
  t.push_back({{"frustum"}, "[create] frustum [height|z] <h> {radius <r> | major [radius] <a> minor [radius] <b>} [top <t>]",
               "Frustum (cone when top 0) along z; top defaults to the bottom radius.", cone_like(false)});
  t.push_back({{"pyramid"}, "[create] pyramid [height|z] <h> sides <n> {radius <r> | major <a> minor <b>} [top <t>]",
               "Pyramid (frustum of a regular n-gon) along z; top defaults to 0 (apex).", cone_like(true)});
  t.push_back({{"prism"}, "[create] prism [height|z] <h> sides <n> {radius <r> | major [radius] <a> minor [radius] <b>}",
               "Prism of a regular n-gon (circumradius r, a vertex on +x) along z.",
               [](Session& s, Args& a, const EntityList*) {
                 std::optional<double> h, r, ma, mi;
                 std::optional<int> sides;
                 while (!a.done()) {
                   int k = a.choose({"height", "z", "radius", "major", "minor", "sides"});
                   if (k == 0 || k == 1) h = a.number("height");
                   else if (k == 2) r = a.number("radius");
                   else if (k == 3) { a.accept("radius"); ma = a.number("major radius"); }
                   else if (k == 4) { a.accept("radius"); mi = a.number("minor radius"); }
                   else if (k == 5) sides = a.integer("sides");
                   else if (!h && a.peek().is_number()) h = a.number("height");
                   else a.unexpected();
                 }
                 if (!h) throw JournalError("prism: missing value for height");
                 if (!sides) throw JournalError("prism: missing value for sides");
                 if (ma || mi) {
                   if (!ma || !mi) throw JournalError("prism: major and minor radius go together");
                   primitive_done(s, s.model.prism(*h, *sides, *ma, *mi));
                 } else {
                   if (!r) throw JournalError("prism: missing value for radius");
                   primitive_done(s, s.model.prism(*h, *sides, *r));
                 }
               }});

  // transforms, both word orders
  static const char* const kOps[] = {"move", "rotate", "reflect", "scale", "copy"};
  for (int opi = 0; opi < 5; ++opi) {
    const char* op = kOps[opi];
    t.push_back({{"<entities>", op}, fmt::format("{{volume|body|surface}} <ids> {} ...", op),
                 "Transform volumes, bodies (solids or sheets) or the surfaces of sheet bodies: move [x dx] [y dy] [z dz] | move dx [dy [dz]] | move location x y z; "
                 "rotate [angle] a about x|y|z|dx dy dz [center x y z]; reflect x|y|z|nx ny nz; "
                 "scale s | scale x sx y sy z sz [about x y z]; copy [move|rotate|reflect|scale ...]; "
                 "options copy, include_merged.",
                 [opi](Session& s, Args& a, const EntityList* e) { transform(s, a, *e, opi); }});
    if (std::string(op) != "copy")
      t.push_back({{op, "<entities>"}, fmt::format("{} {{volume|body|surface}} <ids> ...", op),
                   "Same as `<entities> " + std::string(op) + " ...`.",
                   [opi](Session& s, Args& a, const EntityList* e) { transform(s, a, *e, opi); }});
  }

  t.push_back({{"subtract"}, "subtract [volume|body] <ids> from [volume|body] <ids> [imprint] [keep|keep_tool]",
               "Boolean difference; the blank keeps its id, tools are deleted unless keep/keep_tool.",
               [](Session& s, Args& a, const EntityList*) {
                 EntityList tools = body_or_volume(s, a);
                 a.expect("from");
                 EntityList blanks = body_or_volume(s, a);
                 geom::BooleanOptions o;
                 while (!a.done()) {
                   int k = a.choose({"imprint", "keep", "keep_tool", "preview"});
                   if (k == 0) o.imprint = true;
                   else if (k == 1) o.keep = true;
                   else if (k == 2) o.keep_tool = true;
                   else if (k < 0) a.unexpected("imprint, keep or keep_tool");
                 }
                 auto tv = volumes_of(s, tools, "subtract"), bv = volumes_of(s, blanks, "subtract");
                 require_unmeshed(s, bv, "subtract");
                 created(s, s.model.subtract(tv, bv, o), "Result");
               }});
  t.push_back({{"unite"}, "unite [volume|body] <ids> [with [volume|body] <ids>] [keep]",
               "Boolean union into one body with the next free id.",
               [](Session& s, Args& a, const EntityList*) {
                 EntityList e = body_or_volume(s, a);
                 auto vols = volumes_of(s, e, "unite");
                 if (a.accept("with")) {
                   auto more = volumes_of(s, body_or_volume(s, a), "unite");
                   vols.insert(vols.end(), more.begin(), more.end());
                 }
                 geom::BooleanOptions o;
                 if (a.accept("keep")) o.keep = true;
                 a.finish();
                 require_unmeshed(s, vols, "unite");
                 created(s, s.model.unite(vols, o), "Result");
               }});
  t.push_back({{"intersect"}, "intersect [volume|body] <ids> [with [volume|body] <ids>] [keep]",
               "Boolean intersection.", [](Session& s, Args& a, const EntityList*) {
                 EntityList e = body_or_volume(s, a);
                 auto vols = volumes_of(s, e, "intersect");
                 if (a.accept("with")) {
                   auto more = volumes_of(s, body_or_volume(s, a), "intersect");
                   vols.insert(vols.end(), more.begin(), more.end());
                 }
                 geom::BooleanOptions o;
                 if (a.accept("keep")) o.keep = true;
                 a.accept("preview");
                 a.finish();
                 require_unmeshed(s, vols, "intersect");
                 created(s, s.model.intersect(vols, o), "Result");
               }});
  t.push_back({{"imprint"}, "imprint {all [with volume all] | [volume|body] <ids> [with {[volume|body] <ids> | curve <ids>}]}",
               "Imprint touching volumes on each other; `with curve`: imprint the curves on the volumes (solids or "
               "sheets): the faces they run across are split, the curves they cross are split at the crossing.",
               [](Session& s, Args& a, const EntityList*) {
                 if (a.accept("all")) {
                   if (a.accept("with")) body_or_volume(s, a);  // `imprint all with volume all`: the same
                   a.finish();
                   s.model.imprint_all();
                   return;
                 }
                 auto vols = volumes_of(s, body_or_volume(s, a), "imprint");
                 if (a.accept("with")) {
                   if (a.accept("curve")) {
                     auto curves = s.parse_ids(a, EntityType::Curve).ids;
                     a.finish();
                     require_unmeshed(s, vols, "imprint");
                     geom::imprint_curves(s.model, vols, curves);
                     return;
                   }
                   auto more = volumes_of(s, body_or_volume(s, a), "imprint");
                   vols.insert(vols.end(), more.begin(), more.end());
                 }
                 a.finish();
                 s.model.imprint(vols);
               }});
  t.push_back({{"merge"}, "merge {all | [volume|body] <ids> | tolerance <t>}",
               "Give coincident surfaces, curves and vertices one id (meshes then conform across them).",
               [](Session& s, Args& a, const EntityList*) {
                 int n;
                 if (a.accept("tolerance")) { s.model.set_merge_tolerance(a.number("merge tolerance")); a.finish(); return; }
                 if (a.accept("all")) {
                   while (!a.done()) a.next();  // merge all [surface|curve|...] : everything is merged together
                   n = s.model.merge_all();
                 } else {
                   auto vols = volumes_of(s, body_or_volume(s, a), "merge");
                   a.finish();
                   n = s.model.merge(vols);
                 }
                 log::info("geom", "Merged {} surface pair{}", n, n == 1 ? "" : "s");
               }});
  t.push_back({{"unmerge"}, "unmerge all", "Undo all merges.", [](Session& s, Args& a, const EntityList*) {
                 a.expect("all");
                 a.finish();
                 s.model.unmerge_all();
               }});
  t.push_back({{"import"}, "import {step|iges|brep|acis} '<file>' [heal|noheal] [...]",
               "Read CAD solids; the model keeps the file's length unit. A relative path is resolved against the journal.",
               [](Session& s, Args& a, const EntityList*) {
                 int k = a.choose({"step", "iges", "brep", "acis"});
                 if (k < 0) a.unexpected("step, iges or brep");
                 if (k == 3) throw JournalError("import acis: ACIS files are not supported (use STEP, IGES or BREP)");
                 std::string f = s.resolve_path(a.string("file name"));
                 geom::ImportOptions o;
                 o.format = k == 0 ? geom::CadFormat::Step : k == 1 ? geom::CadFormat::Iges : geom::CadFormat::Brep;
                 while (!a.done()) {
                   int w = a.choose({"heal", "noheal"});
                   if (w == 0) o.heal = true;
                   else if (w == 1) o.heal = false;
                   else a.next();  // CUBIT's display/attribute options do not change the solids
                 }
                 auto r = s.model.import_file(f, o);
                 log::info("geom", "Imported {} volume{} from {}{}", r.volumes.size(), r.volumes.size() == 1 ? "" : "s", f,
                           r.unit.empty() ? std::string() : " (unit " + r.unit + ")");
               }});
  for (int fmt_i = 0; fmt_i < 3; ++fmt_i) {
    static const char* names[] = {"step", "iges", "brep"};
    t.push_back({{"export", names[fmt_i]}, fmt::format("export {} '<file>' [volume <ids>] [overwrite]", names[fmt_i]),
                 "Write the model's solids; an existing file needs 'overwrite'.",
                 [fmt_i](Session& s, Args& a, const EntityList*) {
                   std::string f = s.resolve_path(a.string("file name"));
                   geom::ExportOptions o;
                   o.format = fmt_i == 0 ? geom::CadFormat::Step : fmt_i == 1 ? geom::CadFormat::Iges : geom::CadFormat::Brep;
                   std::vector<int> vols;
                   while (!a.done()) {
                     if (a.accept("overwrite")) { o.overwrite = true; continue; }
                     auto e = entity_word(a.peek());
                     if (e) {
                       a.next();
                       auto v = volumes_of(s, s.parse_ids(a, *e), "export");
                       vols.insert(vols.end(), v.begin(), v.end());
                       continue;
                     }
                     a.unexpected("overwrite");
                   }
                   s.model.export_file(f, vols, o);
                   log::info("geom", "Exported {}", f);
                 }});
  }
  t.push_back({{"compress"}, "compress [ids] [all]", "Renumber every id space densely from 1, keeping the order (groups too). Groups, blocks, side and node sets, interval, size and scheme settings follow their entities.",
               [](Session& s, Args& a, const EntityList*) {
                 while (!a.done())
                   if (a.choose({"ids", "all", "body", "volume", "surface", "curve", "vertex"}) < 0) a.unexpected();
                 bool meshed = !s.mesh.volume_hexes.empty() || !s.mesh.surface_quads.empty() || !s.mesh.curve_nodes.empty();
                 if (meshed) throw JournalError("compress: the model is meshed; 'delete mesh' first");
                 follow_compressed_ids(s, s.model.compress_ids());
               }});
  t.push_back({{"delete", "<entities>"}, "delete {volume|body|surface|curve|vertex} <ids>",
               "Delete volumes or bodies (and their mesh), or free vertices, free curves and sheet surfaces.",
               [](Session& s, Args& a, const EntityList* e) {
                 a.finish();
                 if (e->type != EntityType::Volume && e->type != EntityType::Body) {
                   delete_free_entities(s, *e);
                   return;
                 }
                 std::vector<int> vols = volumes_of(s, *e, "delete");
                 for (int v : vols) {
                   s.mesh.delete_mesh(GeomRef::volume(v));
                   s.volume_schemes.erase(v);
                 }
                 if (e->type == EntityType::Body) s.model.delete_bodies(e->ids);
                 else s.model.delete_volumes(e->ids);
               }});
  t.push_back({{"<entities>", "name"}, "{body|volume|surface|curve|vertex} <id> name '<name>'",
               "Name an entity; the name can then stand for its id (`volume core`).",
               [](Session& s, Args& a, const EntityList* e) {
                 if (e->ids.size() != 1) throw JournalError(fmt::format("{}: give exactly one entity to name", a.command()));
                 std::string n = a.string("name");
                 a.finish();
                 std::string given = s.model.set_name(e->type, e->ids[0], n);
                 if (given != n && !given.empty()) log::info("geom", "name '{}' is taken; {} {} is named '{}'", n,
                                                             entity_name(e->type), e->ids[0], given);
               }});
  t.push_back({{"<entities>", "rename"}, "{body|volume|surface|curve|vertex} <id> rename '<name>'", "Same as name.",
               [](Session& s, Args& a, const EntityList* e) {
                 if (e->ids.size() != 1) throw JournalError(fmt::format("{}: give exactly one entity to name", a.command()));
                 std::string n = a.string("name");
                 a.finish();
                 s.model.set_name(e->type, e->ids[0], n);
               }});
  t.push_back({{"list", "model"}, "list model", "Counts of bodies, volumes, surfaces, curves, vertices and the volumes.",
               [](Session& s, Args& a, const EntityList*) {
                 a.finish();
                 log::info("list", "{}", s.model.describe_model());
               }});
  t.push_back({{"list", "<entities>"}, "list {body|volume|surface|curve|vertex} <ids>",
               "Describe entities. One id: type, bounding box, measure, centroid (and normal), owners and children. "
               "Several ids (`list surface all`): one line each with id, type, centroid (surfaces: and normal; "
               "curves: midpoint), size and owner volumes, to check CUBIT ids.",
               [](Session& s, Args& a, const EntityList* e) {
                 while (!a.done()) a.next();  // list options (ids, geometry, ...) only change the format in CUBIT
                 if (e->ids.size() == 1) {
                   log::info("list", "{}", s.model.describe(e->type, e->ids[0]));
                   return;
                 }
                 std::string out = fmt::format("{} {}s", e->ids.size(), geom::to_string(e->type));
                 if (e->type == EntityType::Body) out = fmt::format("{} bodies", e->ids.size());
                 if (e->type == EntityType::Vertex) out = fmt::format("{} vertices", e->ids.size());
                 for (int id : e->ids) out += "\n  " + s.model.summary(e->type, id);
                 log::info("list", "{}", out);
               }});
}

}  // namespace hexloom::journal::detail

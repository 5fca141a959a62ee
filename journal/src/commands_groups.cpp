// Groups (`group "bc" add node in surface 6`, `group 2 name "top"`, `group "c" intersect a with b`,
// `delete group ...`, `list group`), and the members that blocks, node sets and side sets take from entity lists
// (geometry, groups, nodes, faces, hexes).
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "entity_lists.hpp"
#include "fe_members.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/volmesh/mesh_edit.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

using geom::EntityType;

namespace {

/// Node ids of a face, tri or hex, sorted: the key that finds it whatever its orientation.
template <class A>
auto sorted_key(const A& a) {
  std::array<std::uint32_t, std::tuple_size_v<A>> k;
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = a[i].v;
  std::sort(k.begin(), k.end());
  return k;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<int> group_by_name(const Session& s, const std::string& name) {
  for (auto& [id, g] : s.groups)
    if (lower(g.name) == lower(name)) return id;
  return std::nullopt;
}

/// The group a command names: `"name"` (created when `create` and it does not exist yet), a bare name, or an id.
int group_target(Session& s, Args& a, bool create) {
  if (a.done()) a.unexpected("a group name or id");
  const Token& t = a.peek();
  if (t.is_number()) {
    int id = a.integer("group id");
    if (!s.groups.count(id)) throw JournalError(fmt::format("{}: group {} does not exist", a.command(), id));
    return id;
  }
  std::string name = a.next().text;
  if (auto id = group_by_name(s, name)) return *id;
  if (!create) throw JournalError(fmt::format("{}: no group is named '{}'", a.command(), name));
  if (!geom::Model::valid_name(name))
    throw JournalError(fmt::format("{}: '{}' is not a valid group name (a letter or '_', then letters, digits, '.', "
                                   "'_' or '@')", a.command(), name));
  int id = s.next_group_id++;
  s.groups[id] = Group{id, name, {}};
  return id;
}

/// `[group] <id|name>` operand of intersect/unite/subtract.
int group_operand(Session& s, Args& a) {
  if (!a.done() && !a.peek().quoted && a.peek().lower() == "group") a.next();
  return group_target(s, a, false);
}

std::string describe(const Session& s, const Group& g) {
  std::string geo;
  std::map<EntityType, int> counts;
  for (auto& [t, id] : g.members.geometry) ++counts[t];
  for (auto& [t, n] : counts)
    geo += fmt::format(", {} {}", n, n == 1 ? entity_name(t) : t == EntityType::Vertex ? "vertices" : entity_name(t) + "s");
  (void)s;
  const std::string tris =
      g.members.tris.empty() ? "" : fmt::format(", {} tri{}", g.members.tris.size(), g.members.tris.size() == 1 ? "" : "s");
  return fmt::format("group {} '{}': {} group{}, {} node{}, {} edge{}, {} face{}{}, {} hex{}{}", g.id, g.name,
                     g.members.groups.size(), g.members.groups.size() == 1 ? "" : "s", g.members.nodes.size(),
                     g.members.nodes.size() == 1 ? "" : "s", g.members.edges.size(),
                     g.members.edges.size() == 1 ? "" : "s", g.members.faces.size(),
                     g.members.faces.size() == 1 ? "" : "s", tris, g.members.hexes.size(),
                     g.members.hexes.size() == 1 ? "" : "es", geo);
}

void group_command(Session& s, Args& a) {
  if (a.done()) a.unexpected("a group name or id");
  // operations that create: add, equals, intersect, unite, subtract; the others need the group
  std::size_t save = a.position();
  a.next();
  int op = a.choose({"add", "remove", "equals", "name", "rename", "intersect", "unite", "subtract"});
  a.seek(save);
  if (op < 0) {
    // `group walls size 2`, `group 2 interval 4`: a command on the group's geometry (all of one type)
    bool named = a.peek().is_number() ? s.groups.count(static_cast<int>(a.peek().number())) != 0
                                      : group_by_name(s, a.peek().text).has_value();
    if (named && a.has(1)) {
      EntityList e = s.group_entities(a);
      std::string line = entity_name(e.type);
      for (int id : e.ids) line += fmt::format(" {}", id);
      while (!a.done()) {
        const Token& t = a.next();
        const char* quote = !t.quoted ? "" : t.text.find('"') == std::string::npos ? "\"" : "'";
        line += fmt::format(" {}{}{}", quote, t.text, quote);
      }
      s.execute_line(line);
      return;
    }
    a.next();
    if (a.done()) a.unexpected("add, remove, equals, name, intersect, unite or subtract");
    a.unexpected("add, remove, equals, name, intersect, unite or subtract");
  }
  bool creates = op == 0 || op == 2 || op >= 5;
  // an operation that fails leaves no new group behind
  bool existed = true;
  if (!a.peek().is_number()) existed = group_by_name(s, a.peek().text).has_value();
  int gid = group_target(s, a, creates);
  try {
    a.next();  // the operation word
    Group& g = s.groups.at(gid);
    if (op == 0 || op == 1 || op == 2) {
      Selection sel = s.parse_selection(a);
      a.finish();
      if (std::find(sel.groups.begin(), sel.groups.end(), gid) != sel.groups.end())
        throw JournalError(fmt::format("{}: a group cannot hold itself", a.command()));
      if (op == 0) g.members.add(sel);
      else if (op == 1) g.members.remove(sel);
      else g.members = sel;
    } else if (op == 3 || op == 4) {
      std::string name = a.string("group name");
      a.finish();
      if (!geom::Model::valid_name(name))
        throw JournalError(fmt::format("{}: '{}' is not a valid group name", a.command(), name));
      if (auto other = group_by_name(s, name); other && *other != gid)
        throw JournalError(fmt::format("{}: group {} is already named '{}'", a.command(), *other, name));
      g.name = name;
    } else {
      int first = group_operand(s, a);
      if (op == 7) a.expect("from");
      else a.expect("with");
      int second = group_operand(s, a);
      a.finish();
      Selection x = expand_groups(s, s.groups.at(first).members);
      Selection y = expand_groups(s, s.groups.at(second).members);
      if (op == 5) x.intersect(y);
      else if (op == 6) x.add(y);
      else { y.remove(x); x = y; }  // subtract <first> from <second>
      s.groups.at(gid).members = x;
    }
    log::info("group", "{}", describe(s, s.groups.at(gid)));
  } catch (...) {
    if (!existed) s.groups.erase(gid);
    throw;
  }
}

/// `skin {volume|body} <ids> [make group <id|'name'>]`: the boundary faces of the volumes' meshes taken together
/// (quads of hexes, triangles of tets; faces between two of the volumes are not in it), as a group.
void skin_command(Session& s, Args& a) {
  int t = a.choose({"volume", "body"});
  if (t < 0) a.unexpected("volume or body");
  std::vector<int> vols = parse_kind_ids(s, a, t == 0 ? Kind::Volume : Kind::Body);
  if (t == 1) vols = s.model.bodies_volumes(vols);
  std::optional<int> gid;
  std::string gname;
  if (a.accept("make")) {
    a.expect("group");
    if (a.done()) a.unexpected("a group id or name");
    if (a.peek().is_number()) {
      gid = a.integer("group id");
      if (*gid < 1) throw JournalError(fmt::format("{}: group id {} is not positive", a.command(), *gid));
    } else {
      gname = a.next().text;
      if (!geom::Model::valid_name(gname))
        throw JournalError(fmt::format("{}: '{}' is not a valid group name", a.command(), gname));
    }
  }
  a.finish();
  if (vols.empty()) throw JournalError(fmt::format("{}: no volume to skin", a.command()));
  volmesh::Skin sk = volmesh::skin(s.mesh, vols);
  // faces and tris as their surfaces hold them (lists and sets find them by their nodes)
  std::map<std::array<std::uint32_t, 4>, Quad> quads;
  for (auto& [sf, qs] : s.mesh.surface_quads)
    for (const Quad& q : qs) quads.emplace(sorted_key(q), q);
  std::map<std::array<std::uint32_t, 3>, Tri> tris;
  for (auto& [sf, ts] : s.mesh.surface_tris)
    for (const Tri& tr : ts) tris.emplace(sorted_key(tr), tr);
  Selection sel;
  for (const Quad& q : sk.quads) {
    auto it = quads.find(sorted_key(q));
    sel.faces.push_back(it != quads.end() ? it->second : q);
  }
  for (const Tri& tr : sk.tris) {
    auto it = tris.find(sorted_key(tr));
    sel.tris.push_back(it != tris.end() ? it->second : tr);
  }
  const std::string vlist = " " + id_list(vols);
  if (!gid && gname.empty()) {
    log::info("skin", "skin of volume{}{}: {} faces, {} tris (no group made)", vols.size() == 1 ? "" : "s", vlist,
              sel.faces.size(), sel.tris.size());
    return;
  }
  int id = 0;
  if (gid) {
    id = *gid;
    if (!s.groups.count(id)) s.groups[id] = Group{id, fmt::format("skin{}", id), {}};
    s.next_group_id = std::max(s.next_group_id, id + 1);
  } else if (auto found = group_by_name(s, gname)) {
    id = *found;
  } else {
    id = s.next_group_id++;
    s.groups[id] = Group{id, gname, {}};
  }
  s.groups.at(id).members = sel;
  log::info("skin", "skin of volume{}{}: {}", vols.size() == 1 ? "" : "s", vlist, describe(s, s.groups.at(id)));
}

}  // namespace

// ---- members of blocks, node sets and side sets ----

namespace {

std::string allowed_list(std::initializer_list<EntityType> allowed) {
  std::string l;
  for (EntityType t : allowed) {
    if (!l.empty()) l += "|";
    l += entity_name(t);
  }
  return l;
}

/// Geometry of the selection as GeomRefs of the allowed types (bodies become their volumes when volumes are allowed).
std::vector<GeomRef> geometry_refs(Session& s, const Selection& sel, const char* kind,
                                   std::initializer_list<EntityType> allowed) {
  std::vector<GeomRef> out;
  auto ok = [&](EntityType t) { return std::find(allowed.begin(), allowed.end(), t) != allowed.end(); };
  for (auto& [t, id] : sel.geometry) {
    if (t == EntityType::Body && ok(EntityType::Volume) && !ok(EntityType::Body)) {
      for (int v : s.model.body_volumes(id)) out.push_back(GeomRef::volume(v));
      continue;
    }
    if (!ok(t))
      throw JournalError(fmt::format("{}: a {} takes {} (or mesh entities), not {} {}", kind, kind, allowed_list(allowed),
                                     entity_name(t), id));
    out.push_back(GeomRef{static_cast<std::int8_t>(static_cast<int>(t)), id});
  }
  return out;
}

template <class T, class Key>
void merge_list(std::vector<T>& to, const std::vector<T>& from, bool remove, Key key) {
  std::set<decltype(key(from.front()))> have;
  if (remove) {
    for (const T& t : from) have.insert(key(t));
    std::erase_if(to, [&](const T& t) { return have.count(key(t)) != 0; });
    return;
  }
  for (const T& t : to) have.insert(key(t));
  for (const T& t : from)
    if (have.insert(key(t)).second) to.push_back(t);
}

auto node_key = [](NodeId n) { return n.v; };
auto quad_key = [](const Quad& q) { return sorted_key(q); };
auto hex_key = [](const Hex& h) { return sorted_key(h); };

/// Mesh edges as the curves they cover: blocks (BAR2) and side sets (quad edges in 2-D) hold whole curves, so
/// `block 3 edge all in (curve with not is_merged in surface 1 2)` becomes those curves. Edges that cover part of a
/// curve are an error.
std::vector<GeomRef> curves_of_edges(const Session& s, const std::vector<std::array<NodeId, 2>>& edges,
                                     const char* kind, int id) {
  if (edges.empty()) return {};
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> owner;
  std::map<int, std::size_t> total;
  for (auto& [c, nodes] : s.mesh.curve_nodes)
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      owner[{std::min(nodes[i].v, nodes[i + 1].v), std::max(nodes[i].v, nodes[i + 1].v)}] = c;
      ++total[c];
    }
  std::map<int, std::size_t> got;
  for (auto& e : edges) {
    auto it = owner.find({std::min(e[0].v, e[1].v), std::max(e[0].v, e[1].v)});
    if (it == owner.end())
      throw JournalError(fmt::format("{} {}: a mesh edge of the list is no longer in the mesh", kind, id));
    ++got[it->second];
  }
  std::vector<GeomRef> out;
  for (auto [c, n] : got) {
    if (n != total[c])
      throw JournalError(fmt::format("{} {}: the list has {} of the {} mesh edges of curve {}; a {} takes the edges "
                                     "of whole curves (give 'curve {}')", kind, id, n, total[c], c, kind, c));
    out.push_back(GeomRef::curve(c));
  }
  return out;
}

/// Triangles as the surfaces they cover (skins of tet meshes, `tri in surface 3`): blocks and side sets hold the
/// triangles of whole surfaces, so a list of tris becomes those surfaces. Tris that cover part of a surface are an
/// error naming the surface.
std::vector<GeomRef> surfaces_of_tris(const Session& s, const std::vector<Tri>& tris, const char* kind, int id) {
  if (tris.empty()) return {};
  std::map<std::array<std::uint32_t, 3>, int> owner;
  for (auto& [sf, ts] : s.mesh.surface_tris)
    for (const Tri& t : ts) owner[sorted_key(t)] = sf;
  std::map<int, std::size_t> got;
  for (const Tri& t : tris) {
    auto it = owner.find(sorted_key(t));
    if (it == owner.end())
      throw JournalError(fmt::format("{} {}: a tri of the list is no longer in the mesh", kind, id));
    ++got[it->second];
  }
  std::vector<GeomRef> out;
  for (auto [sf, n] : got) {
    std::size_t total = s.mesh.surface_tris.at(sf).size();
    if (n != total)
      throw JournalError(fmt::format("{} {}: the list has {} of the {} tris of surface {}; a {} takes the tris of "
                                     "whole surfaces (give 'surface {}')", kind, id, n, total, sf, kind, sf));
    out.push_back(GeomRef::surface(sf));
  }
  return out;
}

/// What a block or side set cannot take, said for the entity list or, through nested groups (each once), for the
/// group that holds it: a geometry entity of another type (bodies count as their volumes where volumes are taken),
/// nodes, hexes. Node sets take every kind. CUBIT's behaviour for a group holding such an entity is not in the
/// reference notes; silently leaving it out would make a smaller set than the journal asked for, so it is an error.
void refuse_members(const Session& s, const Selection& sel, const char* kind, int id,
                    std::initializer_list<EntityType> allowed, const Group* in, std::set<int>& seen) {
  const bool side_set = std::string_view(kind) == "sideset";
  const char* takes = side_set ? "a side set takes surfaces, curves, faces and edges"
                               : "a block takes volumes, surfaces, curves, vertices, hexes, faces, nodes and the edges "
                                 "of whole curves";
  auto ok = [&](EntityType t) { return std::find(allowed.begin(), allowed.end(), t) != allowed.end(); };
  auto refuse = [&](const std::string& what, const std::string& plural, const std::string& hint) {
    if (in)
      throw JournalError(fmt::format("{} {}: group '{}' holds {}; {}, not {}{}", kind, id, in->name, what, takes, plural,
                                     hint));
    throw JournalError(fmt::format("{} {}: {}, not {}{}", kind, id, takes, what, hint));
  };
  for (auto& [t, eid] : sel.geometry) {
    if (ok(t) || (t == EntityType::Body && ok(EntityType::Volume))) continue;
    std::string hint;
    if (side_set && (t == EntityType::Volume || t == EntityType::Body))
      hint = fmt::format(" (for the boundary of {0} {1}: 'sideset {2} add surface in {0} {1}')", entity_name(t), eid, id);
    const std::string name = entity_name(t);
    refuse(fmt::format("{} {}", name, eid),
           t == EntityType::Body ? "bodies" : t == EntityType::Vertex ? "vertices" : name + "s", hint);
  }
  // nodes and hexes given directly have their own messages (apply_members); in a group they are said here
  if (in && side_set && !sel.nodes.empty()) refuse(fmt::format("{} node{}", sel.nodes.size(), sel.nodes.size() == 1 ? "" : "s"), "nodes",
                                 " (nodes go in a nodeset)");
  if (in && side_set && !sel.hexes.empty())
    refuse(fmt::format("{} hex{}", sel.hexes.size(), sel.hexes.size() == 1 ? "" : "es"), "hexes",
           " (give the faces: 'face in hex ...' or the surfaces)");
  for (int g : sel.groups)
    if (seen.insert(g).second && s.groups.count(g))
      refuse_members(s, s.groups.at(g).members, kind, id, allowed, &s.groups.at(g), seen);
}

void refuse_members(const Session& s, const Selection& given, const char* kind, int id,
                    std::initializer_list<EntityType> allowed) {
  std::set<int> seen;
  refuse_members(s, given, kind, id, allowed, nullptr, seen);
}

}  // namespace

std::vector<GeomRef> apply_members(Session& s, io::BlockDef& d, const Selection& given, bool remove,
                                   std::initializer_list<EntityType> allowed) {
  refuse_members(s, given, "block", d.id, allowed);
  Selection sel = expand_groups(s, given);
  std::vector<GeomRef> refs = geometry_refs(s, sel, "block", allowed);
  for (const GeomRef& c : curves_of_edges(s, sel.edges, "block", d.id)) refs.push_back(c);
  for (const GeomRef& f : surfaces_of_tris(s, sel.tris, "block", d.id)) refs.push_back(f);
  if (!remove) {
    // one block holds one dimension
    int dim = d.held_dim();
    auto check = [&](int got, const std::string& what) {
      if (dim >= 0 && got != dim)
        throw JournalError(fmt::format("block {}: one block holds one kind of entity (it has {}), not {}", d.id,
                                       dim == 3   ? "volumes/hexes"
                                       : dim == 2 ? "surfaces/faces"
                                       : dim == 1 ? "curves"
                                                  : "vertices/nodes",
                                       what));
      dim = got;
    };
    for (const GeomRef& g : refs)
      check(g.dim, g.dim == 0 ? std::string("vertices") : entity_name(static_cast<EntityType>(g.dim)) + "s");
    if (!sel.hexes.empty()) check(3, "hexes");
    if (!sel.faces.empty()) check(2, "faces");
    if (!sel.nodes.empty()) check(0, "nodes");
  }
  merge_list(d.hexes, sel.hexes, remove, hex_key);
  merge_list(d.faces, sel.faces, remove, quad_key);
  merge_list(d.nodes, sel.nodes, remove, node_key);
  return refs;
}

std::vector<GeomRef> apply_members(Session& s, io::SetDef& d, const Selection& given, bool remove,
                                   std::initializer_list<EntityType> allowed, bool node_set) {
  const char* kind = node_set ? "nodeset" : "sideset";
  if (!node_set) refuse_members(s, given, kind, d.id, allowed);
  Selection sel = expand_groups(s, given);
  std::vector<GeomRef> refs = geometry_refs(s, sel, kind, allowed);
  if (node_set) {
    // mesh entities bring their nodes
    std::vector<NodeId> nodes = sel.nodes;
    for (auto& e : sel.edges) nodes.insert(nodes.end(), e.begin(), e.end());
    for (auto& q : sel.faces) nodes.insert(nodes.end(), q.begin(), q.end());
    for (auto& h : sel.hexes) nodes.insert(nodes.end(), h.begin(), h.end());
    for (auto& t : sel.tris) nodes.insert(nodes.end(), t.begin(), t.end());
    merge_list(d.nodes, nodes, remove, node_key);
  } else {
    if (!sel.nodes.empty() || !sel.hexes.empty())
      throw JournalError(fmt::format("sideset {}: a side set takes surfaces, curves, faces and edges, not {}", d.id,
                                     !sel.nodes.empty() ? "nodes" : "hexes"));
    for (const GeomRef& c : curves_of_edges(s, sel.edges, "sideset", d.id)) refs.push_back(c);
    for (const GeomRef& f : surfaces_of_tris(s, sel.tris, "sideset", d.id)) refs.push_back(f);
    merge_list(d.faces, sel.faces, remove, quad_key);
  }
  return refs;
}

void register_group_commands(std::vector<CommandDef>& t) {
  t.push_back({{"group"},
               "group {'<name>'|<id>} {add|remove|equals} <lists> | group <g> name '<n>' | group '<name>' "
               "{intersect|unite} <g1> with <g2> | group '<name>' subtract <g1> from <g2>",
               "Groups of geometry and mesh entities: `group \"bc\" add node in surface 6`, `group \"f\" add face in "
               "(surface with not is_merged)`, `group \"top\" add surface with z_coord > 0`. A quoted name that does "
               "not exist yet creates the group (ids from 1). Lists take every entity-list form: ids, `a to b`, "
               "`all`, `except`, names, `in <list>` (chained), `with <filter>`, `(at x y z ordinal n)`, `group <g>`.",
               [](Session& s, Args& a, const EntityList*) { group_command(s, a); }});
  t.push_back({{"skin"}, "skin {volume|body} <ids> [make group <id|'<name>'>]",
               "The boundary faces of the volumes' meshes taken together (quads of hexes, tris of tets; faces shared "
               "by two of the volumes are left out), printed as counts or made a group (replacing its members): "
               "`skin volume 1 make group 5`, then `nodeset 1 add node in tri in group 5`.",
               [](Session& s, Args& a, const EntityList*) { skin_command(s, a); }});
  t.push_back({{"delete", "group"}, "delete group {<ids>|'<names>'|all}", "Remove groups (not their entities).",
               [](Session& s, Args& a, const EntityList*) {
                 if (s.groups.empty() && !a.done() && a.peek().lower() == "all") { a.next(); a.finish(); return; }
                 std::vector<int> ids = parse_kind_ids(s, a, Kind::Group);
                 a.finish();
                 for (int g : ids) s.groups.erase(g);
                 // members that were these groups go too
                 for (auto& [id, g] : s.groups)
                   std::erase_if(g.members.groups, [&](int x) { return !s.groups.count(x); });
               }});
  t.push_back({{"list", "group"}, "list group [<ids>|'<names>'|all]", "Describe groups: name and member counts.",
               [](Session& s, Args& a, const EntityList*) {
                 std::vector<int> ids;
                 if (a.done()) {
                   for (auto& [id, g] : s.groups) ids.push_back(id);
                 } else {
                   ids = parse_kind_ids(s, a, Kind::Group);
                 }
                 a.finish();
                 if (ids.empty()) log::info("list", "no groups");
                 for (int id : ids) log::info("list", "{}", describe(s, s.groups.at(id)));
               }});
}

}  // namespace hexloom::journal::detail

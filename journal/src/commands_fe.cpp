// Finite-element model commands: blocks, node sets, side sets, and Exodus export.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/version.hpp"
#include "hexloom/io/element_types.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/primal/vtk_export.hpp"
#include "hexloom/volmesh/model_hexes.hpp"
#include "fe_members.hpp"
#include "registry.hpp"
#include "volume_mesh.hpp"

#include <chrono>
#include <ctime>

namespace hexloom::journal::detail {

using geom::EntityType;

namespace {

std::vector<int> id_list(Args& a, const std::vector<int>& existing, const char* what) {
  std::vector<int> ids;
  if (a.accept("all")) return existing;
  while (!a.done() && a.peek().is_number()) {
    int first = a.integer(what);
    if (a.accept("to")) {
      int last = a.integer("range end");
      for (int i = first; i <= last; ++i) ids.push_back(i);
    } else {
      ids.push_back(first);
    }
  }
  if (ids.empty()) a.unexpected(fmt::format("{} id", what));
  for (int i : ids)
    if (i <= 0) throw JournalError(fmt::format("{}: {} id must be positive, got {}", a.command(), what, i));
  return ids;
}

template <class Map>
std::vector<int> keys(const Map& m) {
  std::vector<int> k;
  for (auto& [id, v] : m) k.push_back(id);
  return k;
}

/// `<set> <ids> [add|remove] <entities>` | `name '<n>'` | `element type <t>` (blocks).
const char* dim_plural(int dim) {
  static const char* names[] = {"vertices", "curves", "surfaces", "volumes"};
  return dim >= 0 && dim <= 3 ? names[dim] : "entities";
}

/// The dimension of what a block or set holds now (its entities, or its hexes, faces or nodes given one by one);
/// -1 when it holds nothing.
template <class Def>
int held_dim(const Def& d) {
  if constexpr (std::is_same_v<Def, io::BlockDef>) return d.held_dim();
  return d.entities.empty() ? -1 : d.entities.front().dim;
}

template <class Def>
void set_command(Session& s, Args& a, std::map<int, Def>& defs, const char* kind,
                 std::initializer_list<EntityType> allowed, bool is_block) {
  std::vector<int> ids = id_list(a, keys(defs), kind);
  if (a.done()) a.unexpected("an entity list, 'name' or 'element type'");
  if (a.accept("name")) {
    if (ids.size() != 1) throw JournalError(fmt::format("{} name: give one {} id", kind, kind));
    std::string n = a.string("name");
    a.finish();
    auto it = defs.find(ids[0]);
    if (it == defs.end()) throw JournalError(fmt::format("{} {} does not exist", kind, ids[0]));
    it->second.name = n;
    return;
  }
  if (is_block && a.choose({"element", "elem"}) >= 0) {
    a.accept("type");
    std::string type = a.string("element type");
    a.finish();
    auto t = io::element_type(type);
    if (!t)
      throw JournalError(fmt::format("block element type: '{}' is not supported (volumes: {}; surfaces: {}; curves: {}; "
                                     "vertices and nodes: {})",
                                     type, io::element_type_names(3), io::element_type_names(2),
                                     io::element_type_names(1), io::element_type_names(0)));
    for (int id : ids)  // every block checked before any changes
      if (auto it = defs.find(id); it != defs.end())
        if (const int held = held_dim(it->second); held >= 0 && held != t->dim)
          throw JournalError(fmt::format("block {}: element type {} is for {}, the block holds {}", id, t->name,
                                         dim_plural(t->dim), held == 0 ? "vertices or nodes" : dim_plural(held)));
    for (int id : ids) {
      // a block named before it holds entities keeps the type for them (`block 1 element type hex20` first)
      Def& d = defs[id];
      d.id = id;
      if constexpr (std::is_same_v<Def, io::BlockDef>) d.elem_type = type;
    }
    return;
  }
  bool remove = false;
  if (a.accept("add")) {}
  else if (a.accept("remove")) remove = true;
  if (ids.size() != 1) throw JournalError(fmt::format("{}: give one {} id", kind, kind));
  Selection sel = s.parse_selection(a);
  a.finish();
  Def d = defs.count(ids[0]) ? defs.at(ids[0]) : Def{};
  d.id = ids[0];
  // mesh entities go in here; the geometry comes back (groups expanded, types checked) for the loop below
  std::vector<GeomRef> refs;
  if constexpr (std::is_same_v<Def, io::BlockDef>) {
    refs = apply_members(s, d, sel, remove, allowed);
    if (!d.elem_type.empty() && (!d.hexes.empty() || !d.faces.empty() || !d.nodes.empty())) {
      auto t = io::element_type(d.elem_type);
      int dim = !d.hexes.empty() ? 3 : !d.faces.empty() ? 2 : 0;
      if (t && t->dim != dim)
        throw JournalError(fmt::format("block {}: its element type {} is for {}; {} cannot be added", d.id, t->name,
                                       dim_plural(t->dim), dim == 3 ? "hexes" : dim == 2 ? "faces" : "nodes"));
    }
  } else {
    refs = apply_members(s, d, sel, remove, allowed, std::string_view(kind) == "nodeset");
  }
  for (const GeomRef& g : refs) {
    const EntityType etype = static_cast<EntityType>(g.dim);
    const int id = g.id;
    auto it = std::find(d.entities.begin(), d.entities.end(), g);
    if (remove) {
      if (it != d.entities.end()) d.entities.erase(it);
    } else if (it == d.entities.end()) {
      // blocks and side sets hold one kind of entity; a node set is only nodes, of any entities (CUBIT's
      // `nodeset 1 surface 2` then `nodeset 1 add curve 5`, or a group of a volume and a surface)
      if (std::string_view(kind) != "nodeset" && !d.entities.empty() && d.entities.front().dim != g.dim)
        throw JournalError(fmt::format("{} {}: one {} holds one kind of entity (it has {})", kind, d.id, kind,
                                       dim_plural(d.entities.front().dim)));
      if constexpr (std::is_same_v<Def, io::BlockDef>) {
        if (!d.elem_type.empty()) {
          auto t = io::element_type(d.elem_type);
          if (t && t->dim != g.dim)
            throw JournalError(fmt::format("block {}: its element type {} is for {}; {} {} cannot be added", d.id,
                                           t->name, dim_plural(t->dim), entity_name(etype), id));
        }
        if (!s.fe.duplicate_block_elements)
          for (auto& [other, od] : defs) {
            if (other == d.id) continue;
            auto o = std::find(od.entities.begin(), od.entities.end(), g);
            if (o == od.entities.end()) continue;
            od.entities.erase(o);
            log::info("block", "{} {} moved from block {} to block {} (set duplicate block elements off)",
                      entity_name(etype), id, other, d.id);
          }
      }
      d.entities.push_back(g);
    }
  }
  defs[ids[0]] = std::move(d);
}

void export_mesh(Session& s, Args& a, const char* cmd) {
  std::string f = s.resolve_path(a.string("file name"));
  bool overwrite = false;
  int dim = 3;
  std::vector<int> only_blocks;
  while (!a.done()) {
    int k = a.choose({"overwrite", "dimension", "block"});
    if (k == 0) overwrite = true;
    else if (k == 1) {
      dim = a.integer("dimension");
      if (dim != 2 && dim != 3) throw JournalError(fmt::format("{}: dimension must be 2 or 3", cmd));
    } else if (k == 2) {
      auto ids = id_list(a, keys(s.fe.blocks), "block");
      only_blocks.insert(only_blocks.end(), ids.begin(), ids.end());
    } else a.unexpected("overwrite, dimension or block");
  }
  std::string ext = std::filesystem::path(f).extension().string();
  if (ext == ".vtu" || ext == ".vtk") {
    // ParaView view of every meshed volume (blocks and sets are Exodus concepts)
    std::vector<int> vols;
    for (auto& [v, h] : s.mesh.volume_hexes)
      if (!h.empty()) vols.push_back(v);
    if (vols.empty()) throw JournalError(fmt::format("{}: no volume is meshed", cmd));
    if (std::filesystem::exists(f) && !overwrite)
      throw JournalError(fmt::format("{} {}: file exists (add 'overwrite' to replace it)", cmd, f));
    std::vector<NodeId> l2g;
    HexMesh m = volmesh::volumes_hex_mesh(s.mesh, vols, l2g);
    primal::write_vtk(m, f);
    log::info("export", "Exported {} hexes and {} nodes to {}", m.num_hexes(), m.num_nodes(), f);
    return;
  }
  io::FeModel fe = s.fe;
  resolve_composite_members(s, fe);
  if (!only_blocks.empty()) {
    std::map<int, io::BlockDef> keep;
    for (int b : only_blocks) {
      auto it = fe.blocks.find(b);
      if (it == fe.blocks.end()) throw JournalError(fmt::format("{}: block {} does not exist", cmd, b));
      keep[b] = it->second;
    }
    fe.blocks = keep;
  }
  std::optional<phases::Scope> phase(std::in_place, "export: assemble");
  io::ExodusModel ex = io::assemble_exodus(s.mesh, s.model, fe, dim, s.title);
  phase.reset();
  auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[32], tim[32];
  std::strftime(date, sizeof date, "%m/%d/%Y", std::localtime(&now));
  std::strftime(tim, sizeof tim, "%H:%M:%S", std::localtime(&now));
  ex.qa.push_back({"hexloom", kVersion, date, tim});
  ex.info.push_back(fmt::format("hexloom {} all-hex mesh", kVersion));
  phase.emplace("export: write");
  io::write_exodus(ex, f, overwrite);
  phase.reset();
  log::info("export", "Exported {} element{} and {} node{} in {} block{} to {}", ex.num_elems(),
            ex.num_elems() == 1 ? "" : "s", ex.coords.size(), ex.coords.size() == 1 ? "" : "s", ex.blocks.size(),
            ex.blocks.size() == 1 ? "" : "s", f);
}

/// The geometry and the mesh entities given one by one of a block or set, e.g. "volumes 1 2, 12 hexes".
std::string members_text(const std::vector<GeomRef>& ents, std::size_t hexes, std::size_t faces, std::size_t nodes,
                         std::size_t edges) {
  std::string out;
  if (!ents.empty()) {
    out = dim_plural(ents.front().dim);
    for (const GeomRef& g : ents) out += fmt::format(" {}", g.id);
  }
  for (auto [n, what] : {std::pair{hexes, "hexes"}, {faces, "faces"}, {nodes, "nodes"}, {edges, "edges"}})
    if (n) out += fmt::format("{}{} {} given one by one", out.empty() ? "" : ", ", n, what);
  return out.empty() ? "no entities" : out;
}

/// `list block|nodeset|sideset [<ids>|all]`: each definition (name, element type, entities) with what an export
/// would write for it now (elements and nodes, nodes, sides), or why it cannot be counted yet.
void list_fe_sets(Session& s, Args& a, const char* kind) {
  const std::string k = kind;
  const std::vector<int> existing =
      k == "block" ? keys(s.fe.blocks) : k == "nodeset" ? keys(s.fe.node_sets) : keys(s.fe.side_sets);
  const std::vector<int> ids = a.done() ? existing : id_list(a, existing, kind);
  a.finish();
  for (int id : ids)
    if (std::find(existing.begin(), existing.end(), id) == existing.end())
      throw JournalError(fmt::format("list {}: {} {} does not exist", kind, kind, id));
  std::optional<io::ExodusModel> ex;
  std::string why;
  try {
    io::FeModel fe = s.fe;
    resolve_composite_members(s, fe);
    ex = io::assemble_exodus(s.mesh, s.model, fe, 3, s.title);
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::string out;
  if (k == "block") {
    for (int id : ids) {
      const io::BlockDef& d = s.fe.blocks.at(id);
      out += fmt::format("\n  block {}{}: {}", id, d.name.empty() ? "" : " '" + d.name + "'",
                         members_text(d.entities, d.hexes.size(), d.faces.size(), d.nodes.size(), 0));
      const io::ExodusBlock* b = nullptr;
      if (ex)
        for (const auto& eb : ex->blocks)
          if (eb.id == id) b = &eb;
      if (b) {
        std::vector<std::int64_t> nodes = b->conn;
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        out += fmt::format(", {} {} elements, {} nodes", b->num_elems(), b->elem_type, nodes.size());
      } else {
        out += fmt::format(", element type {}", d.elem_type.empty() ? "by its entities" : d.elem_type);
        if (ex) out += ", not written (no entities)";
      }
    }
    if (ids.empty() && ex && !ex->blocks.empty()) {
      out += "\n  no blocks defined: export writes one per meshed entity:";
      for (const auto& b : ex->blocks) out += fmt::format("\n  block {}: {} {} elements", b.id, b.num_elems(), b.elem_type);
    }
  } else {
    const auto& defs = k == "nodeset" ? s.fe.node_sets : s.fe.side_sets;
    for (int id : ids) {
      const io::SetDef& d = defs.at(id);
      out += fmt::format("\n  {} {}{}: {}", kind, id, d.name.empty() ? "" : " '" + d.name + "'",
                         members_text(d.entities, 0, d.faces.size(), d.nodes.size(), d.edges.size()));
      if (!ex) continue;
      if (k == "nodeset") {
        for (const auto& ns : ex->node_sets)
          if (ns.id == id) out += fmt::format(", {} nodes", ns.nodes.size());
      } else {
        for (const auto& ss : ex->side_sets)
          if (ss.id == id) out += fmt::format(", {} sides", ss.elems.size());
      }
    }
  }
  std::string head = ids.size() == 1 ? fmt::format("1 {}", kind) : fmt::format("{} {}s", ids.size(), kind);
  if (ids.empty()) head = fmt::format("no {}s", kind);
  if (!ex && !ids.empty()) out += fmt::format("\n  (not counted: an export now would fail: {})", why);
  log::info("list", "{}{}", head, out);
}

/// `list totals`: the model's entity counts and the mesh's: nodes in use, hexes, tets, quads, triangles, curve
/// edges, and the blocks and sets defined.
void list_totals(Session& s, Args& a) {
  a.finish();
  std::vector<char> used(s.mesh.num_nodes(), 0);
  auto use = [&](NodeId n) { used[n.idx()] = 1; };
  std::size_t hexes = 0, tets = 0, quads = 0, tris = 0, edges = 0;
  for (const auto& [v, n] : s.mesh.vertex_node) use(n);
  for (const auto& [c, ns] : s.mesh.curve_nodes) {
    for (NodeId n : ns) use(n);
    if (ns.size() > 1) edges += ns.size() - 1;
  }
  // the elements of every entity of one kind: counted, and their nodes marked
  auto add = [&](const auto& by_entity, std::size_t& count) {
    for (const auto& [id, elems] : by_entity) {
      count += elems.size();
      for (const auto& e : elems)
        for (NodeId n : e) use(n);
    }
  };
  add(s.mesh.surface_quads, quads);
  add(s.mesh.surface_tris, tris);
  add(s.mesh.volume_hexes, hexes);
  add(s.mesh.volume_tets, tets);
  const auto nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  log::info("list",
            "totals: bodies {}, volumes {}, surfaces {}, curves {}, vertices {}\n"
            "  mesh: nodes {}, hexes {}, tets {}, surface quads {}, surface triangles {}, curve edges {}\n"
            "  blocks {}, nodesets {}, sidesets {}",
            s.model.count(EntityType::Body), s.model.count(EntityType::Volume), s.model.count(EntityType::Surface),
            s.model.count(EntityType::Curve), s.model.count(EntityType::Vertex), nodes, hexes, tets, quads, tris,
            edges, s.fe.blocks.size(), s.fe.node_sets.size(), s.fe.side_sets.size());
}

}  // namespace

void register_fe_commands(std::vector<CommandDef>& t) {
  t.push_back({{"block"},
               "block <id> [add|remove] {volume|surface|curve|vertex|node} <ids> | block <ids> name '<n>' | "
               "block <ids> element type <t>",
               "Element blocks. Volumes: HEX8 (default), HEX20, HEX27; surfaces: QUAD4 (default), QUAD8, QUAD9, "
               "SHELL4, SHELL8, SHELL9; curves: BAR2 (default), BAR3, BEAM2, BEAM3, TRUSS2, TRUSS3; vertices and "
               "nodes: SPHERE (one point element per node, sharing the node with the other blocks; `block 5 vertex "
               "3`, `block 6 node 12 to 15`, `block 6 node in vertex 2`). Higher-order nodes "
               "are made once per mesh edge and face, on the geometry. An element type given before the block holds "
               "entities applies to them when they are added. Without blocks, export writes one block per meshed "
               "volume (per meshed surface when none is, or with dimension 2). With `set duplicate block elements "
               "off` (the default) an entity put in a second block leaves the first.",
               [](Session& s, Args& a, const EntityList*) {
                 set_command(s, a, s.fe.blocks, "block",
                             {EntityType::Volume, EntityType::Surface, EntityType::Curve, EntityType::Vertex}, true);
               }});
  t.push_back({{"nodeset"},
               "nodeset <id> [add|remove] {volume|surface|curve|vertex} <ids> | nodeset <id> name '<n>' | "
               "nodeset <id> move <dx> <dy> <dz>",
               "Node sets of the mesh on geometry entities, higher-order nodes included (a node set may hold "
               "entities of several kinds, and groups of any entities); `nodeset <id> move <dx> <dy> <dz>` moves their "
               "nodes.",
               [](Session& s, Args& a, const EntityList*) {
                 if (a.has(1) && a.peek().is_number() && is_prefix(a.peek(1).text, "move") && a.peek(1).text.size() >= 2)
                   return nodeset_move(s, a);
                 set_command(s, a, s.fe.node_sets, "nodeset",
                             {EntityType::Volume, EntityType::Surface, EntityType::Curve, EntityType::Vertex}, false);
               }});
  t.push_back({{"sideset"}, "sideset <id> [add|remove] {surface|curve} <ids> | sideset <id> name '<n>'",
               "Side sets. Surfaces: the hex faces on them, relative to the volume the surface normal points away "
               "from (without hexes: the front side 1 of the shells on them). Curves: the edges of the exported quads or shells on them, of every adjacent element (QUAD "
               "sides 1-4, SHELL sides 3-6; a 2-D model's boundary); edges of hex faces are not side sets in 3-D. "
               "`add group <g>` takes the group's surfaces, curves, faces and edges (nested groups too); a group that "
               "holds a volume, body, vertex, nodes or hexes is an error naming the group and the entity (for a "
               "volume's boundary give 'surface in volume <v>').",
               [](Session& s, Args& a, const EntityList*) {
                 set_command(s, a, s.fe.side_sets, "sideset", {EntityType::Surface, EntityType::Curve}, false);
               }});
  t.push_back({{"set", "duplicate", "block", "elements"}, "set duplicate block elements on|off",
               "Off (the default): an entity put in a block leaves any other block it was in. On: it may be in several "
               "blocks, and its elements are written once per block.",
               [](Session& s, Args& a, const EntityList*) {
                 int v = a.choose({"on", "off"});
                 if (v < 0) a.unexpected("on|off");
                 a.finish();
                 s.fe.duplicate_block_elements = v == 0;
               }});
  t.push_back({{"delete", "block"}, "delete block <ids>", "Remove blocks.", [](Session& s, Args& a, const EntityList*) {
                 for (int b : id_list(a, keys(s.fe.blocks), "block")) s.fe.blocks.erase(b);
                 a.finish();
               }});
  t.push_back({{"delete", "nodeset"}, "delete nodeset <ids>", "Remove node sets.",
               [](Session& s, Args& a, const EntityList*) {
                 for (int b : id_list(a, keys(s.fe.node_sets), "nodeset")) s.fe.node_sets.erase(b);
                 a.finish();
               }});
  t.push_back({{"delete", "sideset"}, "delete sideset <ids>", "Remove side sets.",
               [](Session& s, Args& a, const EntityList*) {
                 for (int b : id_list(a, keys(s.fe.side_sets), "sideset")) s.fe.side_sets.erase(b);
                 a.finish();
               }});
  t.push_back({{"export", "mesh"}, "export mesh '<file>' [dimension 2|3] [block <ids>] [overwrite]",
               "Write an Exodus II file (written to a temporary file, then renamed); a .vtu or .vtk name writes a "
               "VTK file of the hex meshes for ParaView instead. `dimension 2` writes x and y only, for surface and "
               "curve blocks of a mesh in a plane z = constant (quads counter-clockwise in xy).",
               [](Session& s, Args& a, const EntityList*) { export_mesh(s, a, "export mesh"); }});
  t.push_back({{"export", "genesis"}, "export genesis '<file>' [dimension 2|3] [block <ids>] [overwrite]",
               "Same as export mesh.", [](Session& s, Args& a, const EntityList*) { export_mesh(s, a, "export genesis"); }});
  for (const char* kind : {"block", "nodeset", "sideset"})
    t.push_back({{"list", kind}, fmt::format("list {} [<ids>|all]", kind),
                 fmt::format("Describe {}s: name, {}entities, and what an export now would write for each ({}).", kind,
                             std::string_view(kind) == "block" ? "element type, " : "",
                             std::string_view(kind) == "block" ? "elements and their nodes" :
                             std::string_view(kind) == "nodeset" ? "nodes" : "sides"),
                 [kind](Session& s, Args& a, const EntityList*) { list_fe_sets(s, a, kind); }});
  t.push_back({{"list", "totals"}, "list totals",
               "Counts of the model's entities, of the mesh (nodes in use, hexes, tets, surface quads and triangles, "
               "curve edges) and of the blocks and sets.",
               [](Session& s, Args& a, const EntityList*) { list_totals(s, a); }});
}

}  // namespace hexloom::journal::detail

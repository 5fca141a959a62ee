// Mesh editing commands: refine, node and nodeset moves (volmesh/mesh_edit.hpp).
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/volmesh/mesh_edit.hpp"
#include "registry.hpp"
#include "volume_mesh.hpp"

namespace hexloom::journal::detail {

using geom::EntityType;

namespace {

/// `<dx> <dy> <dz>` (missing ones 0) or `[x <dx>] [y <dy>] [z <dz>]`.
Vec3 move_delta(Args& a) {
  Vec3 d{};
  if (a.done()) a.unexpected("<dx> <dy> <dz> or x|y|z <distance>");
  if (a.peek().is_number()) {
    d.x = a.number("dx");
    if (auto y = a.maybe_number()) d.y = *y;
    if (auto z = a.maybe_number()) d.z = *z;
  } else {
    while (!a.done()) {
      const int k = a.choose({"x", "y", "z"});
      if (k < 0) a.unexpected("x, y or z");
      d[k] = a.number("distance");
    }
  }
  a.finish();
  return d;
}

/// Node ids as the journal numbers them (pool id + 1, the Exodus node id): ids, `<a> to <b>`, `all`.
std::vector<NodeId> node_ids(Session& s, Args& a) {
  std::vector<NodeId> out;
  if (a.accept("all")) {
    for (std::size_t i = 0; i < s.mesh.num_nodes(); ++i) out.push_back(NodeId(static_cast<std::uint32_t>(i)));
    return out;
  }
  while (!a.done() && a.peek().is_number()) {
    const int first = a.integer("node id");
    int last = first;
    if (a.accept("to")) last = a.integer("range end");
    for (int i = first; i <= last; ++i) {
      if (i < 1 || static_cast<std::size_t>(i) > s.mesh.num_nodes())
        throw JournalError(fmt::format("{}: node {} does not exist (the mesh has {} nodes)", a.command(), i,
                                       s.mesh.num_nodes()));
      out.push_back(NodeId(static_cast<std::uint32_t>(i - 1)));
    }
  }
  if (out.empty()) a.unexpected("node ids");
  return out;
}

}  // namespace

void nodeset_move(Session& s, Args& a) {
  const int id = a.integer("nodeset id");
  a.expect("move");
  const Vec3 d = move_delta(a);
  auto it = s.fe.node_sets.find(id);
  if (it == s.fe.node_sets.end()) throw JournalError(fmt::format("nodeset {} does not exist", id));
  std::set<NodeId> nodes;
  for (const GeomRef& g : it->second.entities) {
    if (!s.mesh.is_meshed(g)) throw JournalError(fmt::format("nodeset {} move: {} is not meshed", id, fmt::streamed(g)));
    for (NodeId n : s.mesh.nodes_of(g)) nodes.insert(n);
  }
  volmesh::move_nodes(s.mesh, std::vector<NodeId>(nodes.begin(), nodes.end()), d);
  log::info("mesh", "nodeset {}: moved {} nodes by ({}, {}, {})", id, nodes.size(), d.x, d.y, d.z);
}

void register_edit_commands(std::vector<CommandDef>& t) {
  t.push_back({{"refine", "<entities>"}, "refine {volume|body|surface} <ids> [numsplit <n>] [bias 1] [depth <d>] [smooth]",
               "Uniform refinement of hex and quad meshes: every edge split into numsplit+1 (default numsplit 1: each "
               "hex into 8, each quad into 4), new nodes on curves and surfaces on the geometry. The refined surfaces are "
               "those of the volumes and the ones given; a surface or curve shared with a meshed volume or surface that "
               "is not refined is refused (the mesh would not conform), and so are tet and triangle meshes; `depth` and "
               "`smooth` do not change a whole-entity refinement.",
               [](Session& s, Args& a, const EntityList* e) {
                 int numsplit = 1;
                 while (!a.done()) {
                   const int k = a.choose({"numsplit", "bias", "depth", "smooth", "size"});
                   if (k == 0) numsplit = a.integer("numsplit");
                   else if (k == 1) {
                     const double b = a.number("bias");
                     if (b != 1.0)
                       throw JournalError(fmt::format("{}: bias {} is not supported (uniform refinement only)",
                                                      a.command(), b));
                   } else if (k == 2) a.integer("depth");
                   else if (k == 3) continue;
                   else if (k == 4)
                     throw JournalError(fmt::format("{}: refine by size is not supported (use numsplit)", a.command()));
                   else a.unexpected("numsplit, bias, depth or smooth");
                 }
                 std::vector<int> vols, surfs;
                 if (e->type == EntityType::Volume) vols = e->ids;
                 else if (e->type == EntityType::Body) vols = s.model.bodies_volumes(e->ids);
                 else if (e->type == EntityType::Surface) surfs = e->ids;
                 else throw JournalError(fmt::format("{}: refine volumes, bodies or surfaces", a.command()));
                 const volmesh::RefineReport r = volmesh::refine(s.model, s.mesh, vols, surfs, numsplit);
                 for (int v : vols) s.weaves.erase(v);
                 log::info("mesh",
                           "Refined (each edge split in {}): {} hexes -> {}, {} surface quads -> {}, {} curves; min "
                           "scaled Jacobian {:.3f}",
                           r.split, r.hexes_before, r.hexes_after, r.quads_before, r.quads_after, r.curves,
                           r.min_scaled_jacobian);
               }});
  t.push_back({{"node"}, "node <ids> move {<dx> [<dy> [<dz>]] | [x <dx>] [y <dy>] [z <dz>]}",
               "Move mesh nodes (ids as exported: the Exodus node ids) by a vector; refused when an element using them "
               "would be inverted.",
               [](Session& s, Args& a, const EntityList*) {
                 const std::vector<NodeId> nodes = node_ids(s, a);
                 a.expect("move");
                 const Vec3 d = move_delta(a);
                 volmesh::move_nodes(s.mesh, nodes, d);
                 log::info("mesh", "moved {} node{} by ({}, {}, {})", nodes.size(), nodes.size() == 1 ? "" : "s", d.x,
                           d.y, d.z);
               }});
}

}  // namespace hexloom::journal::detail

// Virtual topology commands: `composite create curve|surface <ids>`, `composite delete ...`, `set composite ...`,
// and the automatic pass run before surface meshing (hexloom/geom/composite.hpp, hexloom/surfmesh/composite_auto.hpp).
#include <algorithm>
#include <fmt/format.h>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/composite.hpp"
#include "hexloom/io/fe_model.hpp"
#include "hexloom/surfmesh/composite_auto.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

namespace {
using geom::EntityType;

/// Refuse to composite entities whose mesh would no longer match: meshed members, meshed inner curves, meshed
/// surfaces on the curves.
void require_unmeshed_members(Session& s, EntityType t, const std::vector<int>& ids, const std::string& cmd) {
  for (int id : ids) {
    if (!s.model.exists(t, id)) throw JournalError(fmt::format("{}: {} {} does not exist", cmd, entity_name(t), id));
    if (t == EntityType::Curve) {
      if (s.mesh.is_meshed(GeomRef::curve(id)))
        throw JournalError(fmt::format("{}: curve {} is meshed; 'delete mesh' first", cmd, id));
      for (int f : s.model.curve_surfaces(id))
        if (s.mesh.is_meshed(GeomRef::surface(f)))
          throw JournalError(fmt::format("{}: surface {} of curve {} is meshed; 'delete mesh' first", cmd, f, id));
    } else {
      if (s.mesh.is_meshed(GeomRef::surface(id)))
        throw JournalError(fmt::format("{}: surface {} is meshed; 'delete mesh' first", cmd, id));
      for (int v : s.model.surface_volumes(id))
        if (s.mesh.is_meshed(GeomRef::volume(v)))
          throw JournalError(fmt::format("{}: volume {} of surface {} is meshed; 'delete mesh' first", cmd, v, id));
    }
  }
}

void create(Session& s, Args& a, EntityType t) {
  EntityList e = s.parse_ids(a, t);
  a.finish();
  const std::string cmd = fmt::format("composite create {} {}", entity_name(t), id_list(e.ids));
  require_unmeshed_members(s, t, e.ids, cmd);
  if (t == EntityType::Surface)
    for (int f : e.ids)
      for (int c : s.model.surface_curves(f))
        if (s.mesh.is_meshed(GeomRef::curve(c)) &&
            std::count_if(e.ids.begin(), e.ids.end(), [&](int g) {
              auto cs = s.model.surface_curves(g);
              return std::find(cs.begin(), cs.end(), c) != cs.end();
            }) > 1)
          throw JournalError(fmt::format("{}: curve {} between the surfaces is meshed; 'delete mesh' first", cmd, c));
  const int id = t == EntityType::Curve ? geom::composite_curves(s.model, e.ids) : geom::composite_surfaces(s.model, e.ids);
  log::info("geom", "Created composite {} {} from {}s {}", entity_name(t), id, entity_name(t),
            id_list(geom::composite_members(s.model, t, id)));
}
}  // namespace

std::vector<int> composite_before_meshing(Session& s, const std::vector<int>& surfaces) {
  for (int f : surfaces)
    if (int c = geom::composite_of(s.model, EntityType::Surface, f))
      throw JournalError(fmt::format("mesh: surface {} is part of composite surface {}; mesh surface {}", f, c, c));
  if (!s.composite_auto) return surfaces;
  for (const surfmesh::AutoComposite& r :
       surfmesh::auto_composite(s.model, s.mesh, s.specs, surfaces, s.composite_fraction))
    log::info("mesh", "{}", r.message);
  // the surfaces to mesh: those asked for that no composite hides, then the composites that hide the others. Taken
  // from the model after the whole pass: a composite curve made after a composite surface may have dropped it (its
  // members are then meshed one by one; before, they were left out and the dropped id skipped, silently)
  std::vector<int> out, composites;
  for (int f : surfaces) {
    const int c = geom::composite_of(s.model, EntityType::Surface, f);
    if (c == 0 || c == f) {
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    } else if (std::find(composites.begin(), composites.end(), c) == composites.end()) {
      composites.push_back(c);
    }
  }
  std::sort(composites.begin(), composites.end());
  for (int c : composites)
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  // settings on members are not used (the composite is meshed): say so once per member
  std::set<std::pair<int, int>>& warned = s.composite_warned;
  for (const auto& [c, spec] : s.specs.curves)
    if (int k = geom::composite_of(s.model, EntityType::Curve, c);
        k && geom::is_composite(s.model, EntityType::Curve, k) && warned.insert({1, c}).second)
      log::warn("mesh", "curve {} is in composite curve {}: its interval and size settings are not used (set them on "
                "curve {})", c, k, k);
  for (const auto& [f, spec] : s.specs.surfaces)
    if (int k = geom::composite_of(s.model, EntityType::Surface, f); k && warned.insert({2, f}).second)
      log::warn("mesh", "surface {} is in composite surface {}: its scheme, interval and size settings are not used "
                "(set them on surface {})", f, k, k);
  // composites made earlier in the pass may have been merged into later ones
  std::set<int> keep;
  for (int f : out) keep.insert(s.model.exists(EntityType::Surface, f) && !geom::composite_of(s.model, EntityType::Surface, f)
                                    ? f
                                    : geom::composite_of(s.model, EntityType::Surface, f));
  keep.erase(0);
  return {keep.begin(), keep.end()};
}

void resolve_composite_members(Session& s, io::FeModel& fe) {
  if (geom::composite_ids(s.model, EntityType::Curve).empty() && geom::composite_ids(s.model, EntityType::Surface).empty())
    return;
  auto centroid = [&](const Quad& q) {
    Vec3 c;
    for (NodeId n : q) c += s.mesh.position(n) * 0.25;
    return c;
  };
  // the quads of composite surface c on member m, the nodes of composite curve c on member m
  auto member_quads = [&](int c, int m) {
    std::vector<Quad> out;
    if (auto it = s.mesh.surface_quads.find(c); it != s.mesh.surface_quads.end())
      for (const Quad& q : it->second)
        if (geom::composite_member_at(s.model, EntityType::Surface, c, centroid(q)) == m) out.push_back(q);
    return out;
  };
  auto member_nodes = [&](int c, int m) {
    std::set<NodeId> out;
    if (auto it = s.mesh.curve_nodes.find(c); it != s.mesh.curve_nodes.end())
      for (size_t i = 0; i + 1 < it->second.size(); ++i) {
        const Vec3 mid = (s.mesh.position(it->second[i]) + s.mesh.position(it->second[i + 1])) * 0.5;
        if (geom::composite_member_at(s.model, EntityType::Curve, c, mid) == m) {
          out.insert(it->second[i]);
          out.insert(it->second[i + 1]);
        }
      }
    return out;
  };
  // what set or block, which entity, why
  auto hidden = [&](const std::string& what, const GeomRef& g) -> int {
    const EntityType t = g.dim == 0 ? EntityType::Vertex : g.dim == 1 ? EntityType::Curve : EntityType::Surface;
    if (g.dim < 0 || g.dim > 2) return 0;
    const int c = geom::composite_of(s.model, t, g.id);
    if (c == 0) return 0;
    if (g.dim == 0)
      throw JournalError(fmt::format("{}: vertex {} is hidden by composite {} and is not a mesh node", what, g.id, c));
    if (g.dim == 1 && !geom::is_composite(s.model, EntityType::Curve, c))
      throw JournalError(fmt::format("{}: curve {} is inside composite surface {} and has no mesh", what, g.id, c));
    if (g.dim == 1 && !s.mesh.is_meshed(GeomRef::curve(c)))
      throw JournalError(fmt::format("{}: curve {} is in composite curve {}, which is not meshed", what, g.id, c));
    if (g.dim == 2 && !s.mesh.is_meshed(GeomRef::surface(c)))
      throw JournalError(fmt::format("{}: surface {} is in composite surface {}, which is not meshed", what, g.id, c));
    return c;
  };
  for (auto& [id, b] : fe.blocks) {
    std::vector<GeomRef> keep;
    for (const GeomRef& g : b.entities) {
      const int c = hidden(fmt::format("block {}", id), g);
      if (c == 0) keep.push_back(g);
      else if (g.dim == 2) for (const Quad& q : member_quads(c, g.id)) b.faces.push_back(q);
      else
        throw JournalError(fmt::format("block {}: curve {} is in composite curve {}: put curve {} in the block", id,
                                       g.id, c, c));
    }
    b.entities = keep;
  }
  for (auto* sets : {&fe.node_sets, &fe.side_sets})
    for (auto& [id, st] : *sets) {
      const bool nodes = sets == &fe.node_sets;
      const std::string what = fmt::format("{} {}", nodes ? "nodeset" : "sideset", id);
      std::vector<GeomRef> keep;
      for (const GeomRef& g : st.entities) {
        const int c = hidden(what, g);
        if (c == 0) {
          keep.push_back(g);
        } else if (g.dim == 2) {
          for (const Quad& q : member_quads(c, g.id)) {
            if (!nodes) st.faces.push_back(q);
            else
              for (NodeId n : q)
                if (std::find(st.nodes.begin(), st.nodes.end(), n) == st.nodes.end()) st.nodes.push_back(n);
          }
        } else if (nodes) {
          for (NodeId n : member_nodes(c, g.id))
            if (std::find(st.nodes.begin(), st.nodes.end(), n) == st.nodes.end()) st.nodes.push_back(n);
        } else {  // the composite's edges on the member
          const auto& cn = s.mesh.curve_nodes.at(c);
          for (size_t i = 0; i + 1 < cn.size(); ++i) {
            const Vec3 mid = (s.mesh.position(cn[i]) + s.mesh.position(cn[i + 1])) * 0.5;
            if (geom::composite_member_at(s.model, EntityType::Curve, c, mid) == g.id) st.edges.push_back({cn[i], cn[i + 1]});
          }
        }
      }
      st.entities = keep;
    }
}

void register_composite_commands(std::vector<CommandDef>& t) {
  t.push_back({{"composite", "create", "curve"}, "composite create curve <ids>",
               "Virtual topology: one curve from a chain of curves joined at vertices that only those curves use (and "
               "bounding the same surfaces). The composite gets the next curve id and is meshed as one curve by arc "
               "length (the joining vertices are not nodes); the curves stay addressable for sets.",
               [](Session& s, Args& a, const EntityList*) { create(s, a, EntityType::Curve); }});
  t.push_back({{"composite", "create", "surface"}, "composite create surface <ids>",
               "Virtual topology: one surface from a connected patch of faces of the same volumes (the curves between "
               "them are hidden). It gets the next surface id and is meshed as one face (projected to its mean plane; "
               "a patch that would fold there is refused); the surfaces stay addressable for sets.",
               [](Session& s, Args& a, const EntityList*) { create(s, a, EntityType::Surface); }});
  t.push_back({{"composite", "delete"}, "composite delete {curve|surface} <ids>",
               "Remove composites (unmeshed); their members come back.", [](Session& s, Args& a, const EntityList*) {
                 const int k = a.choose({"curve", "surface"});
                 if (k < 0) a.unexpected("curve or surface");
                 const EntityType t = k == 0 ? EntityType::Curve : EntityType::Surface;
                 EntityList e = s.parse_ids(a, t);
                 a.finish();
                 const std::string cmd = fmt::format("composite delete {} {}", entity_name(t), id_list(e.ids));
                 for (int id : e.ids) {
                   if (!geom::is_composite(s.model, t, id))
                     throw JournalError(fmt::format("{}: {} {} is not a composite", cmd, entity_name(t), id));
                   if (s.mesh.is_meshed(t == EntityType::Curve ? GeomRef::curve(id) : GeomRef::surface(id)))
                     throw JournalError(fmt::format("{}: {} {} is meshed; 'delete mesh' first", cmd, entity_name(t), id));
                 }
                 for (int id : e.ids) geom::delete_composite(s.model, t, id);
               }});
  t.push_back({{"set", "composite"}, "set composite {auto on|off | fraction <f>}",
               "The automatic composite pass before surface meshing (on by default): curves shorter than f (default "
               "0.25) times the local size are composited with a neighbour across a vertex only the two use, and "
               "sliver surfaces narrower than f times their size with a neighbour; one line per composite made.",
               [](Session& s, Args& a, const EntityList*) {
                 const int k = a.choose({"auto", "fraction"});
                 if (k < 0) a.unexpected("auto or fraction");
                 if (k == 0) {
                   const int v = a.choose({"on", "off"});
                   if (v < 0) a.unexpected("on|off");
                   a.finish();
                   s.composite_auto = v == 0;
                   return;
                 }
                 const double f = a.number("fraction");
                 a.finish();
                 if (!(f > 0 && f < 1))
                   throw JournalError(fmt::format("set composite fraction: {} must be between 0 and 1", f));
                 s.composite_fraction = f;
               }});
}

}  // namespace hexloom::journal::detail

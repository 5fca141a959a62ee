#include "hexloom/io/fe_model.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/io/element_types.hpp"
#include "hexloom/mesh/face_key.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "mid_nodes.hpp"

namespace hexloom::io {

namespace {

const char* plural_of(int dim) {
  static const char* names[] = {"vertices", "curves", "surfaces", "volumes"};
  return dim >= 0 && dim <= 3 ? names[dim] : "entities";
}

std::uint64_t edge_key(NodeId a, NodeId b) {
  std::uint64_t lo = std::min(a.v, b.v), hi = std::max(a.v, b.v);
  return (hi << 32) | lo;
}

/// Exodus HEX27 face-node order: -z, +z, -x, +x, -y, +y (hexdesc face indices).
constexpr std::array<int, 6> kHex27Faces{4, 5, 3, 1, 0, 2};
/// Exodus HEX20 edge order: bottom 1-2 2-3 3-4 4-1, vertical 1-5 2-6 3-7 4-8, top 5-6 6-7 7-8 8-5 (0-based here).
constexpr std::array<std::array<int, 2>, 12> kHex20Edges{{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5},
                                                          {2, 6}, {3, 7}, {4, 5}, {5, 6}, {6, 7}, {7, 4}}};
/// Exodus TETRA10 edge order (nodes 5-10): 1-2, 2-3, 3-1, 1-4, 2-4, 3-4 (0-based here).
constexpr std::array<std::array<int, 2>, 6> kTet10Edges{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
/// Exodus TETRA sides 1..4 as local nodes (outward).
constexpr std::array<std::array<int, 3>, 4> kTetSides{{{0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 2, 1}}};

/// A triangle's key for the face lookups: its nodes sorted, then a node id no quad has.
FaceKey tri_key(const Tri& t) {
  return face_key(Quad{t[0], t[1], t[2], NodeId(NodeId::kInvalid)});
}

/// Tets in a volume / triangles on a surface (the simplex meshes of scheme tetmesh and trimesh).
bool has_simplices(const ModelMesh& mesh, const GeomRef& g) {
  return g.dim == 3 ? mesh.volume_tets.count(g.id) != 0 : g.dim == 2 && mesh.surface_tris.count(g.id) != 0;
}

struct ResolvedBlock {
  const BlockDef* def;
  int dim;
  ElementType type;
};

using HexKey = std::array<std::uint32_t, 8>;
HexKey hex_key(const Hex& h) {
  HexKey k;
  for (int i = 0; i < 8; ++i) k[i] = h[i].v;
  std::sort(k.begin(), k.end());
  return k;
}
struct HexKeyHash {
  std::size_t operator()(const HexKey& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};
/// True when b is a as written or cyclically rotated (same orientation); false when reversed or different.
bool same_orientation(const Quad& a, const Quad& b) {
  for (int r = 0; r < 4; ++r) {
    bool eq = true;
    for (int k = 0; k < 4 && eq; ++k) eq = a[k] == b[(k + r) % 4];
    if (eq) return true;
  }
  return false;
}

/// A quad or shell element written, for side sets on curves.
struct FaceElem {
  std::int64_t elem;
  Quad nodes;  ///< as written (after the 2-D orientation)
  bool shell;
};

}  // namespace

ExodusModel assemble_exodus(const ModelMesh& mesh, const geom::Model& model, const FeModel& fe, int dimension,
                            const std::string& title) {
  if (dimension != 2 && dimension != 3)
    throw ExodusError(fmt::format("export: dimension must be 2 or 3, got {}", dimension));
  ExodusModel ex;
  ex.title = title;
  ex.dimension = dimension;

  // ---- the blocks ----
  std::vector<BlockDef> defaults;  // default blocks (kept alive for ResolvedBlock::def)
  std::vector<const BlockDef*> chosen;
  auto has_elements = [](const BlockDef& b) {
    return !b.entities.empty() || !b.hexes.empty() || !b.faces.empty() || !b.nodes.empty();
  };
  for (auto& [id, b] : fe.blocks)
    if (has_elements(b)) chosen.push_back(&b);
  std::set<int> used_empty;  // user blocks without entities whose type or name a default block takes
  if (chosen.empty()) {
    auto add_default = [&](int id, GeomRef g) {
      BlockDef d{id, "", "", {g}, {}, {}, {}};
      if (auto it = fe.blocks.find(id); it != fe.blocks.end()) {
        d.name = it->second.name;
        d.elem_type = it->second.elem_type;
        used_empty.insert(id);
      }
      defaults.push_back(std::move(d));
    };
    std::set<int> vols, surfs;
    if (dimension == 3) {
      for (auto& [v, hexes] : mesh.volume_hexes)
        if (!hexes.empty()) vols.insert(v);
      for (auto& [v, tets] : mesh.volume_tets)
        if (!tets.empty()) vols.insert(v);
    }
    for (int v : vols) add_default(v, GeomRef::volume(v));
    if (defaults.empty()) {
      for (auto& [s, quads] : mesh.surface_quads)
        if (!quads.empty()) surfs.insert(s);
      for (auto& [s, tris] : mesh.surface_tris)
        if (!tris.empty()) surfs.insert(s);
      for (int f : surfs) add_default(f, GeomRef::surface(f));
    }
    for (const BlockDef& d : defaults) chosen.push_back(&d);
  }
  for (auto& [id, b] : fe.blocks)
    if (!has_elements(b) && !used_empty.count(id))
      log::warn("export", "block {} has no entities: it is not written", id);
  if (chosen.empty()) throw ExodusError("nothing is meshed: there are no elements to export");

  std::vector<ResolvedBlock> blocks;
  bool higher_order = false;
  for (const BlockDef* b : chosen) {
    // hexes, faces and nodes given one by one (`block 1 add hex all in volume 1`, `block 3 node 7`) count as
    // volumes, surfaces and vertices
    const int dim = std::max(0, b->held_dim());
    if ((!b->hexes.empty() && dim != 3) || (!b->faces.empty() && dim != 2) || (!b->nodes.empty() && dim != 0))
      throw ExodusError(fmt::format("block {} mixes {} and {}", b->id, plural_of(dim),
                                    !b->hexes.empty() ? "hexes" : !b->faces.empty() ? "faces" : "nodes"));
    for (const GeomRef& g : b->entities) {
      if (g.dim != dim)
        throw ExodusError(fmt::format("block {} mixes {} and {}", b->id, plural_of(dim), plural_of(g.dim)));
      if (!mesh.is_meshed(g)) throw ExodusError(fmt::format("block {}: {} is not meshed", b->id, fmt::streamed(g)));
    }
    if (dim < 0 || dim > 3)
      throw ExodusError(fmt::format("block {}: only volumes, surfaces, curves and vertices can be in blocks", b->id));
    if (dimension == 2 && dim == 3)
      throw ExodusError(fmt::format("export dimension 2: block {} holds volumes; a 2-D file holds surface (QUAD, "
                                    "SHELL) and curve (BAR) blocks (export with dimension 3)",
                                    b->id));
    // one element kind per block: hexes or tets (volumes), quads or triangles (surfaces)
    // (hexes and faces given one by one are never simplices)
    const bool simplex = !b->entities.empty() && has_simplices(mesh, b->entities.front());
    if (simplex && (!b->hexes.empty() || !b->faces.empty()))
      throw ExodusError(fmt::format("block {}: {} has {} and the block also has {} given one by one; put them in "
                                    "different blocks", b->id, fmt::streamed(b->entities.front()),
                                    dim == 3 ? "tets" : "triangles", dim == 3 ? "hexes" : "faces"));
    for (const GeomRef& g : b->entities)
      if (has_simplices(mesh, g) != simplex)
        throw ExodusError(fmt::format("block {}: {} and {} have different element kinds ({} and {}); put them in "
                                      "different blocks",
                                      b->id, fmt::streamed(b->entities.front()), fmt::streamed(g),
                                      dim == 3 ? (simplex ? "tets" : "hexes") : (simplex ? "triangles" : "quads"),
                                      dim == 3 ? (simplex ? "hexes" : "tets") : (simplex ? "quads" : "triangles")));
    ElementType t = simplex ? default_simplex_type(dim) : default_element_type(dim);
    if (!b->elem_type.empty()) {
      auto given = element_type(b->elem_type);
      if (!given || given->dim != dim || (dim >= 2 && is_simplex(*given) != simplex))
        throw ExodusError(fmt::format("block {}: element type {} is not supported for {} meshed with {} (use {})",
                                      b->id, b->elem_type, plural_of(dim),
                                      dim == 3   ? (simplex ? "tets" : "hexes")
                                      : dim == 2 ? (simplex ? "triangles" : "quads")
                                      : dim == 1 ? "edges"
                                                 : "nodes",
                                      element_type_names(dim, simplex)));
      t = *given;
    }
    higher_order = higher_order || t.higher_order();
    blocks.push_back({b, dim, t});
  }

  // node renumbering: global NodeId -> 1-based file index
  std::vector<std::int64_t> file_index(mesh.num_nodes(), 0);
  ex.coords.reserve(mesh.num_nodes());  // most meshes export every node: no regrowth of a million-node vector
  ex.node_map.reserve(mesh.num_nodes());
  auto use = [&](NodeId n) {
    if (file_index[n.idx()] == 0) {
      ex.coords.push_back(mesh.position(n));
      ex.node_map.push_back(static_cast<std::int64_t>(n.v) + 1);
      file_index[n.idx()] = static_cast<std::int64_t>(ex.coords.size());
    }
    return file_index[n.idx()];
  };
  std::optional<detail::MidNodes> mids;
  if (higher_order) mids.emplace(mesh, model, ex);

  // 2-D: each surface's quads counter-clockwise in the xy plane (flipped when the surface's normal is -z)
  std::map<int, bool> flip;
  auto flipped = [&](int s) {
    if (dimension != 2) return false;
    auto [it, fresh] = flip.try_emplace(s, false);
    if (fresh) {
      double area = 0;
      if (auto iq = mesh.surface_quads.find(s); iq != mesh.surface_quads.end())
        for (const Quad& q : iq->second)
          for (int k = 0; k < 4; ++k) {
            const Vec3& a = mesh.position(q[k]);
            const Vec3& b = mesh.position(q[(k + 1) % 4]);
            area += a.x * b.y - b.x * a.y;
          }
      if (auto it3 = mesh.surface_tris.find(s); it3 != mesh.surface_tris.end())
        for (const Tri& tr : it3->second)
          for (int k = 0; k < 3; ++k) {
            const Vec3& a = mesh.position(tr[k]);
            const Vec3& b = mesh.position(tr[(k + 1) % 3]);
            area += a.x * b.y - b.x * a.y;
          }
      it->second = area < 0;
    }
    return it->second;
  };

  // ---- the elements ----
  std::map<int, std::int64_t> volume_first_elem;  // file element number of the first hex of each exported volume
  std::vector<FaceElem> face_elems;
  // every exported hex with its element number (for side sets of faces given one by one, and of surfaces whose
  // volumes' hexes were given one by one); the hexes and faces of the mesh now (to refuse ones no longer there)
  // (kept only when side sets are exported: a million pairs cost more than the connectivity itself)
  const bool keep_exported_hexes = !fe.side_sets.empty();
  std::vector<std::pair<std::int64_t, const Hex*>> exported_hexes;
  std::optional<std::unordered_set<HexKey, HexKeyHash>> hex_keys;
  std::optional<std::unordered_set<FaceKey, FaceKeyHash>> face_keys;
  auto current_hex = [&](const Hex& h) {
    if (!hex_keys) {
      hex_keys.emplace();
      for (auto& [v, hexes] : mesh.volume_hexes)
        for (const Hex& x : hexes) hex_keys->insert(hex_key(x));
    }
    return hex_keys->count(hex_key(h)) != 0;
  };
  auto current_face = [&](const Quad& q) {
    if (!face_keys) {
      face_keys.emplace();
      for (auto& [sf, quads] : mesh.surface_quads)
        for (const Quad& x : quads) face_keys->insert(face_key(x));
    }
    return face_keys->count(face_key(q)) != 0;
  };
  // the nodes of the meshes of every entity now (a node the pool still holds may belong to a mesh since deleted)
  std::optional<std::vector<char>> live_nodes;
  auto current_node = [&](NodeId n) {
    if (!live_nodes) {
      live_nodes.emplace(mesh.num_nodes(), 0);
      auto mark = [&](NodeId m) { (*live_nodes)[m.idx()] = 1; };
      for (const auto& [v, n0] : mesh.vertex_node) mark(n0);
      for (const auto& [c, ns] : mesh.curve_nodes)
        for (NodeId m : ns) mark(m);
      auto mark_all = [&](const auto& by_entity) {
        for (const auto& [id, elems] : by_entity)
          for (const auto& e : elems)
            for (NodeId m : e) mark(m);
      };
      mark_all(mesh.surface_quads);
      mark_all(mesh.surface_tris);
      mark_all(mesh.volume_hexes);
      mark_all(mesh.volume_tets);
    }
    return n.idx() < live_nodes->size() && (*live_nodes)[n.idx()] != 0;
  };
  std::int64_t elem_no = 0;
  for (const ResolvedBlock& rb : blocks) {
    const BlockDef& b = *rb.def;
    const ElementType& t = rb.type;
    ExodusBlock eb;
    eb.id = b.id;
    eb.name = b.name;
    eb.elem_type = t.name;
    eb.nodes_per_elem = t.nodes;
    if (rb.dim == 3 && is_simplex(t)) {
      for (const GeomRef& g : b.entities) {
        volume_first_elem.emplace(g.id, elem_no + 1);
        for (const Tet& tt : mesh.volume_tets.at(g.id)) {
          ++elem_no;
          for (NodeId n : tt) eb.conn.push_back(use(n));
          if (t.mid_edges)
            for (const auto& e : kTet10Edges) eb.conn.push_back(mids->edge(tt[e[0]], tt[e[1]]));
        }
      }
    } else if (rb.dim == 2 && is_simplex(t)) {
      for (const GeomRef& g : b.entities) {
        const bool rev = flipped(g.id);
        for (Tri tr : mesh.surface_tris.at(g.id)) {
          if (rev) std::swap(tr[1], tr[2]);
          ++elem_no;
          for (NodeId n : tr) eb.conn.push_back(use(n));
          if (t.mid_edges)
            for (int e = 0; e < 3; ++e) eb.conn.push_back(mids->edge(tr[e], tr[(e + 1) % 3]));
        }
      }
    } else if (rb.dim == 3) {
      auto write_hex = [&](const Hex& h) {
        ++elem_no;
        for (NodeId n : h) eb.conn.push_back(use(n));
        if (t.mid_edges)
          for (const auto& e : kHex20Edges) eb.conn.push_back(mids->edge(h[e[0]], h[e[1]]));
        if (t.centre) eb.conn.push_back(mids->cell(h));
        if (t.mid_faces)
          for (int f : kHex27Faces) {
            const auto& fn = hexdesc::face_nodes[f];
            eb.conn.push_back(mids->face({h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]}));
          }
        if (keep_exported_hexes) exported_hexes.push_back({elem_no, &h});
      };
      std::unordered_set<HexKey, HexKeyHash> written;
      {
        std::size_t total = b.hexes.size();
        for (const GeomRef& g : b.entities) total += mesh.volume_hexes.at(g.id).size();
        eb.conn.reserve(eb.conn.size() + 8 * total);
        if (keep_exported_hexes) exported_hexes.reserve(exported_hexes.size() + total);
      }
      for (const GeomRef& g : b.entities) {
        volume_first_elem.emplace(g.id, elem_no + 1);
        for (const Hex& h : mesh.volume_hexes.at(g.id)) {
          write_hex(h);
          if (!b.hexes.empty()) written.insert(hex_key(h));
        }
      }
      for (const Hex& h : b.hexes) {
        if (!current_hex(h))
          throw ExodusError(fmt::format("block {}: a hex given one by one (nodes {} {} ...) is no longer in the mesh "
                                        "(its volume was remeshed after it was added)", b.id, h[0].v + 1, h[1].v + 1));
        if (written.insert(hex_key(h)).second) write_hex(h);
      }
    } else if (rb.dim == 2) {
      auto write_quad = [&](Quad q, bool rev) {
        if (rev) std::swap(q[1], q[3]);
        ++elem_no;
        for (NodeId n : q) eb.conn.push_back(use(n));
        if (t.mid_edges)
          for (int e = 0; e < 4; ++e) eb.conn.push_back(mids->edge(q[e], q[(e + 1) % 4]));
        if (t.mid_faces) eb.conn.push_back(mids->face(q));
        face_elems.push_back({elem_no, q, t.family == ElementFamily::Shell});
      };
      std::unordered_set<FaceKey, FaceKeyHash> written;
      for (const GeomRef& g : b.entities) {
        const bool rev = flipped(g.id);
        for (const Quad& q : mesh.surface_quads.at(g.id)) {
          write_quad(q, rev);
          if (!b.faces.empty()) written.insert(face_key(q));
        }
      }
      for (const Quad& q : b.faces) {
        if (!current_face(q))
          throw ExodusError(fmt::format("block {}: a face given one by one (nodes {} {} {} {}) is no longer in the "
                                        "mesh", b.id, q[0].v + 1, q[1].v + 1, q[2].v + 1, q[3].v + 1));
        if (!written.insert(face_key(q)).second) continue;
        bool rev = false;  // 2-D: counter-clockwise in the xy plane, each face on its own
        if (dimension == 2) {
          double area = 0;
          for (int k = 0; k < 4; ++k) {
            const Vec3& p = mesh.position(q[k]);
            const Vec3& r = mesh.position(q[(k + 1) % 4]);
            area += p.x * r.y - r.x * p.y;
          }
          rev = area < 0;
        }
        write_quad(q, rev);
      }
    } else if (rb.dim == 0) {
      // point elements: the vertices' nodes, then the nodes given one by one, each once
      std::unordered_set<std::uint32_t> written;
      auto write_point = [&](NodeId n) {
        if (!written.insert(n.v).second) return;
        ++elem_no;
        eb.conn.push_back(use(n));
      };
      for (const GeomRef& g : b.entities) write_point(mesh.vertex_node.at(g.id));
      for (NodeId n : b.nodes) {
        if (!current_node(n))
          throw ExodusError(fmt::format("block {}: node {} given one by one is no longer in the mesh (the entity it "
                                        "was on was remeshed or its mesh deleted after it was added)",
                                        b.id, n.v + 1));
        write_point(n);
      }
    } else {
      for (const GeomRef& g : b.entities) {
        const std::vector<NodeId>& cn = mesh.curve_nodes.at(g.id);
        for (std::size_t i = 0; i + 1 < cn.size(); ++i) {
          ++elem_no;
          eb.conn.push_back(use(cn[i]));
          eb.conn.push_back(use(cn[i + 1]));
          if (t.mid_edges) eb.conn.push_back(mids->edge(cn[i], cn[i + 1]));
        }
      }
    }
    ex.blocks.push_back(std::move(eb));
  }
  for (std::int64_t i = 1; i <= elem_no; ++i) ex.elem_map.push_back(i);

  // ---- node sets: the nodes of the entities' meshes, with their higher-order nodes ----
  for (auto& [id, s] : fe.node_sets) {
    ExodusNodeSet ns;
    ns.id = id;
    ns.name = s.name;
    std::vector<std::int64_t> nodes;
    auto mid = [&](std::optional<std::int64_t> n) {
      if (n) nodes.push_back(*n);
    };
    for (const GeomRef& g : s.entities) {
      if (!mesh.is_meshed(g)) throw ExodusError(fmt::format("nodeset {}: {} is not meshed", id, fmt::streamed(g)));
      for (NodeId n : mesh.nodes_of(g)) {
        if (file_index[n.idx()] == 0)
          throw ExodusError(fmt::format("nodeset {}: node {} of {} is not in any exported block", id, n.v + 1,
                                        fmt::streamed(g)));
        nodes.push_back(file_index[n.idx()]);
      }
      if (!mids) continue;
      if (g.dim == 1) {
        const auto& cn = mesh.curve_nodes.at(g.id);
        for (std::size_t i = 0; i + 1 < cn.size(); ++i) mid(mids->find_edge(cn[i], cn[i + 1]));
      } else if (g.dim == 2) {
        if (auto iq = mesh.surface_quads.find(g.id); iq != mesh.surface_quads.end())
          for (const Quad& q : iq->second) {
            for (int e = 0; e < 4; ++e) mid(mids->find_edge(q[e], q[(e + 1) % 4]));
            mid(mids->find_face(q));
          }
        if (auto it3 = mesh.surface_tris.find(g.id); it3 != mesh.surface_tris.end())
          for (const Tri& tr : it3->second)
            for (int e = 0; e < 3; ++e) mid(mids->find_edge(tr[e], tr[(e + 1) % 3]));
      } else if (g.dim == 3) {
        if (auto ih = mesh.volume_hexes.find(g.id); ih != mesh.volume_hexes.end())
          for (const Hex& h : ih->second) {
            for (const auto& e : hexdesc::edge_nodes) mid(mids->find_edge(h[e[0]], h[e[1]]));
            for (const auto& f : hexdesc::face_nodes) mid(mids->find_face({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}));
            mid(mids->find_cell(h));
          }
        if (auto it4 = mesh.volume_tets.find(g.id); it4 != mesh.volume_tets.end())
          for (const Tet& tt : it4->second)
            for (const auto& e : kTet10Edges) mid(mids->find_edge(tt[e[0]], tt[e[1]]));
      }
    }
    for (NodeId n : s.nodes) {  // nodes given one by one (`nodeset 1 node in surface 6`, `nodeset 20 group g`)
      if (n.idx() >= file_index.size() || file_index[n.idx()] == 0)
        throw ExodusError(fmt::format("nodeset {}: node {} is not in any exported block", id, n.v + 1));
      nodes.push_back(file_index[n.idx()]);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    ns.nodes = std::move(nodes);
    ex.node_sets.push_back(std::move(ns));
  }

  // ---- side sets ----
  // every written quad/shell edge: (element, side); QUAD sides 1-4 are the edges, SHELL sides 3-6 (the map is built
  // when a side set first asks for an edge: of a curve, or given one by one)
  using Sides = std::vector<std::pair<std::int64_t, std::int64_t>>;
  std::optional<std::unordered_map<std::uint64_t, Sides>> edge_sides;
  auto sides_of_edge = [&](NodeId a, NodeId b) -> const Sides* {
    if (!edge_sides) {
      edge_sides.emplace();
      for (const FaceElem& fe2 : face_elems)
        for (int e = 0; e < 4; ++e)
          (*edge_sides)[edge_key(fe2.nodes[e], fe2.nodes[(e + 1) % 4])].push_back({fe2.elem, e + (fe2.shell ? 3 : 1)});
    }
    auto it = edge_sides->find(edge_key(a, b));
    return it == edge_sides->end() ? nullptr : &it->second;
  };
  // the sides of every exported quad or shell on edge a-b into the side set; `missing()` says why there are none
  auto add_edge_sides = [&](ExodusSideSet& ss, NodeId a, NodeId b, const auto& missing) {
    const Sides* e = sides_of_edge(a, b);
    if (!e) throw ExodusError(missing());
    for (auto [elem, side] : *e) {
      ss.elems.push_back(elem);
      ss.sides.push_back(side);
    }
  };
  auto hex_has_edge = [&](NodeId a, NodeId b) {
    for (auto& [v, first] : volume_first_elem)
      for (const Hex& h : mesh.volume_hexes.count(v) ? mesh.volume_hexes.at(v) : std::vector<Hex>{})
        for (const auto& e : hexdesc::edge_nodes)
          if (edge_key(h[e[0]], h[e[1]]) == edge_key(a, b)) return true;
    return false;
  };
  // side of an exported hex for a face: the hex the face points out of (CUBIT's forward), else the other one
  std::optional<std::unordered_map<FaceKey, std::vector<std::pair<std::size_t, int>>, FaceKeyHash>> hex_sides;
  auto side_of = [&](const Quad& q) -> std::pair<std::int64_t, std::int64_t> {
    if (!hex_sides) {
      hex_sides.emplace();
      for (std::size_t i = 0; i < exported_hexes.size(); ++i)
        for (int f = 0; f < 6; ++f) {
          const auto& fn = hexdesc::face_nodes[f];
          const Hex& h = *exported_hexes[i].second;
          (*hex_sides)[face_key(Quad{h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]})].push_back({i, f});
        }
    }
    auto it = hex_sides->find(face_key(q));
    if (it == hex_sides->end()) return {0, 0};
    std::pair<std::int64_t, std::int64_t> other{0, 0};
    for (auto [i, f] : it->second) {
      const auto& fn = hexdesc::face_nodes[f];
      const auto& [elem, hp] = exported_hexes[i];
      const Hex& h = *hp;
      if (same_orientation(q, {h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]})) return {elem, f + 1};
      if (other.first == 0) other = {elem, f + 1};
    }
    return other;
  };
  for (auto& [id, s] : fe.side_sets) {
    ExodusSideSet ss;
    ss.id = id;
    ss.name = s.name;
    for (const GeomRef& g : s.entities) {
      if (g.dim == 1) {
        auto it = mesh.curve_nodes.find(g.id);
        if (it == mesh.curve_nodes.end()) throw ExodusError(fmt::format("sideset {}: curve {} is not meshed", id, g.id));
        const auto& cn = it->second;
        for (std::size_t i = 0; i + 1 < cn.size(); ++i)
          add_edge_sides(ss, cn[i], cn[i + 1], [&] {
            if (hex_has_edge(cn[i], cn[i + 1]))
              return fmt::format(
                  "sideset {}: curve {} is next to hexes only: edges of hex faces are not side sets in 3-D (put the "
                  "curve in a nodeset, or its surfaces in the side set)",
                  id, g.id);
            return fmt::format("sideset {}: curve {} has no adjacent element in an exported surface block", id, g.id);
          });
        continue;
      }
      if (g.dim != 2) throw ExodusError(fmt::format("sideset {}: only surfaces and curves can be in side sets", id));
      if (dimension == 2)
        throw ExodusError(fmt::format("sideset {}: surface {}: a 2-D file has side sets on curves (the edges of its "
                                      "quads), not on surfaces",
                                      id, g.id));
      if (!mesh.is_meshed(g)) throw ExodusError(fmt::format("sideset {}: surface {} is not meshed", id, g.id));
      // the surface's quads (triangles), looked up among the hex (tet) faces of its volumes
      std::vector<FaceKey> faces;
      if (auto iq = mesh.surface_quads.find(g.id); iq != mesh.surface_quads.end())
        for (const Quad& q : iq->second) faces.push_back(face_key(q));
      if (auto it3 = mesh.surface_tris.find(g.id); it3 != mesh.surface_tris.end())
        for (const Tri& tr : it3->second) faces.push_back(tri_key(tr));
      std::unordered_map<FaceKey, std::size_t, FaceKeyHash> wanted;
      for (std::size_t i = 0; i < faces.size(); ++i) wanted.emplace(faces[i], i);
      std::vector<std::pair<std::int64_t, std::int64_t>> found(faces.size(), {0, 0});
      // CUBIT's default (forward): sides of the elements in the volume the surface normal points away from
      std::vector<int> vols = model.surface_volumes(g.id);
      std::stable_sort(vols.begin(), vols.end(),
                       [&](int a, int b) { return model.surface_sense(g.id, a) > model.surface_sense(g.id, b); });
      if (std::none_of(vols.begin(), vols.end(), [&](int v) { return volume_first_elem.count(v) != 0; })) {
        // the volumes' hexes were put in blocks one by one (`block 1 hex all in volume 1`): the sides by their nodes
        auto iq = mesh.surface_quads.find(g.id);
        if (iq == mesh.surface_quads.end())
          throw ExodusError(fmt::format("sideset {}: surface {} has no adjacent hex in an exported block", id, g.id));
        for (const Quad& q : iq->second) {
          auto [elem, side] = side_of(q);
          if (elem == 0)  // no hex has it: the front (side 1) of a shell on it
            for (const FaceElem& fe2 : face_elems)
              if (fe2.shell && face_key(fe2.nodes) == face_key(q)) {
                elem = fe2.elem;
                side = 1;
                break;
              }
          if (elem == 0)
            throw ExodusError(fmt::format("sideset {}: surface {} has no adjacent hex or shell in an exported block",
                                          id, g.id));
          ss.elems.push_back(elem);
          ss.sides.push_back(side);
        }
        continue;
      }
      for (int v : vols) {
        auto first = volume_first_elem.find(v);
        if (first == volume_first_elem.end()) continue;
        auto mark = [&](std::size_t e, int side, const FaceKey& k) {
          auto w = wanted.find(k);
          if (w != wanted.end() && found[w->second].first == 0)
            found[w->second] = {first->second + static_cast<std::int64_t>(e), side};
        };
        if (auto ih = mesh.volume_hexes.find(v); ih != mesh.volume_hexes.end())
          for (std::size_t e = 0; e < ih->second.size(); ++e)
            for (int f = 0; f < 6; ++f) {
              const auto& fn = hexdesc::face_nodes[f];
              const Hex& h = ih->second[e];
              mark(e, f + 1, face_key(Quad{h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]}));
            }
        if (auto it4 = mesh.volume_tets.find(v); it4 != mesh.volume_tets.end())
          for (std::size_t e = 0; e < it4->second.size(); ++e)
            for (int f = 0; f < 4; ++f) {
              const auto& fn = kTetSides[static_cast<std::size_t>(f)];
              const Tet& tt = it4->second[e];
              mark(e, f + 1, tri_key(Tri{tt[fn[0]], tt[fn[1]], tt[fn[2]]}));
            }
      }
      // faces no hex has: the front (side 1) of a shell on them
      for (const FaceElem& fe2 : face_elems) {
        if (!fe2.shell) continue;
        auto w = wanted.find(face_key(fe2.nodes));
        if (w != wanted.end() && found[w->second].first == 0) found[w->second] = {fe2.elem, 1};
      }
      for (auto [elem, side] : found) {
        if (elem == 0)
          throw ExodusError(fmt::format("sideset {}: surface {} has no adjacent hex, tet or shell in an exported block",
                                        id, g.id));
        ss.elems.push_back(elem);
        ss.sides.push_back(side);
      }
    }
    for (const Quad& q : s.faces) {  // faces given one by one (`sideset 3 face in surface 3`)
      if (dimension == 2)
        throw ExodusError(fmt::format("sideset {}: a 2-D file has side sets on curves, not on faces", id));
      auto [elem, side] = side_of(q);
      if (elem == 0)
        throw ExodusError(fmt::format("sideset {}: the face with nodes {} {} {} {} has no adjacent hex in an exported "
                                      "block", id, q[0].v + 1, q[1].v + 1, q[2].v + 1, q[3].v + 1));
      ss.elems.push_back(elem);
      ss.sides.push_back(side);
    }
    for (const auto& [a, b] : s.edges)  // edges given one by one (a member curve of a composite)
      add_edge_sides(ss, a, b, [&] {
        return fmt::format("sideset {}: the edge with nodes {} {} has no adjacent element in an exported surface block",
                           id, a.v + 1, b.v + 1);
      });
    ex.side_sets.push_back(std::move(ss));
  }

  // ---- 2-D: the mesh must lie in a plane z = constant ----
  if (dimension == 2 && !ex.coords.empty()) {
    BBox box;
    for (const Vec3& p : ex.coords) box.add(p);
    const double tol = 1e-9 * std::max(1.0, box.diagonal());
    if (box.hi.z - box.lo.z > tol)
      throw ExodusError(fmt::format("export dimension 2: the mesh is not in a plane z = constant (z from {:g} to {:g}); "
                                    "a 2-D file keeps x and y only (export with dimension 3)",
                                    box.lo.z, box.hi.z));
  }
  return ex;
}

}  // namespace hexloom::io

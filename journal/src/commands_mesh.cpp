// Meshing commands: sizes, intervals, schemes, mesh, delete mesh, smooth, quality, weave reports.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/primal/picture.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/projector.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/quality/metrics.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "hexloom/volmesh/model_hexes.hpp"
#include "hexloom/volmesh/tri_tet.hpp"
#include "hexloom/weave/diagram.hpp"
#include "entity_lists.hpp"
#include "registry.hpp"
#include "volume_mesh.hpp"

namespace hexloom::journal::detail {

using geom::EntityType;

namespace {

std::vector<int> volumes_of(Session& s, const EntityList& e) {
  if (e.type == EntityType::Body) return s.model.bodies_volumes(e.ids);
  return e.ids;
}

/// Apply a size/interval request to each entity (curves: hard counts; others: soft, inherited).
void size_request(Session& s, const EntityList& e, std::optional<int> intervals, std::optional<double> size,
                  std::optional<double> auto_factor) {
  auto apply = [&](surfmesh::SurfaceSpec& sp) {
    if (intervals) { sp.intervals = intervals; sp.size.reset(); sp.auto_factor.reset(); }
    if (size) { sp.size = size; sp.intervals.reset(); sp.auto_factor.reset(); }
    if (auto_factor) { sp.auto_factor = auto_factor; sp.size.reset(); sp.intervals.reset(); }
  };
  for (int id : e.ids) {
    switch (e.type) {
      case EntityType::Curve: {
        auto& c = s.specs.curves[id];
        if (intervals) { c.intervals = intervals; c.hard = true; c.size.reset(); }
        if (size) { c.size = size; c.intervals.reset(); c.hard = false; }
        if (auto_factor) throw JournalError("curve size auto: set an automatic size on surfaces or volumes");
        break;
      }
      case EntityType::Surface: apply(s.specs.surfaces[id]); break;
      case EntityType::Volume: apply(s.specs.volumes[id]); break;
      case EntityType::Body:
        for (int v : s.model.bodies_volumes({id})) apply(s.specs.volumes[v]);
        break;
      case EntityType::Vertex: throw JournalError("vertex: sizes are set on curves, surfaces or volumes");
    }
  }
}

void check_positive(std::optional<int> n, std::optional<double> sz, const std::string& cmd) {
  if (n && *n < 1) throw JournalError(fmt::format("{}: interval count must be at least 1, got {}", cmd, *n));
  if (sz && !(*sz > 0)) throw JournalError(fmt::format("{}: size must be positive, got {}", cmd, *sz));
}

void size_command(Session& s, Args& a, const EntityList* e) {
  // `<e> size <s>` | `<e> size auto [factor f]`
  if (a.accept("auto")) {
    double f = 5.0;
    if (a.accept("factor")) f = a.number("size factor");
    while (!a.done()) a.choose({"individual", "propagate"}) >= 0 ? void() : a.unexpected();
    if (f < 1 || f > 10) throw JournalError(fmt::format("{}: size factor must be between 1 and 10, got {}", a.command(), f));
    size_request(s, *e, std::nullopt, std::nullopt, f);
    return;
  }
  double sz = a.number("size");
  a.finish();
  check_positive(std::nullopt, sz, a.command());
  size_request(s, *e, std::nullopt, sz, std::nullopt);
}

void interval_command(Session& s, Args& a, const EntityList* e) {
  // `<e> interval <n>` | `<e> interval size <s>` | `<e> interval soft|hard|default`
  if (a.accept("size")) { size_command(s, a, e); return; }
  int k = a.choose({"soft", "hard", "default", "even", "odd"});
  if (k >= 0) {
    a.finish();
    if (e->type == EntityType::Curve && k <= 2)
      for (int c : e->ids) s.specs.curves[c].hard = (k == 1);
    return;
  }
  int n = a.integer("interval count");
  a.finish();
  check_positive(n, std::nullopt, a.command());
  size_request(s, *e, n, std::nullopt, std::nullopt);
}

void scheme_command(Session& s, Args& a, const EntityList* e) {
  if (e->type == EntityType::Curve) {
    int k = a.choose({"bias", "equal", "dualbias"});
    if (k < 0) a.unexpected("bias, dualbias or equal");
    for (int c : e->ids) {
      auto& sp = s.specs.curves[c];
      sp.bias_factor.reset();
      sp.bias_start_vertex.reset();
      sp.dual_bias = false;
    }
    if (k == 1) { a.finish(); return; }
    a.expect("factor");
    double f = a.number("bias factor");
    if (!(f > 0)) throw JournalError(fmt::format("{}: bias factor must be positive", a.command()));
    if (k == 2) {  // dualbias: fine at both ends
      a.finish();
      for (int c : e->ids) {
        s.specs.curves[c].bias_factor = f;
        s.specs.curves[c].dual_bias = true;
      }
      return;
    }
    std::optional<int> start;
    if (a.accept("start")) {
      a.expect("vertex");
      start = a.integer("start vertex");
      if (!s.model.exists(EntityType::Vertex, *start))
        throw JournalError(fmt::format("{}: vertex {} does not exist", a.command(), *start));
    }
    a.finish();
    for (int c : e->ids) {
      if (start) {
        auto cv = s.model.curve_vertices(c);
        if (*start != cv[0] && *start != cv[1])
          throw JournalError(fmt::format("{}: vertex {} is not an end of curve {}", a.command(), *start, c));
      }
      s.specs.curves[c].bias_factor = f;
      s.specs.curves[c].bias_start_vertex = start;
    }
    return;
  }
  if (e->type == EntityType::Surface) {
    std::string w = a.string("scheme");
    if (w.size() >= 4 && is_prefix(w, "trimesh")) {
      // TRI3 by splitting the surface's quad mesh (volmesh::trimesh_surfaces); its options do not change our result
      while (!a.done()) a.next();
      for (int id : e->ids) {
        s.trimesh_surfaces.insert(id);
        s.specs.surfaces[id].scheme = surfmesh::Scheme::Auto;
      }
      return;
    }
    auto sc = surfmesh::parse_scheme(w);
    if (!sc) {
      // accept the prefix forms CUBIT does
      for (const char* name : {"map", "submap", "pave", "auto", "circle", "hole"})
        if (is_prefix(w, name)) sc = surfmesh::parse_scheme(name);
    }
    if (!sc)
      throw JournalError(fmt::format("{}: unknown surface scheme '{}' (map, submap, pave, circle, hole, trimesh, auto)",
                                     a.command(), w));
    while (!a.done()) a.next();  // scheme options (smooth on/off, ...) do not change our result
    for (int id : e->ids) {
      s.specs.surfaces[id].scheme = *sc;
      s.trimesh_surfaces.erase(id);
    }
    return;
  }
  if (e->type == EntityType::Volume || e->type == EntityType::Body) {
    int k = a.choose({"map", "weave", "auto", "sweep", "fill", "submap", "tetmesh", "polyhedron", "tetprimitive",
                      "sphere"});
    if (k < 0) a.unexpected("map, submap, weave, sweep, fill, tetprimitive, sphere, tetmesh or auto");
    std::array<int, 2> st{0, 0};
    volmesh::SchemeOptions opts;
    if (k == 3) {
      // CUBIT: sweep [source [surface] <id>] [target [surface] <id>] [other options]
      while (!a.done()) {
        int which = a.choose({"source", "target"});
        if (which < 0) {
          a.next();  // sweep options (propagate, smooth, ...) do not change the one-to-one sweep
          continue;
        }
        a.accept("surface");
        st[static_cast<std::size_t>(which)] = a.integer(which == 0 ? "source surface id" : "target surface id");
        if (!s.model.exists(geom::EntityType::Surface, st[static_cast<std::size_t>(which)]))
          throw JournalError(fmt::format("{}: surface {} does not exist", a.command(), st[static_cast<std::size_t>(which)]));
      }
    }
    if (k == 9) {
      // CUBIT: sphere [graded_interval <n>] [az_interval <m>] [bias <b>] [fraction <f>]
      while (!a.done()) {
        int o = a.choose({"graded_interval", "az_interval", "bias", "fraction"});
        if (o < 0) a.unexpected("graded_interval, az_interval, bias or fraction");
        if (o == 0 || o == 1) {
          const int n = a.integer(o == 0 ? "graded_interval" : "az_interval");
          if (n < 1) throw JournalError(fmt::format("{}: {} must be at least 1, got {}", a.command(),
                                                    o == 0 ? "graded_interval" : "az_interval", n));
          (o == 0 ? opts.graded_interval : opts.az_interval) = n;
        } else if (o == 2) {
          opts.bias = a.number("bias");
          if (!(opts.bias > 0)) throw JournalError(fmt::format("{}: bias must be positive, got {}", a.command(), opts.bias));
        } else {
          opts.fraction = a.number("fraction");
          if (!(opts.fraction > 0 && opts.fraction < 1))
            throw JournalError(fmt::format("{}: fraction must be between 0 and 1, got {}", a.command(), opts.fraction));
        }
      }
    }
    while (!a.done()) a.next();
    static constexpr VolumeScheme kSchemes[] = {VolumeScheme::Map,     VolumeScheme::Weave,      VolumeScheme::Auto,
                                                VolumeScheme::Sweep,   VolumeScheme::Fill,       VolumeScheme::Submap,
                                                VolumeScheme::Tetmesh, VolumeScheme::Polyhedron, VolumeScheme::Tetprimitive,
                                                VolumeScheme::Sphere};
    const VolumeScheme vs = kSchemes[k];
    for (int v : volumes_of(s, *e)) {
      if (k == 3) s.sweep_surfaces[v] = st;
      else s.sweep_surfaces.erase(v);
      s.scheme_options[v] = opts;
      s.volume_schemes[v] = vs;
    }
    return;
  }
  throw JournalError(fmt::format("{}: schemes are set on curves, surfaces or volumes", a.command()));
}

/// Delete the mesh of entities and of everything that owns them (higher dimension).
void delete_mesh(Session& s, const EntityList& e, bool propagate) {
  std::set<int> vols, surfs, curves;
  for (int id : e.ids) {
    switch (e.type) {
      case EntityType::Body:
        for (int v : s.model.bodies_volumes({id})) vols.insert(v);
        break;
      case EntityType::Volume: vols.insert(id); break;
      case EntityType::Surface:
        surfs.insert(id);
        for (int v : s.model.surface_volumes(id)) vols.insert(v);
        break;
      case EntityType::Curve:
        curves.insert(id);
        for (int f : s.model.curve_surfaces(id)) {
          surfs.insert(f);
          for (int v : s.model.surface_volumes(f)) vols.insert(v);
        }
        break;
      case EntityType::Vertex: throw JournalError("delete mesh vertex: delete the mesh of curves, surfaces or volumes");
    }
  }
  for (int v : vols) {
    s.mesh.delete_mesh(GeomRef::volume(v));
    s.weaves.erase(v);
  }
  if (propagate) {
    for (int v : vols)
      for (int f : s.model.volume_surfaces(v)) {
        bool used = false;
        for (int o : s.model.surface_volumes(f)) used |= s.mesh.is_meshed(GeomRef::volume(o));
        if (!used) surfs.insert(f);
      }
    for (int f : surfs)
      for (int c : s.model.surface_curves(f)) curves.insert(c);
  }
  for (int f : surfs) s.mesh.delete_mesh(GeomRef::surface(f));
  volmesh::delete_unused_curve_meshes(s.model, s.mesh, curves);
}

void quality_command(Session& s, Args& a, const EntityList* e) {
  std::vector<quality::Metric> metrics;
  bool global = false, draw = false, list = false;
  primal::QualityFilter filter;
  while (!a.done()) {
    int k = a.choose({"global", "individual", "draw", "list", "high", "low", "allmetrics", "histogram", "mesh",
                      "detail", "id", "verbose", "errors", "geometry", "monochrome", "add"});
    if (k == 0) { global = true; continue; }
    if (k == 1) { global = false; continue; }
    if (k == 2) { draw = true; continue; }
    if (k == 3) { list = true; continue; }
    if (k == 4) { filter.high = a.number("high"); continue; }
    if (k == 5) { filter.low = a.number("low"); continue; }
    if (k == 6) {
      for (auto& m : quality::all_metrics()) metrics.push_back(m.metric);
      continue;
    }
    if (k >= 7) continue;
    // metric names are one or two words
    std::string one = a.peek().text, two = a.has(1) ? one + " " + a.peek(1).text : std::string();
    if (!two.empty() && quality::parse_metric(two)) { metrics.push_back(*quality::parse_metric(two)); a.next(); a.next(); continue; }
    if (quality::parse_metric(one)) { metrics.push_back(*quality::parse_metric(one)); a.next(); continue; }
    a.unexpected("a metric (scaled jacobian, jacobian, shape, condition number, skew, aspect ratio) or an option");
  }
  if (metrics.empty()) metrics.push_back(quality::Metric::Shape);  // CUBIT's default metric

  // one report for hexes or quads: `values(m, metric)` and `summary(m, metric)` are the primal functions
  auto report = [&](const auto& m, std::size_t count, const char* element, auto values, auto summary,
                    const std::string& prefix) {
    std::vector<quality::Summary> rows;
    for (auto mt : metrics) rows.push_back(summary(m, mt));
    primal::QualityTableOptions opt;
    opt.element = element;
    opt.prefix = prefix;
    if (draw)
      for (std::size_t i = 0; i < metrics.size(); ++i)
        log::info("quality", "{}", primal::format_quality_ranges(rows[i], values(m, metrics[i]), opt));
    log::info("quality", "{}", primal::format_quality_table(rows, opt));
    if (list)
      for (auto mt : metrics) {
        std::vector<std::uint32_t> ids(count);
        for (std::uint32_t i = 0; i < count; ++i) ids[i] = i;
        log::info("quality", "{}", primal::format_quality_list(mt, ids, values(m, mt), filter, opt));
      }
  };
  auto report_hex = [&](const HexMesh& m, const std::string& prefix) {
    report(m, m.num_hexes(), "Hex", [](const HexMesh& h, quality::Metric mt) { return primal::hex_metric_values(h, mt); },
           [](const HexMesh& h, quality::Metric mt) { return primal::hex_quality(h, mt); }, prefix);
  };
  auto report_quad = [&](const QuadMesh& m, const std::string& prefix) {
    report(m, m.num_quads(), "Quad", [](const QuadMesh& q, quality::Metric mt) { return primal::quad_metric_values(q, mt); },
           [](const QuadMesh& q, quality::Metric mt) { return primal::quad_quality(q, mt); }, prefix);
  };

  if (e->type == EntityType::Volume || e->type == EntityType::Body) {
    std::vector<int> vols = volumes_of(s, *e);
    HexMesh all;
    std::vector<NodeId> l2g;
    bool any = false;
    for (int v : vols) {
      if (!s.mesh.is_meshed(GeomRef::volume(v))) throw JournalError(fmt::format("quality: volume {} is not meshed", v));
      HexMesh m = volmesh::volume_hex_mesh(s.mesh, v, l2g);
      if (!global) report_hex(m, fmt::format("Volume {} ", v));
      else {
        std::size_t base = all.num_nodes();
        for (NodeId n : id_range<NodeId>(m.num_nodes())) all.add_node(m.position(n));
        for (const Hex& h : m.hexes()) {
          Hex g;
          for (int k = 0; k < 8; ++k) g[k] = NodeId(h[k].idx() + base);
          all.add_hex(g);
        }
      }
      any = true;
    }
    if (global && any) report_hex(all, "");
    return;
  }
  if (e->type == EntityType::Surface) {
    for (int f : e->ids) {
      if (!s.mesh.is_meshed(GeomRef::surface(f))) throw JournalError(fmt::format("quality: surface {} is not meshed", f));
      std::vector<NodeId> l2g;
      QuadMesh qm = s.mesh.extract_quads({{f, false}}, l2g);
      report_quad(qm, fmt::format("Surface {} ", f));
    }
    return;
  }
  throw JournalError("quality: give volumes, bodies or surfaces");
}

void smooth_volumes(Session& s, const std::vector<int>& vols) {
  for (int v : vols) {
    if (!s.mesh.is_meshed(GeomRef::volume(v))) throw JournalError(fmt::format("smooth: volume {} is not meshed", v));
    std::string scheme = "condition number";
    if (auto it = s.smooth_schemes.find(v); it != s.smooth_schemes.end()) scheme = it->second;
    std::vector<NodeId> l2g;
    HexMesh m = volmesh::volume_hex_mesh(s.mesh, v, l2g);
    bool slide = scheme.find(" free") != std::string::npos;
    std::string base = scheme.substr(0, scheme.find(" free"));
    primal::BoundaryOptions bo;
    if (slide) {
      bo.mode = primal::BoundaryMode::Slide;
      bo.projector = primal::geom_projector(s.model, m);
    }
    primal::SmoothResult r;
    if (base == "laplacian") {
      primal::LaplacianOptions o;
      o.boundary = bo;
      r = primal::smooth_laplacian(m, o);
    } else if (base == "untangle") {
      primal::UntangleOptions o;
      o.boundary = bo;
      r = primal::untangle(m, o);
    } else {
      primal::SmoothOptions o;
      o.boundary = bo;
      o.energy = base == "mean ratio" ? primal::ShapeEnergy::MeanRatio : primal::ShapeEnergy::ConditionNumber;
      r = primal::smooth_shape(m, o);
    }
    volmesh::store_positions(s.mesh, m, l2g);
    log::info("smooth", "Volume {} smoothed ({}): scaled Jacobian min {:.3f} -> {:.3f}, {} inverted -> {}, {:.2f} s", v,
              scheme, r.min_sj_before, r.min_sj_after, r.inverted_before, r.inverted_after, r.seconds);
  }
}


/// `locate {node|vertex} <ids>`: where the entities are. CUBIT's locate marks them in the graphics window and says
/// where they are; headless, hexloom prints the position and the owner (a node's geometry entity, a vertex's
/// volumes), one line each.
void locate_command(Session& s, Args& a) {
  const int k = a.choose({"node", "vertex"});
  if (k < 0) a.unexpected("node or vertex");
  const std::vector<int> ids = parse_kind_ids(s, a, k == 0 ? Kind::Node : Kind::Vertex);
  a.finish();
  std::string out;
  for (int id : ids) {
    if (k == 0) {
      const NodeId n(static_cast<std::uint32_t>(id - 1));
      const Vec3 p = s.mesh.position(n);
      out += fmt::format("\n  node {} at {:.9g} {:.9g} {:.9g} on {}", id, p.x, p.y, p.z,
                         fmt::streamed(s.mesh.node_owner(n)));
    } else {
      const Vec3 p = s.model.vertex_position(id);
      std::set<int> owners;
      for (int c : s.model.vertex_curves(id))
        for (int f : s.model.curve_surfaces(c))
          for (int v : s.model.surface_volumes(f)) owners.insert(v);
      std::string vols;
      for (int v : owners) vols += fmt::format(" {}", v);
      out += fmt::format("\n  vertex {} at {:.9g} {:.9g} {:.9g}, volume{}{}", id, p.x, p.y, p.z,
                         owners.size() == 1 ? "" : "s", vols.empty() ? " none" : vols);
    }
  }
  const bool one = ids.size() == 1;
  log::info("locate", "{} {}{}", ids.size(), k == 0 ? (one ? "node" : "nodes") : (one ? "vertex" : "vertices"), out);
}

}  // namespace

void register_mesh_commands(std::vector<CommandDef>& t) {
  register_edit_commands(t);
  t.push_back({{"locate"}, "locate {node|vertex} <ids>",
               "Print where nodes or vertices are: each one's coordinates and its owner (the geometry entity whose mesh "
               "holds a node; a vertex's volumes). Lists take every entity-list form (`locate node in vertex 3`, "
               "`locate node with x_coord > 1`). CUBIT's locate also marks them in the graphics window; hexloom has "
               "none.",
               [](Session& s, Args& a, const EntityList*) { locate_command(s, a); }});
  t.push_back({{"<entities>", "redistribute"}, "volume <ids> redistribute nodes on|off",
               "Refused with an error: CUBIT's sweep option is not described in the reference notes hexloom follows, "
               "so what `on` and `off` change in the sweep's node placement is not known, and accepting it would "
               "silently mesh differently from CUBIT. Remove the line to mesh with hexloom's sweep (docs/sweep.md).",
               [](Session&, Args&, const EntityList* e) {
                 throw JournalError(fmt::format(
                     "{} {}redistribute nodes: not supported: what CUBIT's sweep does with nodes on or off is not in "
                     "hexloom's reference notes, so it cannot be reproduced; remove the line to sweep with hexloom's "
                     "node placement (docs/sweep.md)",
                     entity_name(e->type), [&] {
                       std::string ids;
                       for (int i : e->ids) ids += fmt::format("{} ", i);
                       return ids;
                     }()));
               }});
  t.push_back({{"<entities>", "size"}, "{curve|surface|volume|body} <ids> size {<s> | auto [factor <f>]}",
               "Target element size (soft on surfaces and volumes: their curves inherit it).", size_command});
  t.push_back({{"<entities>", "interval"},
               "{curve|surface|volume|body} <ids> interval {<n> | size <s> | soft | hard | default}",
               "Interval count: hard on curves, soft (inherited) on surfaces and volumes.", interval_command});
  t.push_back({{"<entities>", "scheme"},
               "{curve <ids> scheme bias factor <f> [start vertex <v>] | dualbias factor <f> | equal} | {surface <ids> scheme "
               "map|submap|pave|circle|hole|trimesh|auto} | {volume <ids> scheme map|submap|weave|auto|fill|tetprimitive|tetmesh|"
               "sphere [graded_interval <n>] [az_interval <m>] [bias <b>] [fraction <f>]|sweep [source [surface] <s>] "
               "[target [surface] <t>]}",
               "Meshing schemes. Surface circle = an O-grid (mapped centre patch and rings of quads) for a face "
               "bounded by a single loop, with an even interval count; surface hole = a polar mapped mesh (spokes by rings) for a "
               "face bounded by an outer loop and one hole, the same interval count on both. Volume auto = sweep for an extrusion or revolution of a non-mapped surface, map for "
               "logical boxes, whisker weaving otherwise (and the fill where the weave stalls); sweep = one-to-one translational "
               "or rotational sweep (source and target found when not given); fill = the guaranteed fill without weaving: "
               "Netgen's tets inside the surface mesh, each diced into four hexes (THex); the volume's surface mesh becomes "
               "its refinement (every quad split into two triangles, each diced into three quads), so it is refused next "
               "to a meshed volume that shares a surface (docs/fill.md). Surface trimesh = TRI3: the surface's quad mesh "
               "with every quad split along its shorter diagonal. Volume tetprimitive = CUBIT's primitive for a volume "
               "bounded by four three-sided surfaces (a tet, a sphere octant): every surface meshed as three quads "
               "(the triangle primitive) and the volume as four hexes, n x n x n each with 2n intervals on every "
               "curve; sphere = a whole or hollow sphere: cubed-sphere surfaces of m x m quads per cube face "
               "(az_interval), a core cube of m^3 hexes with its corners at `fraction` of the radius (default 0.5) and "
               "n radial layers (graded_interval), each `bias` times as thick as the one inside it; tetmesh = TET4 "
               "inside the volume's triangulated surface mesh (Netgen), its unmeshed surfaces triangulated as by "
               "trimesh, quad-meshed neighbours' surfaces split the same way so that the tets share their nodes; "
               "polyhedron is refused with an error.",
               scheme_command});
  t.push_back({{"<entities>", "vertex"}, "surface <ids> vertex <ids> type {end|side|corner|reversal}",
               "Override the vertex types corner picking uses when mapping a surface.",
               [](Session& s, Args& a, const EntityList* e) {
                 if (e->type != EntityType::Surface) throw JournalError(fmt::format("{}: vertex types are set on surfaces", a.command()));
                 EntityList verts = s.parse_ids(a, EntityType::Vertex);
                 a.expect("type");
                 int k = a.choose({"end", "side", "corner", "reversal", "triangle", "nonend"});
                 if (k < 0 || k > 3) a.unexpected("end, side, corner or reversal");
                 a.finish();
                 auto vt = static_cast<surfmesh::VertexType>(k);
                 for (int f : e->ids) {
                   auto on = s.model.surface_vertices(f);
                   for (int v : verts.ids) {
                     if (std::find(on.begin(), on.end(), v) == on.end())
                       throw JournalError(fmt::format("{}: vertex {} is not on surface {}", a.command(), v, f));
                     s.specs.surfaces[f].vertex_types[v] = vt;
                   }
                 }
               }});
  t.push_back({{"<entities>", "smooth"}, "{volume|body} <ids> smooth scheme {condition number|mean ratio|laplacian|untangle} [free|fixed]",
               "Set the volume smoothing scheme (boundary fixed by default, free = sliding on the geometry).",
               [](Session& s, Args& a, const EntityList* e) {
                 a.expect("scheme");
                 int k = a.choose({"condition", "mean", "laplacian", "untangle", "winslow", "equipotential"});
                 std::string sc;
                 if (k == 0) { a.accept("number"); sc = "condition number"; }
                 else if (k == 1) { a.accept("ratio"); sc = "mean ratio"; }
                 else if (k == 2) sc = "laplacian";
                 else if (k == 3) sc = "untangle";
                 else if (k == 4 || k == 5) sc = "mean ratio";
                 else a.unexpected("condition number, mean ratio, laplacian or untangle");
                 bool free = false;
                 while (!a.done()) {
                   int w = a.choose({"free", "fixed", "beta", "cpu"});
                   if (w == 0) free = true;
                   else if (w == 1) free = false;
                   else if (w >= 2) a.number("option value");
                   else a.unexpected("free or fixed");
                 }
                 if (e->type != EntityType::Volume && e->type != EntityType::Body)
                   throw JournalError(fmt::format("{}: smoothing schemes are set on volumes", a.command()));
                 for (int v : volumes_of(s, *e)) s.smooth_schemes[v] = free ? sc + " free" : sc;
               }});
  t.push_back({{"mesh", "<entities>"}, "mesh {curve|surface|volume|body} <ids>",
               "Mesh entities and the lower-dimensional entities they need (interval matching first).",
               [](Session& s, Args& a, const EntityList* e) {
                 a.finish();
                 switch (e->type) {
                   case EntityType::Curve:
                     for (int c : e->ids) {
                       auto tg = surfmesh::curve_target(s.model, s.mesh, s.specs, c);
                       int n = std::max(1, static_cast<int>(std::lround(tg.target)));
                       auto it = s.specs.curves.find(c);
                       surfmesh::mesh_curve(s.model, s.mesh, c, n, it == s.specs.curves.end() ? surfmesh::CurveSpec{} : it->second);
                       log::info("mesh", "curve {}: {} intervals", c, n);
                     }
                     break;
                   case EntityType::Surface: {
                     std::vector<int> quads, tris;
                     for (int f : e->ids) (s.trimesh_surfaces.count(f) ? tris : quads).push_back(f);
                     quads = composite_before_meshing(s, quads);
                     surfmesh::mesh_surfaces(s.model, s.mesh, s.specs, quads);  // logs one line per surface
                     for (const volmesh::TrimeshReport& r : volmesh::trimesh_surfaces(s.model, s.mesh, s.specs, tris))
                       log::info("mesh", "surface {}: trimesh, {} triangles ({} quads split)", r.surface, r.tris,
                                 r.quads_split);
                     break;
                   }
                   case EntityType::Volume:
                   case EntityType::Body: mesh_volumes(s, volumes_of(s, *e)); break;
                   case EntityType::Vertex: throw JournalError("mesh vertex: vertices are meshed with their curves");
                 }
               }});
  t.push_back({{"delete", "mesh"}, "delete mesh [{volume|surface|curve|body} <ids>] [propagate]",
               "Delete meshes (of everything when no entity is given), and of the entities that own them.",
               [](Session& s, Args& a, const EntityList*) {
                 if (a.done() || (a.accept("propagate") && a.done())) {
                   s.mesh.clear();
                   s.weaves.clear();
                   return;
                 }
                 EntityList e = s.parse_entities(a, {EntityType::Body, EntityType::Volume, EntityType::Surface, EntityType::Curve});
                 bool prop = a.accept("propagate");
                 a.finish();
                 delete_mesh(s, e, prop);
               }});
  t.push_back({{"smooth", "<entities>"}, "smooth {volume|body} <ids>",
               "Smooth volume meshes with their scheme (default condition number, boundary fixed); untangles first.",
               [](Session& s, Args& a, const EntityList* e) {
                 while (!a.done()) a.choose({"global"}) >= 0 ? void() : a.unexpected();
                 if (e->type != EntityType::Volume && e->type != EntityType::Body)
                   throw JournalError("smooth: only volume smoothing is supported");
                 smooth_volumes(s, volumes_of(s, *e));
               }});
  t.push_back({{"quality", "<entities>"},
               "quality {volume|body|surface} <ids> [<metric>...|allmetrics] [global|individual] [draw] [list] [high <v>] [low <v>]",
               "CUBIT-like quality summary (average, std dev, min (id), max (id), negative-Jacobian count). Default metric: shape.",
               quality_command});
  t.push_back({{"pillow", "<entities>"}, "pillow {volume|body} <ids> [depth <d>]",
               "Insert a layer of hexes along the boundary of each volume mesh (Mitchell & Tautges), then smooth.",
               [](Session& s, Args& a, const EntityList* e) {
                 primal::PillowOptions po;
                 if (a.accept("depth")) po.depth = a.number("pillow depth");
                 a.finish();
                 if (!(po.depth > 0 && po.depth < 1)) throw JournalError("pillow: depth must be between 0 and 1");
                 for (int v : volumes_of(s, *e)) {
                   if (!s.mesh.is_meshed(GeomRef::volume(v))) throw JournalError(fmt::format("pillow: volume {} is not meshed", v));
                   std::vector<NodeId> l2g;
                   HexMesh m = volmesh::volume_hex_mesh(s.mesh, v, l2g);
                   std::vector<HexId> all;
                   for (HexId h : id_range<HexId>(m.num_hexes())) all.push_back(h);
                   primal::PillowResult r = primal::pillow(m, all, po);
                   if (r.status.failed()) throw MeshError(fmt::format("pillow volume {}: {}", v, r.status.message));
                   if (auto errs = check_valid(m); !errs.empty())
                     throw MeshError(fmt::format("pillow volume {}: invalid result ({}), mesh unchanged", v, errs.front()));
                   volmesh::store_volume(s.mesh, v, m, l2g);
                   log::info("mesh", "Volume {} pillowed: {} new hexes, {} new nodes; scaled Jacobian min {:.3f}", v,
                             r.new_hexes, r.new_nodes, r.smoothing.min_sj_after);
                 }
               }});
  t.push_back({{"hardcopy"},
               "hardcopy '<file>.png|.svg|.pdf' [png|svg|pdf] [volume <ids>] [cut x|y|z] [explode <f>] [azimuth <deg>] "
               "[elevation <deg>] [size <w> <h>]",
               "Headless picture of the hex meshes: shaded boundary faces with edges, coloured by scaled Jacobian; "
               "`cut` shows a cut-away through the centre, `explode` an exploded view.",
               [](Session& s, Args& a, const EntityList*) {
                 std::string f = s.resolve_path(a.string("file name"));
                 primal::PictureOptions o;
                 std::vector<int> vols;
                 std::optional<int> cut;
                 while (!a.done()) {
                   int k = a.choose({"png", "svg", "pdf", "jpg", "volume", "cut", "explode", "azimuth", "elevation", "size"});
                   if (k >= 0 && k <= 3) continue;  // the format follows the file extension
                   if (k == 4) { a.back(); vols = s.parse_entities(a, {EntityType::Volume}).ids; continue; }
                   if (k == 5) {
                     int ax = a.choose({"x", "y", "z"});
                     if (ax < 0) a.unexpected("x, y or z");
                     cut = ax;
                     continue;
                   }
                   if (k == 6) { o.explode = a.number("explode factor"); continue; }
                   if (k == 7) { o.azimuth_deg = a.number("azimuth"); continue; }
                   if (k == 8) { o.elevation_deg = a.number("elevation"); continue; }
                   if (k == 9) { o.width = a.integer("width"); o.height = a.integer("height"); continue; }
                   a.unexpected();
                 }
                 if (vols.empty())
                   for (auto& [v, h] : s.mesh.volume_hexes)
                     if (!h.empty()) vols.push_back(v);
                 if (vols.empty()) throw JournalError("hardcopy: no volume is meshed");
                 std::vector<NodeId> l2g;
                 HexMesh m = volmesh::volumes_hex_mesh(s.mesh, vols, l2g);
                 if (cut) o.cut = primal::centre_cut(m, *cut);
                 primal::write_picture(m, f, o);
                 log::info("mesh", "Wrote {}", f);
               }});
  t.push_back({{"list", "weave"}, "list weave [volume <ids>]",
               "Statistics of the last weave of each volume (hexes, sheets, chords, seams, knives), and the stall report.",
               [](Session& s, Args& a, const EntityList*) {
                 std::vector<int> vols;
                 if (!a.done()) vols = s.parse_entities(a, {EntityType::Volume}).ids;
                 a.finish();
                 if (s.weaves.empty()) throw JournalError("list weave: no volume has been woven");
                 for (auto& [v, r] : s.weaves) {
                   if (!vols.empty() && std::find(vols.begin(), vols.end(), v) == vols.end()) continue;
                   const auto& st = r->stats;
                   log::info("weave",
                             "Volume {} weave {}:\n  hexes {}\n  sheets {} (merged {}, self-intersecting {})\n  chords {} "
                             "(blind {}, self-intersecting {})\n  seams {} (removed-hex seams {})\n  knives {}\n  moves {} "
                             "(crossings {}, rejected {})\n  time {:.3f} s",
                             v, r->complete ? "complete" : "stalled", st.hexes, st.sheets, st.merged_sheets,
                             st.self_intersecting_sheets, st.chords, st.blind_chords, st.self_intersecting_chords, st.seams,
                             st.removed_hex_seams, st.knives, st.moves, st.crossings, st.rejected_moves, st.seconds);
                   if (!r->complete) log::info("weave", "{}", r->report);
                   if (!r->fill.empty()) log::info("weave", "Volume {} {}", v, r->fill);
                 }
               }});
  t.push_back({{"draw", "sheet"}, "draw sheet [volume <id>] file '<prefix>'",
               "Write the sheet diagrams of a woven volume as SVG files <prefix>_sheet<N>.svg and a text dump <prefix>_stc.txt.",
               [](Session& s, Args& a, const EntityList*) {
                 int v = 0;
                 if (a.accept("volume")) v = a.integer("volume id");
                 a.expect("file");
                 std::string prefix = s.resolve_path(a.string("file prefix"));
                 a.finish();
                 if (s.weaves.empty()) throw JournalError("draw sheet: no volume has been woven");
                 auto it = v ? s.weaves.find(v) : s.weaves.begin();
                 if (it == s.weaves.end()) throw JournalError(fmt::format("draw sheet: volume {} has not been woven", v));
                 auto files = weave::write_sheet_diagrams(it->second->stc(), prefix);
                 std::string dump = weave::dump_stc(it->second->stc());
                 std::string txt = prefix + "_stc.txt";
                 if (FILE* f = std::fopen(txt.c_str(), "w")) {
                   std::fwrite(dump.data(), 1, dump.size(), f);
                   std::fclose(f);
                 } else {
                   throw JournalError(fmt::format("draw sheet: cannot write '{}'", txt));
                 }
                 log::info("weave", "Wrote {} sheet diagram{} and {}", files.size(), files.size() == 1 ? "" : "s", txt);
               }});
}

}  // namespace hexloom::journal::detail

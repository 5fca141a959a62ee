// `mesh volume`: surfaces first (surfmesh), then the volume scheme: map (structured boxes) or weave
// (whisker weaving + untangling and condition-number smoothing, CUBIT's weave workflow).
#include "volume_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/primal/link_repair.hpp"
#include "hexloom/primal/map_volume.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/sweep/sweep.hpp"
#include "hexloom/weave/weave.hpp"
#include "weave_record.hpp"

namespace hexloom::journal::detail {

HexMesh volumes_hex_mesh(const Session& s, const std::vector<int>& volumes, std::vector<NodeId>& l2g) {
  HexMesh m;
  l2g.clear();
  std::unordered_map<std::uint32_t, NodeId> g2l;
  auto local = [&](NodeId g) {
    auto [i, ins] = g2l.try_emplace(g.v, NodeId());
    if (ins) {
      i->second = m.add_node(s.mesh.position(g), s.mesh.node_owner(g));
      l2g.push_back(g);
    }
    return i->second;
  };
  for (int v : volumes) {
    auto it = s.mesh.volume_hexes.find(v);
    if (it == s.mesh.volume_hexes.end()) throw MeshError(fmt::format("volume {} is not meshed", v));
    for (const Hex& h : it->second) {
      Hex l;
      for (int k = 0; k < 8; ++k) l[k] = local(h[k]);
      m.add_hex(l, GeomRef::volume(v));
    }
  }
  return m;
}

HexMesh volume_hex_mesh(const Session& s, int v, std::vector<NodeId>& l2g) { return volumes_hex_mesh(s, {v}, l2g); }

void store_positions(Session& s, const HexMesh& m, const std::vector<NodeId>& l2g) {
  for (NodeId n : id_range<NodeId>(m.num_nodes())) s.mesh.set_position(l2g[n.idx()], m.position(n));
}

void delete_unused_curve_meshes(Session& s, const std::set<int>& curves) {
  for (int c : curves) {
    bool used = false;
    for (int f : s.model.curve_surfaces(c)) used |= s.mesh.is_meshed(GeomRef::surface(f));
    if (!used) s.mesh.delete_mesh(GeomRef::curve(c));
  }
}

void store_volume(Session& s, int v, const HexMesh& m, std::vector<NodeId> l2g) {
  // nodes beyond the known ones are new interior nodes of the volume
  for (std::size_t i = l2g.size(); i < m.num_nodes(); ++i)
    l2g.push_back(s.mesh.add_node(m.position(NodeId(i)), GeomRef::volume(v)));
  store_positions(s, m, l2g);
  std::vector<Hex>& out = s.mesh.volume_hexes[v];
  out.clear();
  out.reserve(m.num_hexes());
  for (const Hex& h : m.hexes()) {
    Hex g;
    for (int k = 0; k < 8; ++k) g[k] = l2g[h[k].idx()];
    out.push_back(g);
  }
}

namespace {

/// The sweep of volume v, with the source/target surfaces its `scheme sweep` command named (if any).
std::optional<sweep::SweepPlan> sweep_plan(const Session& s, int v, std::string* why = nullptr) {
  auto st = s.sweep_surfaces.count(v) ? s.sweep_surfaces.at(v) : std::array<int, 2>{0, 0};
  return sweep::plan_sweep(s.model, v, st[0], st[1], why);
}

/// A stalled weave: the message carries the head of its report and the hints; `crossed` the quads of each surface
/// that one surface loop crosses twice (what the retry below looks at).
struct WeaveStalled : MeshError {
  WeaveStalled(const std::string& what, std::map<int, std::size_t> crossed_quads)
      : MeshError(what), crossed(std::move(crossed_quads)) {}
  std::map<int, std::size_t> crossed;
};

/// Quads of each surface that one surface loop crosses twice.
std::map<int, std::size_t> self_crossed_quads(const QuadMesh& qm) {
  std::vector<std::array<weave::LoopId, 2>> loop_of;
  weave::surface_loops(qm, loop_of);
  std::map<int, std::size_t> crossed;
  for (QuadId q : id_range<QuadId>(qm.num_quads()))
    if (loop_of[q.idx()][0] == loop_of[q.idx()][1] && qm.quad_owner(q).dim == 2) ++crossed[qm.quad_owner(q).id];
  return crossed;
}

/// The scheme the user gave surface f (Auto when none).
surfmesh::Scheme user_scheme(const Session& s, int f) {
  auto it = s.specs.surfaces.find(f);
  return it != s.specs.surfaces.end() ? it->second.scheme : surfmesh::Scheme::Auto;
}

/// The scheme surface f is meshed with (its own, or what auto picks).
surfmesh::Scheme surface_scheme(const Session& s, int f) {
  const surfmesh::Scheme own = user_scheme(s, f);
  return own != surfmesh::Scheme::Auto ? own : surfmesh::auto_scheme(s.model, s.specs, f);
}

/// The structured scheme that gives a paved face simple loops: circle (an O-grid) for one boundary loop, hole (a
/// polar grid) for two; Auto (none) otherwise.
surfmesh::Scheme structured_alternative(const Session& s, int f) {
  if (surface_scheme(s, f) != surfmesh::Scheme::Pave) return surfmesh::Scheme::Auto;
  const std::size_t loops = s.model.surface_loops(f).size();
  return loops == 1 ? surfmesh::Scheme::Circle : loops == 2 ? surfmesh::Scheme::Hole : surfmesh::Scheme::Auto;
}

/// The surfaces whose quads a surface loop crosses twice (the weave's hardest input, docs/weave.md), and for the
/// paved ones bounded by one or two loops the scheme that gives simple loops there. Empty when no loop crosses
/// itself.
std::string self_crossing_hint(const Session& s, const std::map<int, std::size_t>& crossed) {
  if (crossed.empty()) return {};
  std::string list, circle, hole;
  for (auto [surf, n] : crossed) {
    list += fmt::format("{}surface {} ({})", list.empty() ? "" : ", ", surf, n);
    const surfmesh::Scheme alt = structured_alternative(s, surf);
    if (alt == surfmesh::Scheme::Circle) circle += fmt::format(" {}", surf);
    if (alt == surfmesh::Scheme::Hole) hole += fmt::format(" {}", surf);
  }
  std::string out = "\n  quads crossed twice by one surface loop: " + list;
  if (!circle.empty())
    out += fmt::format("\n  'surface{} scheme circle' meshes those disks with simple loops (a square O-grid)", circle);
  if (!hole.empty())
    out += fmt::format("\n  'surface{} scheme hole' meshes those faces with one hole with simple loops (a polar grid)",
                       hole);
  return out;
}

/// The faces of volume v to remesh after a stalled weave, with the scheme to use: surfaces whose quads a loop
/// crosses twice, paved by `scheme auto` (not a scheme the user chose), bounded by one loop (circle) or two
/// (hole). Empty when there is none or when another meshed volume shares a surface of v (its curves cannot
/// change).
std::vector<std::pair<int, surfmesh::Scheme>> structured_retry_surfaces(const Session& s, int v,
                                                                        const std::map<int, std::size_t>& crossed) {
  for (int f : s.model.volume_surfaces(v))
    for (int o : s.model.surface_volumes(f))
      if (o != v && s.mesh.is_meshed(GeomRef::volume(o))) return {};
  std::vector<std::pair<int, surfmesh::Scheme>> out;
  for (auto [f, n] : crossed) {
    const surfmesh::Scheme alt = structured_alternative(s, f);
    if (user_scheme(s, f) == surfmesh::Scheme::Auto && alt != surfmesh::Scheme::Auto) out.push_back({f, alt});
  }
  return out;
}

/// Delete the surface and curve meshes of volume v that no other meshed surface uses.
void delete_volume_surface_meshes(Session& s, int v) {
  for (int f : s.model.volume_surfaces(v)) s.mesh.delete_mesh(GeomRef::surface(f));
  const std::vector<int> curves = s.model.volume_curves(v);
  delete_unused_curve_meshes(s, std::set<int>(curves.begin(), curves.end()));
}

/// The closed surface mesh of volume v, checked: closed, oriented, an even count. @param[out] l2g node map.
QuadMesh checked_volume_quads(const Session& s, int v, std::vector<NodeId>& l2g) {
  l2g.clear();
  QuadMesh qm = surfmesh::volume_boundary_quads(s.model, s.mesh, v, l2g);
  if (auto errs = check_valid(qm, true); !errs.empty())
    throw MeshError(fmt::format("volume {}: its surface mesh is not a closed, consistently oriented quad surface: {}",
                                v, errs.front()));
  if (qm.num_quads() % 2 != 0)
    throw MeshError(fmt::format("volume {}: its surface mesh has an odd number of quads ({}); no all-hex mesh exists",
                                v, qm.num_quads()));
  return qm;
}

/// Undo a structured retry: the faces go back to scheme auto and the volume's surfaces are meshed as before.
void restore_paved(Session& s, int v, const std::vector<std::pair<int, surfmesh::Scheme>>& retry) {
  for (auto [f, sc] : retry) s.specs.surfaces[f].scheme = surfmesh::Scheme::Auto;
  delete_volume_surface_meshes(s, v);
  surfmesh::mesh_volume_surfaces(s.model, s.mesh, s.specs, {v});
}

HexMesh weave_volume(Session& s, int v, const QuadMesh& qm) {
  weave::WeaveOptions wo;
  weave::WeaveResult wr = weave::weave(qm, wo);
  auto rec = std::make_shared<Session::WeaveRecord>();
  rec->stats = wr.stats;
  rec->complete = wr.complete;
  rec->report = wr.report;
  rec->stc = std::move(wr.stc);
  s.weaves[v] = rec;
  log::info("weave", "volume {}: weave {}: {} hexes, {} sheets ({} merged), {} chords ({} blind), {} seams, {} removed-hex "
            "seams, {} knives, {:.3f} s",
            v, wr.complete ? "complete" : "stalled", wr.stats.hexes, wr.stats.sheets, wr.stats.merged_sheets,
            wr.stats.chords, wr.stats.blind_chords, wr.stats.seams, wr.stats.removed_hex_seams, wr.stats.knives,
            wr.stats.seconds);
  if (wr.stats.closure_hexes)
    log::info("weave", "volume {}: constructive closure: {} hexes in {} cavit{} ({} sheets inserted)", v,
              wr.stats.closure_hexes, wr.stats.closed_cavities, wr.stats.closed_cavities == 1 ? "y" : "ies",
              wr.stats.closure_sheets);
  if (!wr.complete) {
    // the error carries the head of the report; `list weave` prints all of it
    std::string head;
    std::size_t pos = 0;
    for (int line = 0; line < 8 && pos < wr.report.size(); ++line) {
      std::size_t e = wr.report.find('\n', pos);
      if (e == std::string::npos) e = wr.report.size();
      head += "\n  " + wr.report.substr(pos, e - pos);
      pos = e + 1;
    }
    // a user with an extrusion wants a mesh: say how to get one
    std::string hint;
    if (auto plan = sweep_plan(s, v))
      hint = fmt::format("\n  volume {} is {} of surface {}: 'volume {} scheme sweep' meshes it", v,
                         plan->rotation ? "a revolution" : "a straight extrusion", plan->source, v);
    std::map<int, std::size_t> crossed = self_crossed_quads(qm);
    hint += self_crossing_hint(s, crossed);
    throw WeaveStalled(fmt::format("volume {}: whisker weaving stalled with {} faces left on the front ('list weave' "
                                   "prints the whole report){}{}{}",
                                   v, wr.front_faces, head, pos < wr.report.size() ? "\n  ..." : "", hint),
                       std::move(crossed));
  }
  HexMesh hm = std::move(wr.hexes);
  // CUBIT's weave workflow: place the interior nodes (untangle + condition-number smoothing, boundary
  // fixed), then pillow where boundary hexes have doublets
  primal::PlacementResult pr = primal::place_interior_nodes(hm, qm.num_nodes());
  if (pr.smoothing.inverted_after > 0)
    log::info("weave", "volume {}: {} hexes still inverted after placement; pillowing the doublets next", v,
              pr.smoothing.inverted_after);
  primal::PillowResult pl = primal::auto_pillow(hm);
  if (pl.new_hexes > 0) log::info("weave", "volume {}: pillowed {} boundary faces (doublets)", v, pl.new_hexes);
  if (pr.smoothing.inverted_after > 0) {
    const primal::InversionCount inv = primal::count_inverted(hm);
    if (inv.inverted == 0)
      log::info("weave", "volume {}: after the pillow every hex is valid (min scaled Jacobian {:.3f})", v, inv.min_sj);
  }
  return hm;
}

/// Layers of a sweep: a count set on a linking curve, else the linking length over the size CUBIT would use.
int sweep_layers(const Session& s, const sweep::SweepPlan& plan) {
  for (int c : plan.linking_curves)
    if (auto it = s.specs.curves.find(c); it != s.specs.curves.end() && it->second.intervals) return *it->second.intervals;
  if (auto it = s.specs.volumes.find(plan.volume); it != s.specs.volumes.end() && it->second.intervals)
    return *it->second.intervals;
  double size = 0;
  if (auto it = s.specs.volumes.find(plan.volume); it != s.specs.volumes.end() && it->second.size) size = *it->second.size;
  else if (auto is = s.specs.surfaces.find(plan.source); is != s.specs.surfaces.end() && is->second.size) size = *is->second.size;
  else if (s.specs.default_size) size = *s.specs.default_size;
  else size = surfmesh::auto_size(s.model);
  return std::max(1, static_cast<int>(std::lround(plan.path_length / size)));
}

/// CUBIT's volume `scheme auto` picks sweep for an extrusion or revolution whose source is not a mapped face (a
/// mapped box stays mapped, with its interval matching over all surfaces). @return that sweep, if any.
std::optional<sweep::SweepPlan> auto_sweep_plan(const Session& s, int v) {
  auto plan = sweep_plan(s, v);
  if (!plan) return plan;
  const bool mapped = surfmesh::auto_scheme(s.model, s.specs, plan->source) == surfmesh::Scheme::Map ||
                      (s.specs.surfaces.count(plan->source) && s.specs.surfaces.at(plan->source).scheme == surfmesh::Scheme::Map);
  if (mapped) return std::nullopt;
  return plan;
}

/// Sweep volume v by `plan`: mesh the source surface, sweep it, and return the hexes over the volume's boundary
/// quads (local ids as volume_boundary_quads gives them).
HexMesh sweep_volume(Session& s, const sweep::SweepPlan& plan, QuadMesh& qm, std::vector<NodeId>& l2g, std::string& used) {
  surfmesh::mesh_surfaces(s.model, s.mesh, s.specs, {plan.source});
  const int layers = sweep_layers(s, plan);
  sweep::SweptVolume sw = sweep::sweep_volume(s.model, s.mesh, plan, layers);
  qm = surfmesh::volume_boundary_quads(s.model, s.mesh, plan.volume, l2g);
  used = fmt::format("sweep {} -> {}, {} layers", plan.source, plan.target, layers);
  return sweep::swept_hex_mesh(sw, qm, l2g);
}

}  // namespace

void mesh_volumes(Session& s, const std::vector<int>& volumes) {
  for (int v : volumes) {
    if (s.mesh.is_meshed(GeomRef::volume(v))) {
      log::info("mesh", "volume {} is already meshed", v);
      continue;
    }
    Timer timer;
    VolumeScheme scheme0 = VolumeScheme::Auto;
    if (auto it = s.volume_schemes.find(v); it != s.volume_schemes.end()) scheme0 = it->second;
    std::optional<sweep::SweepPlan> plan;
    if (scheme0 == VolumeScheme::Auto) plan = auto_sweep_plan(s, v);
    const bool auto_sweep = plan.has_value();
    if (auto_sweep) {
      log::info("mesh", "volume {}: an extrusion or revolution of a non-mapped surface; sweeping", v);
      scheme0 = VolumeScheme::Sweep;
    }
    if (scheme0 == VolumeScheme::Sweep) {
      if (!plan) {
        std::string why;
        plan = sweep_plan(s, v, &why);
        if (!plan) throw MeshError(fmt::format("volume {}: cannot sweep: {}", v, why));
      }
      std::vector<NodeId> l2g;
      QuadMesh qm;
      std::string used;
      HexMesh hm;
      bool swept = true;
      try {
        hm = sweep_volume(s, *plan, qm, l2g, used);
      } catch (const MeshError& e) {
        if (!auto_sweep) throw;
        // e.g. a surface a neighbour meshed differently: mesh the volume the usual way (nothing was written
        // but the source surface's mesh)
        log::info("mesh", "volume {}: not swept ({}); mapping or weaving instead", v, e.what());
        swept = false;
      }
      if (swept) {
        if (auto errs = check_valid(hm, &qm); !errs.empty())
          throw MeshError(fmt::format("volume {}: invalid swept mesh ({}), not kept", v, errs.front()));
        primal::InversionCount inv = primal::count_inverted(hm);
        if (inv.inverted > 0 && !s.keep_invalid_mesh)
          throw MeshError(fmt::format("volume {}: {} swept hexes are inverted (min scaled Jacobian {:.3f}); not kept", v,
                                      inv.inverted, inv.min_sj));
        store_volume(s, v, hm, l2g);
        auto sum = primal::mesh_summary(hm, timer.seconds());
        log::info("mesh", "{} ({})", primal::format_mesh_summary(sum, fmt::format("Volume {}", v)), used);
        continue;
      }
    }
    // logs one line per surface; the surfaces meshed here (not before, by the user) may be remeshed below
    const auto reports = surfmesh::mesh_volume_surfaces(s.model, s.mesh, s.specs, {v});
    std::vector<NodeId> l2g;
    QuadMesh qm = checked_volume_quads(s, v, l2g);
    VolumeScheme scheme = VolumeScheme::Auto;
    if (auto it = s.volume_schemes.find(v); it != s.volume_schemes.end()) scheme = it->second;
    HexMesh hm;
    std::string used;
    if (scheme == VolumeScheme::Map || scheme == VolumeScheme::Auto) {
      try {
        primal::MapResult r = primal::map_volume(qm);
        hm = std::move(r.hexes);
        used = fmt::format("map {}x{}x{}", r.a, r.b, r.c);
      } catch (const MeshError& e) {
        if (scheme == VolumeScheme::Map) throw MeshError(fmt::format("volume {}: {}", v, e.what()));
        log::info("mesh", "volume {}: not a mapped box ({}); weaving", v, e.what());
      }
    }
    if (used.empty()) {
      try {
        hm = weave_volume(s, v, qm);
      } catch (const WeaveStalled& stall) {
        // Paved faces whose loops cross themselves are what the weave stalls on most (docs/weave.md); an O-grid
        // (one loop) or a polar grid (one hole) gives them simple loops. If the user left their scheme to auto and
        // no other meshed volume shares this volume's surfaces, remesh those faces so and weave once more. If that
        // remeshing fails, the paved meshes are restored and the stall is reported.
        auto retry = structured_retry_surfaces(s, v, stall.crossed);
        for (int f : s.model.volume_surfaces(v))
          if (std::none_of(reports.begin(), reports.end(), [&](const auto& r) { return r.surface == f; }))
            retry.clear();  // a surface meshed before this command: keep what the user has
        if (retry.empty()) throw;
        const auto first_record = s.weaves[v];  // `list weave` keeps reporting the stall that is thrown
        std::string ids;
        for (auto [f, sc] : retry) ids += fmt::format(" {} ({})", f, surfmesh::to_string(sc));
        log::info("mesh", "volume {}: the weave stalled on paved faces whose surface loops cross themselves; "
                  "meshing surface{} and weaving again", v, ids);
        delete_volume_surface_meshes(s, v);
        try {
          for (auto [f, sc] : retry) s.specs.surfaces[f].scheme = sc;
          surfmesh::mesh_volume_surfaces(s.model, s.mesh, s.specs, {v});
        } catch (const MeshError& e) {
          log::info("mesh", "volume {}: remeshing failed ({}); the paved meshes are restored", v, e.what());
          restore_paved(s, v, retry);
          s.weaves[v] = first_record;
          throw stall;
        }
        try {
          qm = checked_volume_quads(s, v, l2g);
          hm = weave_volume(s, v, qm);
        } catch (const MeshError& e) {
          // the second weave stalled too: leave the surfaces as the command found them (paved), report the first
          const std::string what(e.what()), second = what.substr(0, what.find('\n'));
          log::info("mesh", "volume {}: the weave with the remeshed faces failed too ({}); the paved meshes are "
                    "restored", v, second);
          restore_paved(s, v, retry);
          s.weaves[v] = first_record;
          throw WeaveStalled(fmt::format("{}\n  tried with{}: {}", stall.what(), ids, second), stall.crossed);
        }
      }
      used = "weave";
    }
    if (auto errs = check_valid(hm, &qm); !errs.empty())
      throw MeshError(fmt::format("volume {}: invalid hex mesh ({}), not kept", v, errs.front()));
    primal::InversionCount inv = primal::count_inverted(hm);
    if (inv.inverted > 0) {
      // CUBIT prints "Negative Jacobian Element Generated"; a solver cannot use such a mesh
      std::string msg = fmt::format("volume {}: {} hex{} inverted (min scaled Jacobian {:.3f}) after untangling ({})", v,
                                    inv.inverted, inv.inverted == 1 ? " is" : "es are", inv.min_sj, used);
      // say when no placement can help: the connectivity itself has no valid embedding
      if (primal::LinkReport links = primal::find_link_defects(hm); !links.empty())
        msg += fmt::format("; the connectivity has no valid embedding: {}", links.to_string());
      if (!s.keep_invalid_mesh)
        throw MeshError(msg + "; the mesh is not kept ('set keep invalid mesh on' keeps it for inspection)");
      log::error("mesh", "ERROR: Negative Jacobian Element Generated: {}; kept because 'keep invalid mesh' is on", msg);
    }
    store_volume(s, v, hm, l2g);
    auto sum = primal::mesh_summary(hm, timer.seconds());
    log::info("mesh", "{} ({})", primal::format_mesh_summary(sum, fmt::format("Volume {}", v)), used);
  }
}

}  // namespace hexloom::journal::detail

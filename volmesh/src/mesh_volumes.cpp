// The strategy of `mesh volume`: surfaces first (surfmesh), then the volume scheme: sweep, map (structured boxes) or
// weave (whisker weaving + untangling and condition-number smoothing, CUBIT's weave workflow), with the retry of a
// stalled weave on structured faces.
#include "hexloom/volmesh/mesh_volumes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <cstring>

#include "hexloom/core/error.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/primal/link_repair.hpp"
#include "hexloom/primal/map_volume.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/sweep/sweep.hpp"
#include "hexloom/volmesh/model_hexes.hpp"
#include "fill_volume.hpp"
#include "named_schemes.hpp"

namespace hexloom::volmesh {

std::string_view to_string(WeaveEnd e) {
  switch (e) {
    case WeaveEnd::NotWoven: return "not woven";
    case WeaveEnd::Complete: return "complete";
    case WeaveEnd::Stalled: return "stalled";
  }
  return "?";
}

namespace {

using surfmesh::Scheme;

/// Fills up to this size are compared with a fill from the surfaces at the size asked for when their minimum is poor
/// (fill_volume); the comparison copies the model mesh, so not in a model mesh of more nodes than the second bound.
constexpr std::size_t kMaxHexesToCompareFills = 200000;
constexpr std::size_t kMaxNodesToCompareFills = 2000000;

/// One volume being meshed: what the call was given, and where its result goes.
struct VolumeRun {
  const geom::Model& model;
  ModelMesh& mesh;
  surfmesh::MeshSpecs& specs;
  const Options& opts;
  const VolumeRequest& rq;
  VolumeResult& out;
  const std::vector<VolumeRequest>* requests = nullptr;  ///< every volume of the call
  Result* result = nullptr;                              ///< the call's reports so far (this one's included)
  /// volumes filled with another one (fill groups) -> their report (scheme, method, hexes, summary, fill figures)
  std::map<int, VolumeReport>* filled_with = nullptr;
  /// The face matching of the hexes the scheme made, when it has one (the weave's placement): the final checks use
  /// it instead of matching the faces again. Reset by whatever replaces or changes those hexes.
  std::shared_ptr<const FaceMatching> faces;

  [[nodiscard]] int v() const { return rq.volume; }
  VolumeReport& report() { return out.report; }
  void say(log::Level level, std::string_view channel, std::string text) {
    Message m{level, std::string(channel), std::move(text)};
    if (opts.on_message) opts.on_message(m);
    out.report.messages.push_back(std::move(m));
  }
  template <class... A>
  void info(std::string_view channel, fmt::format_string<A...> f, A&&... a) {
    say(log::Level::Info, channel, fmt::format(f, std::forward<A>(a)...));
  }
  std::set<int> meshed_here;  ///< surfaces this run meshed
  /// Mesh the volume's surfaces that are not meshed yet (logs one line per surface), timed; with `with`, by those
  /// requests instead of the model's.
  std::vector<surfmesh::SurfaceMeshReport> mesh_surfaces(const surfmesh::MeshSpecs* with = nullptr) {
    Timer t;
    phases::Scope phase("surface meshing");
    auto reports = surfmesh::mesh_volume_surfaces(model, mesh, with ? *with : specs, {v()});
    for (const auto& rep : reports) meshed_here.insert(rep.surface);
    out.report.surface_seconds += t.seconds();
    return reports;
  }
};

/// The sweep of the volume, with the source/target surfaces its request names (if any).
std::optional<sweep::SweepPlan> sweep_plan(const VolumeRun& r, std::string* why = nullptr) {
  return sweep::plan_sweep(r.model, r.v(), r.rq.sweep_source, r.rq.sweep_target, why);
}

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
Scheme user_scheme(const VolumeRun& r, int f) {
  auto it = r.specs.surfaces.find(f);
  return it != r.specs.surfaces.end() ? it->second.scheme : Scheme::Auto;
}

/// The scheme surface f is meshed with (its own, or what auto picks).
Scheme surface_scheme(const VolumeRun& r, int f) {
  const Scheme own = user_scheme(r, f);
  return own != Scheme::Auto ? own : surfmesh::auto_scheme(r.model, r.specs, f);
}

/// The structured scheme that gives a paved face simple loops: circle (an O-grid) for one boundary loop, hole (a
/// polar grid) for two; Auto (none) otherwise.
Scheme structured_alternative(const VolumeRun& r, int f) {
  if (surface_scheme(r, f) != Scheme::Pave) return Scheme::Auto;
  const std::size_t loops = r.model.surface_loops(f).size();
  return loops == 1 ? Scheme::Circle : loops == 2 ? Scheme::Hole : Scheme::Auto;
}

/// The surfaces whose quads a surface loop crosses twice (the weave's hardest input, docs/weave.md), and for the
/// paved ones bounded by one or two loops the scheme that gives simple loops there. Empty when no loop crosses
/// itself.
std::string self_crossing_hint(const VolumeRun& r, const std::map<int, std::size_t>& crossed) {
  if (crossed.empty()) return {};
  std::string list, circle, hole;
  for (auto [surf, n] : crossed) {
    list += fmt::format("{}surface {} ({})", list.empty() ? "" : ", ", surf, n);
    const Scheme alt = structured_alternative(r, surf);
    if (alt == Scheme::Circle) circle += fmt::format(" {}", surf);
    if (alt == Scheme::Hole) hole += fmt::format(" {}", surf);
  }
  std::string out = "\n  quads crossed twice by one surface loop: " + list;
  if (!circle.empty())
    out += fmt::format("\n  'surface{} scheme circle' meshes those disks with simple loops (a square O-grid)", circle);
  if (!hole.empty())
    out += fmt::format("\n  'surface{} scheme hole' meshes those faces with one hole with simple loops (a polar grid)",
                       hole);
  return out;
}

/// The faces of the volume to remesh after a stalled weave, with the scheme to use: surfaces whose quads a loop
/// crosses twice, paved by `scheme auto` (not a scheme the user chose), bounded by one loop (circle) or two
/// (hole). Empty when there is none, when another meshed volume shares a surface of the volume (its curves cannot
/// change) or when a surface was meshed before this call (not in `reports`: keep what the user has).
std::vector<std::pair<int, Scheme>> structured_retry_surfaces(const VolumeRun& r, const std::map<int, std::size_t>& crossed,
                                                              const std::vector<surfmesh::SurfaceMeshReport>& reports) {
  for (int f : r.model.volume_surfaces(r.v())) {
    for (int o : r.model.surface_volumes(f))
      if (o != r.v() && r.mesh.is_meshed(GeomRef::volume(o))) return {};
    if (std::none_of(reports.begin(), reports.end(), [&](const auto& rep) { return rep.surface == f; })) return {};
  }
  std::vector<std::pair<int, Scheme>> out;
  for (auto [f, n] : crossed) {
    const Scheme alt = structured_alternative(r, f);
    if (user_scheme(r, f) == Scheme::Auto && alt != Scheme::Auto) out.push_back({f, alt});
  }
  return out;
}

/// Delete the surface and curve meshes of the volume that no other meshed surface uses.
void delete_volume_surface_meshes(VolumeRun& r) {
  const std::vector<int> curves = r.model.volume_curves(r.v());
  std::set<int> unused(curves.begin(), curves.end());
  for (int f : r.model.volume_surfaces(r.v())) {
    r.mesh.delete_mesh(GeomRef::surface(f));
    for (int c : r.model.surface_seams(f)) unused.insert(c);  // a torus has no other curves
  }
  delete_unused_curve_meshes(r.model, r.mesh, unused);
}

/// The closed surface mesh of the volume, checked: closed, oriented, an even count (unless `allow_odd`).
/// @param[out] l2g node map.
QuadMesh checked_volume_quads(const VolumeRun& r, std::vector<NodeId>& l2g, bool allow_odd = false) {
  const int v = r.v();
  l2g.clear();
  QuadMesh qm = surfmesh::volume_boundary_quads(r.model, r.mesh, v, l2g);
  if (auto errs = check_valid(qm, true); !errs.empty())
    throw MeshError(fmt::format("volume {}: its surface mesh is not a closed, consistently oriented quad surface: {}",
                                v, errs.front()));
  if (qm.num_quads() % 2 != 0 && !allow_odd)
    throw MeshError(fmt::format("volume {}: its surface mesh has an odd number of quads ({}); no all-hex mesh exists",
                                v, qm.num_quads()));
  return qm;
}

/// One weave of the volume's surface.
struct WeaveAttempt {
  weave::WeaveResult result;             ///< its hexes (partial on a stall) and front
  std::shared_ptr<WeaveRecord> record;   ///< what `list weave` shows of it
  std::string stall;                     ///< on a stall: the error a user reads (head of the report, hints)
  std::map<int, std::size_t> crossed;    ///< on a stall: quads per surface that one surface loop crosses twice
  [[nodiscard]] bool complete() const { return result.complete; }
};

/// Weave `qm` once: the record, the log lines, and on a stall the error message with its hints.
WeaveAttempt weave_once(VolumeRun& r, const QuadMesh& qm) {
  const int v = r.v();
  WeaveAttempt a;
  weave::WeaveOptions wo = r.opts.weave;
  wo.build_stc = false;  // built when `draw sheet` asks (WeaveRecord::stc)
  const Budgets& b = r.opts.budgets;
  wo.move_budget_scale *= b.weave;
  if (wo.max_seconds == 0)
    wo.max_seconds = std::max(1.0, b.weave * (20.0 + 2e-3 * static_cast<double>(qm.num_quads())));
  auto scaled = [](std::size_t n, double f) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::min(f * static_cast<double>(n), 1e15)));
  };
  wo.closure_budget = scaled(wo.closure_budget, b.closure);
  wo.closure_cavity_budget = scaled(wo.closure_cavity_budget, b.closure);
  a.result = weave::weave(qm, wo);
  const weave::WeaveResult& wr = a.result;
  a.record = std::make_shared<WeaveRecord>();
  a.record->stats = wr.stats;
  a.record->complete = wr.complete;
  a.record->report = wr.report;
  if (!a.result.stc.loops.empty()) a.record->set_stc(std::move(a.result.stc));  // the closure built it
  else a.record->keep_for_stc(wr.hexes, qm);
  r.out.weave = a.record;
  VolumeReport& rep = r.report();
  rep.weave_seconds += wr.stats.seconds;
  rep.weave_end = wr.complete ? WeaveEnd::Complete : WeaveEnd::Stalled;
  rep.weave_hexes = wr.stats.hexes;
  rep.front_faces = wr.front_faces;
  r.info("weave", "volume {}: weave {}: {} hexes, {} sheets ({} merged), {} chords ({} blind), {} seams, {} removed-hex "
         "seams, {} knives, {:.3f} s",
         v, wr.complete ? "complete" : "stalled", wr.stats.hexes, wr.stats.sheets, wr.stats.merged_sheets,
         wr.stats.chords, wr.stats.blind_chords, wr.stats.seams, wr.stats.removed_hex_seams, wr.stats.knives,
         wr.stats.seconds);
  if (wr.stats.closure_hexes)
    r.info("weave", "volume {}: constructive closure: {} hexes in {} cavit{} ({} sheets inserted)", v,
           wr.stats.closure_hexes, wr.stats.closed_cavities, wr.stats.closed_cavities == 1 ? "y" : "ies",
           wr.stats.closure_sheets);
  if (wr.complete) return a;
  // a budget stopped it: say which, and the setting that changes it
  std::string budget;
  if (!wr.budget_stop.empty()) {
    const bool weave_budget = wr.budget_stop.find("move budget") != std::string::npos ||
                              wr.budget_stop.find("time budget") != std::string::npos ||
                              wr.budget_stop.find("trial moves") != std::string::npos;
    const bool closure_budget = wr.budget_stop.find("closure") != std::string::npos &&
                                wr.budget_stop.find("search") != std::string::npos;
    std::string what = wr.budget_stop.substr(0, wr.budget_stop.size() - 1);
    for (std::size_t p = what.find('\n'); p != std::string::npos; p = what.find('\n', p)) what.replace(p, 1, "; ");
    budget = fmt::format("volume {}: the weave stopped at its budget: {}{}{} (factors of the defaults, 1 each)", v,
                         what,
                         weave_budget ? fmt::format("; 'set budget weave {}' allows 4 times the moves and time",
                                                    4 * b.weave) : std::string(),
                         closure_budget ? fmt::format("; 'set budget closure {}' allows 4 times the closure searches",
                                                      4 * b.closure) : std::string());
    r.info("weave", "{}", budget);
  }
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
  if (auto plan = sweep_plan(r))
    hint = fmt::format("\n  volume {} is {} of surface {}: 'volume {} scheme sweep' meshes it", v,
                       plan->rotation ? "a revolution" : "a straight extrusion", plan->source, v);
  a.crossed = self_crossed_quads(qm);
  hint += self_crossing_hint(r, a.crossed);
  a.stall = fmt::format("volume {}: whisker weaving stalled with {} faces left on the front ('list weave' prints the "
                        "whole report){}{}{}{}",
                        v, wr.front_faces, budget.empty() ? "" : "\n  " + budget.substr(budget.find(": ") + 2), head,
                        pos < wr.report.size() ? "\n  ..." : "", hint);
  return a;
}

/// CUBIT's weave workflow after a complete weave: place the interior nodes (untangle + condition-number smoothing,
/// boundary fixed), then pillow where boundary hexes have doublets.
HexMesh place_woven_hexes(VolumeRun& r, weave::WeaveResult& wr, std::size_t boundary_nodes) {
  const int v = r.v();
  Timer t;
  HexMesh hm = std::move(wr.hexes);
  primal::PlacementOptions po;
  const double f = r.opts.budgets.untangle;
  po.smoothing.untangle.max_seconds = f * (10.0 + 1e-4 * static_cast<double>(hm.num_hexes()));
  po.smoothing.untangle.global_work_budget *= f;
  primal::PlacementResult pr = primal::place_interior_nodes(hm, boundary_nodes, po);
  if (pr.smoothing.budget_hit)
    r.info("weave", "volume {}: untangling stopped at its time budget ({:.1f} s for {} hexes) with {} hexes inverted; "
           "'set budget untangle {}' gives it 4 times as long (factor of the default, 1)", v,
           po.smoothing.untangle.max_seconds, hm.num_hexes(), pr.smoothing.inverted_after, 4 * f);
  if (pr.smoothing.inverted_after > 0)
    r.info("weave", "volume {}: {} hexes still inverted after placement; pillowing the doublets next", v,
           pr.smoothing.inverted_after);
  // the placement's face matching serves the doublet search and, when no pillow changes the hexes, the final checks
  primal::PillowResult pl = primal::auto_pillow(hm, {}, {}, pr.faces.get());
  if (pl.new_hexes > 0) r.info("weave", "volume {}: pillowed {} boundary faces (doublets)", v, pl.new_hexes);
  r.faces = pl.new_hexes == 0 ? pr.faces : nullptr;
  if (pr.smoothing.inverted_after > 0) {
    const primal::InversionCount inv = primal::count_inverted(hm);
    if (inv.inverted == 0)
      r.info("weave", "volume {}: after the pillow every hex is valid (min scaled Jacobian {:.3f})", v, inv.min_sj);
  }
  r.report().placement_seconds += t.seconds();
  return hm;
}

/// A structured retry under way: the faces remeshed and the first weave, whose stall is reported if the retry fails.
struct StructuredRetry {
  std::vector<std::pair<int, Scheme>> faces;
  std::string ids;  ///< " 1 (circle) 2 (circle)"
  WeaveAttempt first;
};

/// Undo a structured retry (the faces go back to scheme auto and the volume's surfaces are meshed as before) and
/// report the first stall: `list weave` keeps showing it.
void restore_paved(VolumeRun& r, const StructuredRetry& retry) {
  for (auto [f, sc] : retry.faces) r.specs.surfaces[f].scheme = Scheme::Auto;
  delete_volume_surface_meshes(r);
  r.mesh_surfaces();
  r.out.weave = retry.first.record;
  r.report().weave_end = WeaveEnd::Stalled;
  r.report().front_faces = retry.first.result.front_faces;
  r.report().remeshed_surfaces.clear();
}

/// The weave with the remeshed faces failed too (`why`, a stall or an error): leave the surfaces as the call found
/// them (paved) and report the first stall, with what was tried.
[[noreturn]] void fail_retry(VolumeRun& r, const StructuredRetry& retry, const std::string& why) {
  const std::string second = why.substr(0, why.find('\n'));
  r.info("mesh", "volume {}: the weave with the remeshed faces failed too ({}); the paved meshes are restored", r.v(),
         second);
  restore_paved(r, retry);
  throw MeshError(fmt::format("{}\n  tried with{}: {}", retry.first.stall, retry.ids, second));
}

/// The meshing requests at twice the size (half the interval counts, bias factors squared): the fill's dicing halves
/// every edge, so surfaces meshed with them end at the size asked for.
surfmesh::MeshSpecs doubled_size_specs(const geom::Model& model, surfmesh::MeshSpecs s) {
  auto half = [](int n) { return std::max(1, (n + 1) / 2); };
  for (auto& [c, cs] : s.curves) {
    if (cs.intervals) cs.intervals = half(*cs.intervals);
    if (cs.size) *cs.size *= 2;
    if (cs.bias_factor) *cs.bias_factor *= *cs.bias_factor;
  }
  for (auto* m : {&s.surfaces, &s.volumes})
    for (auto& [k, ss] : *m) {
      if (ss.intervals) ss.intervals = half(*ss.intervals);
      if (ss.size) *ss.size *= 2;
      if (ss.auto_factor) *ss.auto_factor *= 2;
    }
  s.default_size = 2 * (s.default_size ? *s.default_size : surfmesh::auto_size(model, 5.0));
  s.arc_intervals = (s.arc_intervals + 1) / 2;
  s.volume_tolerance *= 4;  // the dicing's midpoints lie on the geometry: chords of half the length, a quarter the sagitta
  return s;
}

/// Whether the fill of volume v alone may mesh its surfaces again at twice the size (FillPolicy::keep_size): this run
/// meshed every one of them and no other volume uses them or their curves.
bool may_double_size(const VolumeRun& r) {
  if (!r.opts.fill.keep_size) return false;
  const std::vector<int> own = r.model.volume_surfaces(r.v());
  const std::set<int> mine(own.begin(), own.end());
  for (int f : own) {
    if (!r.meshed_here.count(f) || r.model.surface_volumes(f).size() > 1) return false;
  }
  for (int c : r.model.volume_curves(r.v()))
    for (int f : r.model.curve_surfaces(c))
      if (!mine.count(f)) return false;
  return true;
}

/// The volumes to fill together with volume v, v first: the fill refines v's surface and curve meshes, so every volume
/// that shares one of its surfaces and is meshed with hexes (its hexes are replaced) or is to be meshed by this call is
/// filled with it, and so on from those (their diced boundaries conform through SharedDicing). `why` is set when that
/// cannot be done: a neighbour meshed with tets, or a meshed surface of another volume or a free surface on one of the
/// group's curves.
std::vector<int> fill_group(const VolumeRun& r, std::string& why) {
  why.clear();
  auto requested = [&](int u) {
    if (!r.requests) return false;
    return std::any_of(r.requests->begin(), r.requests->end(), [&](const VolumeRequest& q) { return q.volume == u; });
  };
  auto joins = [&](int u) {
    return r.mesh.volume_hexes.count(u) > 0 || (!r.mesh.is_meshed(GeomRef::volume(u)) && requested(u));
  };
  std::vector<int> group{r.v()};
  std::set<int> in{r.v()};
  for (std::size_t i = 0; i < group.size(); ++i)
    for (int f : r.model.volume_surfaces(group[i]))
      for (int o : r.model.surface_volumes(f)) {
        if (in.count(o)) continue;
        if (r.mesh.volume_tets.count(o)) {
          why = fmt::format("surface {} is shared with volume {}, meshed with tets, whose mesh would no longer conform", f, o);
          return {};
        }
        if (!joins(o)) {
          if (r.mesh.is_meshed(GeomRef::volume(o))) {
            why = fmt::format("surface {} is shared with meshed volume {}, whose mesh would no longer conform", f, o);
            return {};
          }
          continue;  // not meshed, not asked for: its shared surface is simply finer when it is meshed
        }
        in.insert(o);
        group.push_back(o);
      }
  std::set<int> own;
  for (int u : group)
    for (int f : r.model.volume_surfaces(u)) own.insert(f);
  for (int u : group)
    for (int c : r.model.volume_curves(u))
      for (int f : r.model.curve_surfaces(c))
        if (!own.count(f) && r.mesh.is_meshed(GeomRef::surface(f))) {
          const std::vector<int> vs = r.model.surface_volumes(f);
          why = vs.empty() ? fmt::format("curve {} is also on meshed free surface {}, whose mesh would no longer conform", c, f)
                           : fmt::format("curve {} is also on meshed surface {} of volume {}, whose mesh would no longer "
                                         "conform (mesh volume {} with volume {})", c, f, vs.front(), vs.front(), r.v());
          return {};
        }
  return group;
}

/// What becomes of a stalled weave.
enum class StallAction {
  Retry,   ///< remesh the faces in StallDecision::faces with structured schemes and weave again
  Report,  ///< the volume fails with the stall's message (StallDecision::blocker says why it was not filled)
  Fill,    ///< the whole volume is filled from its surface (FillPolicy)
};
struct StallDecision {
  StallAction action = StallAction::Report;
  std::vector<std::pair<int, Scheme>> faces;  ///< Retry: the faces to remesh and their scheme
  std::string blocker;                         ///< Report: why the fill could not be used (empty: it is off)
};

// ============================================================================================================
// THE DECISION POINT FOR A STALLED WEAVE. Every weave of a volume that stalls (the first one and a retry's) comes
// here, and only here, and the answer is carried out by weave_volume() below. Today: one structured retry when the
// RetryPolicy allows it and there are faces to remesh, otherwise the stall is reported. The fill of issue 12 plugs
// in here: a StallAction::Fill that fills `stalled.result`'s cavity (its partial hexes and front) and sets
// VolumeReport::fill_hexes, fill_construction and fill_seconds.
// ============================================================================================================
StallDecision decide_stalled_weave(const VolumeRun& r, const WeaveAttempt& stalled, bool retried,
                                   const std::vector<surfmesh::SurfaceMeshReport>& reports) {
  StallDecision d;
  // Paved faces whose loops cross themselves are what the weave stalls on most (docs/weave.md); an O-grid (one
  // loop) or a polar grid (one hole) gives them simple loops. If the user left their scheme to auto and no other
  // meshed volume shares this volume's surfaces, remesh those faces so and weave once more.
  if (!retried && r.opts.retry.structured_faces) d.faces = structured_retry_surfaces(r, stalled.crossed, reports);
  if (!d.faces.empty()) {
    d.action = StallAction::Retry;
    return d;
  }
  // Otherwise the guaranteed fill, unless it would change surface meshes a meshed neighbour uses.
  if (r.opts.fill.after_stall) {
    fill_group(r, d.blocker);
    if (d.blocker.empty()) d.action = StallAction::Fill;
  }
  return d;
}

/// The fill fields of a volume's report, from its fill (`seconds`: the fill's own time).
void set_fill_report(VolumeReport& rep, const VolumeFill& vf, double seconds) {
  rep.fill_hexes = vf.hexes.num_hexes();
  rep.fill_construction = vf.report.construction;
  rep.fill_tets = vf.report.tets;
  rep.fill_surface_quads_before = vf.old_quads;
  rep.fill_surface_quads_after = vf.report.boundary_quads;
  rep.fill_seconds = seconds;
  rep.fill_min_scaled_jacobian = vf.report.min_scaled_jacobian;
  rep.fill_mean_scaled_jacobian = vf.report.mean_scaled_jacobian;
}

/// A fill group member's report (fill_group_members) as its report in the call, keeping the messages it has.
void apply_member_report(VolumeReport& dst, const VolumeReport& src) {
  std::vector<Message> messages = std::move(dst.messages);
  dst = src;
  dst.messages = std::move(messages);
}

/// The other members of a fill group (fill_group; group[0] is the volume being meshed), with their closed surfaces.
struct FillMember {
  int volume = 0;
  QuadMesh qm;
  std::vector<NodeId> l2g;
};

/// Before the group's first fill: the other members' hexes (if any) are dropped, their surfaces meshed, and their
/// closed surfaces taken (before any fill refines a curve they share).
std::vector<FillMember> prepare_fill_group(VolumeRun& r, const std::vector<int>& group) {
  const int v = r.v();
  std::vector<int> replaced, joining;
  for (std::size_t i = 1; i < group.size(); ++i)
    (r.mesh.volume_hexes.count(group[i]) ? replaced : joining).push_back(group[i]);
  r.info("mesh", "volume {}: its fill refines surface meshes that volume{} {} use{}: they are filled with it so that the "
         "meshes conform{}", v, group.size() > 2 ? "s" : "", fmt::join(group.begin() + 1, group.end(), ", "),
         group.size() > 2 ? "" : "s",
         replaced.empty() ? std::string()
                          : fmt::format(" (the hexes of volume{} {} are replaced)", replaced.size() > 1 ? "s" : "",
                                        fmt::join(replaced, ", ")));
  for (int u : replaced) r.mesh.delete_mesh(GeomRef::volume(u));
  for (int u : joining) surfmesh::mesh_volume_surfaces(r.model, r.mesh, r.specs, {u});
  std::vector<FillMember> members;
  for (std::size_t i = 1; i < group.size(); ++i) {
    FillMember m{group[i], {}, {}};
    m.qm = surfmesh::volume_boundary_quads(r.model, r.mesh, m.volume, m.l2g);
    if (auto errs = check_valid(m.qm, true); !errs.empty())
      throw MeshError(fmt::format("volume {}: the fill of volume {} needs its surface mesh closed and oriented: {}",
                                  m.volume, v, errs.front()));
    members.push_back(std::move(m));
  }
  return members;
}

/// After the volume being meshed was filled through `shared`: each other member is filled alike (its nodes on surfaces
/// and curves shared with volumes filled before stay where those left them), checked and stored.
void fill_group_members(VolumeRun& r, std::vector<FillMember>& members, SharedDicing& shared) {
  const int v = r.v();
  for (FillMember& m : members) {
    Timer t;
    VolumeFill f;
    try {
      f = fill_whole_volume(r.model, r.mesh, m.volume, m.qm, m.l2g, r.opts.fill.options, &shared);
    } catch (const MeshError& e) {
      throw MeshError(fmt::format("volume {}: the fill failed (filled with volume {}): {}", m.volume, v, e.what()));
    }
    if (auto errs = check_valid(f.hexes, &m.qm); !errs.empty())
      throw MeshError(fmt::format("volume {}: invalid filled mesh ({}), not kept", m.volume, errs.front()));
    primal::MeshSummary q = primal::mesh_summary(f.hexes, 0);
    if (q.negative > 0 && !r.opts.keep_invalid_mesh)
      throw MeshError(fmt::format("volume {}: {} hex{} inverted after the fill with volume {} (min scaled Jacobian "
                                  "{:.3f}); not kept", m.volume, q.negative, q.negative == 1 ? " is" : "es are", v,
                                  q.min_sj));
    VolumeReport filled;
    filled.volume = m.volume;
    set_fill_report(filled, f, t.seconds());
    store_volume(r.mesh, m.volume, f.hexes, std::move(m.l2g));
    q.seconds = t.seconds();
    filled.scheme = VolumeScheme::Fill;
    filled.method = fmt::format("fill: tet dicing, with volume {}", v);
    filled.hexes = filled.fill_hexes;
    filled.summary = q;
    r.info("mesh", "{} ({})", primal::format_mesh_summary(q, fmt::format("Volume {}", m.volume)), filled.method);
    // the member's report: now if it came earlier in this call (its hexes replaced), when its turn comes otherwise
    if (r.result)
      for (VolumeResult& o : r.result->volumes)
        if (o.report.volume == m.volume) apply_member_report(o.report, filled);
    if (r.filled_with) (*r.filled_with)[m.volume] = std::move(filled);
  }
}

/// Fill the whole volume from its surface `qm` (FillPolicy); `stalled`: the weave that stalled, or null (scheme fill,
/// odd surface). @throw MeshError naming the volume when the tet mesher refuses its surface.
HexMesh fill_volume(VolumeRun& r, QuadMesh& qm, std::vector<NodeId>& l2g, const std::string& why) {
  const int v = r.v();
  Timer t;
  r.faces = nullptr;  // the fill's hexes replace the woven ones
  r.info("mesh", "volume {}: {}; filling the whole volume from its surface by tet dicing (THex)", v, why);
  r.report().fill_construction = "tet dicing";  // tried (also when it fails)
  std::string blocked;
  const std::vector<int> group = fill_group(r, blocked);
  if (!blocked.empty()) throw MeshError(fmt::format("volume {}: the fill cannot replace its surface mesh: {}", v, blocked));
  const bool doubled_size = group.size() == 1 && may_double_size(r);
  auto remesh_surfaces = [&](const surfmesh::MeshSpecs* with) {
    delete_volume_surface_meshes(r);
    r.mesh_surfaces(with);
    qm = checked_volume_quads(r, l2g, true);
  };
  if (doubled_size) {
    // the dicing halves every edge: mesh the surfaces at twice the size so that the result has the size asked for
    const surfmesh::MeshSpecs doubled = doubled_size_specs(r.model, r.specs);
    r.info("mesh", "volume {}: its surfaces are meshed again at twice the size asked for, since the fill halves every "
           "edge ('set fill keep size off' keeps them)", v);
    remesh_surfaces(&doubled);
  }
  SharedDicing shared;
  std::vector<FillMember> members;
  if (group.size() > 1) members = prepare_fill_group(r, group);
  VolumeFill vf;
  // after the fill from the surfaces at twice the size went wrong (`what`): the surfaces at the size asked for
  bool refilled = false;  // the fill is from the surfaces at the size asked for
  auto refill_at_asked_size = [&](const std::string& what) {
    refilled = true;
    r.info("mesh", "volume {}: {}; filling from surfaces at the size asked for instead", v, what);
    remesh_surfaces(nullptr);
    vf = fill_whole_volume(r.model, r.mesh, v, qm, l2g, r.opts.fill.options, nullptr);
  };
  try {
    try {
      vf = fill_whole_volume(r.model, r.mesh, v, qm, l2g, r.opts.fill.options, group.size() > 1 ? &shared : nullptr);
    } catch (const MeshError& e) {
      if (!doubled_size) throw;
      // e.g. the coarser surface mesh crosses itself where the part is thin
      refill_at_asked_size(fmt::format("the fill from the surfaces at twice the size failed ({})", e.what()));
    }
    if (const primal::InversionCount inv = primal::count_inverted(vf.hexes); doubled_size && inv.inverted > 0) {
      // the coarser surfaces gave a worse tet mesh
      refill_at_asked_size(fmt::format("{} filled hex{} inverted from the surfaces at twice the size (min scaled "
                                       "Jacobian {:.3f})", inv.inverted, inv.inverted == 1 ? " is" : "es are",
                                       inv.min_sj));
    } else if (doubled_size && !refilled && vf.report.min_scaled_jacobian < r.opts.fill.options.retry_below &&
               vf.hexes.num_hexes() <= kMaxHexesToCompareFills && r.mesh.num_nodes() <= kMaxNodesToCompareFills) {
      // surfaces at twice the size can be too coarse for good tets (a cylinder r2 at size 1: 14 quads per cap). The
      // surfaces at the size asked for give hexes at half that size (every edge halved); kept only if their minimum
      // is higher, else the model mesh goes back to the first fill.
      const double first = vf.report.min_scaled_jacobian;
      ModelMesh saved_mesh = r.mesh;
      QuadMesh saved_qm = qm;
      std::vector<NodeId> saved_l2g = l2g;
      VolumeFill saved = std::move(vf);
      const std::set<int> saved_meshed_here = r.meshed_here;
      auto restore = [&] {
        r.mesh = std::move(saved_mesh);
        qm = std::move(saved_qm);
        l2g = std::move(saved_l2g);
        vf = std::move(saved);
        r.meshed_here = saved_meshed_here;
      };
      bool better = false;
      try {
        refill_at_asked_size(fmt::format("the fill from the surfaces at twice the size reaches min scaled Jacobian "
                                         "{:.3f} only (below {:g})", first, r.opts.fill.options.retry_below));
        better = vf.report.min_scaled_jacobian > first && primal::count_inverted(vf.hexes).inverted == 0;
      } catch (const MeshError& e) {
        r.info("mesh", "volume {}: the fill from the surfaces at the size asked for failed ({})", v, e.what());
      } catch (...) {
        restore();  // the first fill stands, whatever went wrong with the second
        throw;
      }
      if (better) {
        r.info("mesh", "volume {}: kept the fill from the surfaces at the size asked for (min scaled Jacobian {:.3f} "
               "against {:.3f}; its edges are half the size asked for)", v, vf.report.min_scaled_jacobian, first);
      } else {
        r.info("mesh", "volume {}: kept the fill from the surfaces at twice the size (min scaled Jacobian {:.3f})", v,
               first);
        restore();
      }
    }
  } catch (const MeshError& e) {
    throw MeshError(fmt::format("volume {}: the fill failed: {}", v, e.what()));
  }
  VolumeReport& rep = r.report();
  set_fill_report(rep, vf, t.seconds());  // this volume's own fill, before the other members'
  fill_group_members(r, members, shared);
  if (r.out.weave)
    r.out.weave->fill = fmt::format("filled by tet dicing: {} tets -> {} hexes in {:.3f} s (the weave's {} hexes were not "
                                    "kept); the surface mesh is now {} quads",
                                    vf.report.tets, rep.fill_hexes, rep.fill_seconds, r.out.weave->stats.hexes,
                                    vf.report.boundary_quads);
  std::string tets_note;
  if (vf.report.sharp_points > 0)
    tets_note += fmt::format("; the tets at {} sharp surface point{} remade from their surface edges",
                             vf.report.sharp_points, vf.report.sharp_points == 1 ? "" : "s");
  if (vf.report.pulled_back > 0)
    tets_note += fmt::format("; {} new surface node{} kept short of the geometry, where projecting {} onto it inverted "
                             "hexes or nearly so", vf.report.pulled_back, vf.report.pulled_back == 1 ? "" : "s",
                             vf.report.pulled_back == 1 ? "it" : "them");
  if (vf.report.retry_skipped_by_bound)
    tets_note += fmt::format("; not made again with finer tets: its surface quads bound the minimum (their worst "
                             "corner has sine {:.3f})", vf.report.boundary_bound);
  if (vf.report.retries > 0)
    tets_note += vf.report.tet_size_factor != r.opts.fill.options.tets.size_factor
                     ? fmt::format("; made again with finer tets inside (size factor {:g}), since the first fill's min "
                                   "scaled Jacobian was {:.3f}", vf.report.tet_size_factor,
                                   vf.report.first_min_scaled_jacobian)
                     : fmt::format("; {} fill{} with finer tets inside did not raise the first one's min scaled "
                                   "Jacobian {:.3f} to {:g} or half way to it", vf.report.retries,
                                   vf.report.retries == 1 ? "" : "s", vf.report.first_min_scaled_jacobian,
                                   std::min(r.opts.fill.options.retry_below, 0.2));
  r.info("mesh", "volume {}: fill: {} tets (Netgen{}) diced into {} hexes, min scaled Jacobian {:.3f}, mean {:.3f} "
         "({:.2f} s: tets {:.2f} s, smoothing {:.2f} s); its {} surface quads are each split into two triangles and "
         "diced: the surface mesh is now {} quads",
         v, vf.report.tets, tets_note,
         rep.fill_hexes, vf.report.min_scaled_jacobian, vf.report.mean_scaled_jacobian,
         rep.fill_seconds, vf.report.seconds_tets, vf.report.seconds_smooth, vf.old_quads, vf.report.boundary_quads);
  return std::move(vf.hexes);
}

/// Weave the volume from `qm` (local ids, `l2g` their ModelMesh nodes), handle its stalls (decide_stalled_weave) and
/// place the hexes. A retry replaces `qm` and `l2g` by those of the remeshed surfaces. @throw MeshError on a stall
/// that is reported.
HexMesh weave_with_retry(VolumeRun& r, QuadMesh& qm, std::vector<NodeId>& l2g,
                     const std::vector<surfmesh::SurfaceMeshReport>& reports) {
  const int v = r.v();
  WeaveAttempt a = weave_once(r, qm);
  std::optional<StructuredRetry> retry;
  while (!a.complete()) {
    StallDecision d = decide_stalled_weave(r, a, retry.has_value(), reports);
    if (d.action == StallAction::Fill) {
      const WeaveAttempt& first = retry ? retry->first : a;
      if (retry) {
        r.info("mesh", "volume {}: the weave with the remeshed faces stalled too; the paved meshes are restored", v);
        restore_paved(r, *retry);
        qm = checked_volume_quads(r, l2g);
      }
      r.out.weave = first.record;
      return fill_volume(r, qm, l2g,
                         fmt::format("the weave stalled with {} faces left after {} hexes", first.result.front_faces,
                                     first.result.stats.hexes));
    }
    if (d.action == StallAction::Report) {
      if (!d.blocker.empty()) a.stall += "\n  not filled: " + d.blocker;
      if (retry) fail_retry(r, *retry, a.stall);
      throw MeshError(a.stall);
    }
    // StallAction::Retry: remesh the faces and weave once more; if remeshing fails, the paved meshes are restored
    // and the stall is reported
    ++r.report().retries;
    retry = StructuredRetry{std::move(d.faces), {}, std::move(a)};
    for (auto [f, sc] : retry->faces) retry->ids += fmt::format(" {} ({})", f, surfmesh::to_string(sc));
    r.info("mesh", "volume {}: the weave stalled on paved faces whose surface loops cross themselves; "
           "meshing surface{} and weaving again", v, retry->ids);
    delete_volume_surface_meshes(r);
    try {
      for (auto [f, sc] : retry->faces) r.specs.surfaces[f].scheme = sc;
      r.mesh_surfaces();
    } catch (const MeshError& e) {
      r.info("mesh", "volume {}: remeshing failed ({}); the paved meshes are restored", v, e.what());
      restore_paved(r, *retry);
      throw MeshError(retry->first.stall);
    }
    r.report().remeshed_surfaces = retry->faces;
    try {
      qm = checked_volume_quads(r, l2g);
      a = weave_once(r, qm);
    } catch (const MeshError& e) {
      fail_retry(r, *retry, e.what());
    }
  }
  try {
    return place_woven_hexes(r, a.result, qm.num_nodes());
  } catch (const MeshError& e) {
    if (retry) fail_retry(r, *retry, e.what());
    throw;
  }
}

/// Whether the fill may replace the volume's surface mesh (FillPolicy on, no meshed neighbour); `why` says why not.
bool fill_allowed(const VolumeRun& r, std::string* why = nullptr) {
  if (!r.opts.fill.after_stall) return false;
  std::string b;
  fill_group(r, b);
  if (why) *why = b;
  return b.empty();
}

/// The weave (weave_with_retry); when it ends with a stall that is reported after a retry (the remeshing or the
/// second weave failed and the paved meshes were restored), the fill takes the volume instead if it may.
HexMesh weave_volume(VolumeRun& r, QuadMesh& qm, std::vector<NodeId>& l2g,
                     const std::vector<surfmesh::SurfaceMeshReport>& reports) {
  try {
    return weave_with_retry(r, qm, l2g, reports);
  } catch (const MeshError& e) {
    if (r.report().retries == 0 || r.report().weave_end != WeaveEnd::Stalled || !r.report().fill_construction.empty() ||
        !fill_allowed(r))
      throw;
    qm = checked_volume_quads(r, l2g, true);
    const std::string head(e.what(), std::find(e.what(), e.what() + std::strlen(e.what()), '\n'));
    return fill_volume(r, qm, l2g, fmt::format("the retry did not close the weave ({})", head));
  }
}

/// Layers of a sweep: a count set on a linking curve or the volume, else the linking length over the size of the
/// volume (its own size or automatic size), else of the source surface, else the default (surfmesh::owners_size and
/// fallback_size, as the curves' and faces' sizes); a revolution at an automatic size also follows the curvature rules
/// of the curves (surfmesh::curvature_intervals) along the path of the source's point farthest from the axis (its
/// chords there have the largest sagitta).
int sweep_layers(const VolumeRun& r, const sweep::SweepPlan& plan) {
  const surfmesh::MeshSpecs& sp = r.specs;
  for (int c : plan.linking_curves)
    if (auto it = sp.curves.find(c); it != sp.curves.end() && it->second.intervals) return *it->second.intervals;
  if (auto it = sp.volumes.find(plan.volume); it != sp.volumes.end() && it->second.intervals) return *it->second.intervals;
  std::optional<surfmesh::SizeRequest> size = surfmesh::owners_size(r.model, sp.volumes, {plan.volume});
  if (!size) size = surfmesh::owners_size(r.model, sp.surfaces, {plan.source});
  const surfmesh::SizeRequest req = size ? *size : surfmesh::fallback_size(r.model, sp);
  int layers = std::max(1, static_cast<int>(std::lround(plan.path_length / req.size)));
  if (!plan.rotation || !req.automatic || !(std::abs(plan.angle) > 0)) return layers;
  const double turn = std::abs(plan.angle);
  const Vec3 axis = normalized(plan.axis_dir);
  double reach = 0;
  for (const auto& loop : r.model.surface_loops(plan.source))
    for (const auto& cu : loop) {
      const double len = r.model.curve_length(cu.curve);
      for (int k = 0; k <= 12; ++k) {
        const Vec3 d = r.model.curve_point_at_length(cu.curve, len * k / 12) - plan.axis_point;
        reach = std::max(reach, norm(d - dot(d, axis) * axis));
      }
    }
  const surfmesh::CurvatureIntervals ci = surfmesh::curvature_intervals(r.model, sp, {plan.volume}, reach * turn, turn);
  if (ci.chord > std::max(layers, ci.quarter_turn))
    log::debug("mesh", "volume {}: {} sweep layers for the chord error on the revolution", plan.volume, ci.chord);
  return std::max(layers, ci.count());
}

/// CUBIT's volume `scheme auto` picks sweep for an extrusion or revolution whose source is not a mapped face (a
/// mapped box stays mapped, with its interval matching over all surfaces). @return that sweep, if any.
std::optional<sweep::SweepPlan> auto_sweep_plan(const VolumeRun& r) {
  auto plan = sweep_plan(r);
  if (!plan) return plan;
  const bool mapped = surfmesh::auto_scheme(r.model, r.specs, plan->source) == Scheme::Map ||
                      user_scheme(r, plan->source) == Scheme::Map;
  if (mapped) return std::nullopt;
  return plan;
}

/// Sweep the volume by `plan`: mesh the source surface, sweep it, and return the hexes over the volume's boundary
/// quads (local ids as volume_boundary_quads gives them).
HexMesh sweep_hexes(VolumeRun& r, const sweep::SweepPlan& plan, QuadMesh& qm, std::vector<NodeId>& l2g) {
  Timer t;
  surfmesh::mesh_surfaces(r.model, r.mesh, r.specs, {plan.source});
  r.report().surface_seconds += t.seconds();
  const int layers = sweep_layers(r, plan);
  sweep::SweptVolume sw = sweep::sweep_volume(r.model, r.mesh, plan, layers);
  qm = surfmesh::volume_boundary_quads(r.model, r.mesh, plan.volume, l2g);
  r.report().method = fmt::format("sweep {} -> {}, {} layers", plan.source, plan.target, layers);
  return sweep::swept_hex_mesh(sw, qm, l2g);
}

/// Keep the checked hexes of the volume: store them in the ModelMesh, fill the result and print the summary line.
/// `quality`: the summary of `hm` when the final checks computed it (it is not computed again).
void keep_volume(VolumeRun& r, VolumeScheme scheme, HexMesh& hm, QuadMesh& qm, std::vector<NodeId>& l2g,
                 const Timer& timer, const primal::MeshSummary* quality = nullptr) {
  VolumeReport& rep = r.report();
  std::optional<phases::Scope> phase(std::in_place, "store in the model");
  std::vector<NodeId> nodes = store_volume(r.mesh, r.v(), hm, std::move(l2g));
  rep.scheme = scheme;
  rep.hexes = hm.num_hexes();
  phase.reset();
  rep.seconds = timer.seconds();
  if (quality) {
    rep.summary = *quality;
    rep.summary.seconds = rep.seconds;
  } else {
    rep.summary = primal::mesh_summary(hm, rep.seconds);
  }
  r.info("mesh", "{} ({})", primal::format_mesh_summary(rep.summary, fmt::format("Volume {}", r.v())), rep.method);
  if (r.opts.return_meshes) {
    r.out.hexes = std::move(hm);
    r.out.boundary = std::move(qm);
    r.out.nodes = std::move(nodes);
  }
}

/// Sweep the volume (its scheme, or auto's choice `plan`). @return false when an automatic sweep failed and the
/// volume is to be mapped or woven instead (nothing was written but the source surface's mesh).
bool try_sweep(VolumeRun& r, std::optional<sweep::SweepPlan> plan, bool auto_sweep, const Timer& timer) {
  const int v = r.v();
  if (!plan) {
    std::string why;
    plan = sweep_plan(r, &why);
    if (!plan) throw MeshError(fmt::format("volume {}: cannot sweep: {}", v, why));
  }
  std::vector<NodeId> l2g;
  QuadMesh qm;
  HexMesh hm;
  try {
    hm = sweep_hexes(r, *plan, qm, l2g);
  } catch (const MeshError& e) {
    if (!auto_sweep) throw;
    // e.g. a surface a neighbour meshed differently: mesh the volume the usual way
    r.info("mesh", "volume {}: not swept ({}); mapping or weaving instead", v, e.what());
    r.report().method.clear();
    return false;
  }
  if (auto errs = check_valid(hm, &qm); !errs.empty())
    throw MeshError(fmt::format("volume {}: invalid swept mesh ({}), not kept", v, errs.front()));
  primal::InversionCount inv = primal::count_inverted(hm);
  if (inv.inverted > 0 && auto_sweep && !r.opts.keep_invalid_mesh) {
    // scheme auto picked the sweep: mesh the volume the usual way (its swept surface meshes stay)
    r.info("mesh", "volume {}: not swept ({} swept hexes are inverted, min scaled Jacobian {:.3f}); mapping or weaving "
           "instead", v, inv.inverted, inv.min_sj);
    r.report().method.clear();
    return false;
  }
  if (inv.inverted > 0 && !r.opts.keep_invalid_mesh)
    throw MeshError(fmt::format("volume {}: {} swept hexes are inverted (min scaled Jacobian {:.3f}); not kept", v,
                                inv.inverted, inv.min_sj));
  keep_volume(r, VolumeScheme::Sweep, hm, qm, l2g, timer);
  return true;
}

/// The schemes users name (named_schemes.hpp: tetprimitive, sphere, submap, polyhedron, tetmesh): hexes are checked
/// and kept as the other schemes' are; tets are stored by the scheme and reported here.
/// Keep what a named scheme made (its messages, checks, the hexes) as `scheme`.
void keep_named(VolumeRun& r, const Timer& timer, VolumeScheme scheme, detail::NamedSchemeResult& n) {
  const int v = r.v();
  for (const std::string& m : n.messages) r.info("mesh", "{}", m);
  r.report().method = n.method;
  if (scheme == VolumeScheme::Tetmesh) {
    VolumeReport& rep = r.report();
    rep.scheme = VolumeScheme::Tetmesh;
    rep.seconds = timer.seconds();
    r.info("mesh", "Volume {} meshed: {} tets, shape (mean ratio) min {:.3f}, mean {:.3f}, {:.2f} s ({})", v, n.tets,
           n.min_tet_shape, n.mean_tet_shape, rep.seconds, n.method);
    return;
  }
  if (auto errs = check_valid(n.hexes, &n.boundary); !errs.empty())
    throw MeshError(fmt::format("volume {}: invalid hex mesh ({}), not kept", v, errs.front()));
  if (const primal::InversionCount inv = primal::count_inverted(n.hexes); inv.inverted > 0 && !r.opts.keep_invalid_mesh)
    throw MeshError(fmt::format("volume {}: {} hex{} inverted (min scaled Jacobian {:.3f}) ({}); the mesh is not kept",
                                v, inv.inverted, inv.inverted == 1 ? " is" : "es are", inv.min_sj, n.method));
  keep_volume(r, scheme, n.hexes, n.boundary, n.l2g, timer);
}

void mesh_named(VolumeRun& r, const Timer& timer, VolumeScheme scheme, const SchemeOptions& options) {
  detail::NamedSchemeResult n = detail::mesh_named_scheme(r.model, r.mesh, r.specs, r.v(), scheme, options);
  keep_named(r, timer, scheme, n);
}

/// A hollow sphere left to scheme auto (two whole concentric spheres, neither meshed nor given a surface scheme): the
/// sphere scheme's cubed-sphere layers (named schemes) instead of a weave that leaves hexes inverted and the fill.
bool auto_hollow_sphere(const VolumeRun& r) {
  const std::vector<int> surfs = r.model.volume_surfaces(r.v());
  if (surfs.size() != 2) return false;
  for (const int f : surfs)
    if (r.model.surface_kind(f) != geom::SurfaceKind::Sphere || user_scheme(r, f) != Scheme::Auto ||
        r.mesh.is_meshed(GeomRef::surface(f)) || !surfmesh::bounded_by_seams_only(r.model, f))  // not a part of a sphere
      return false;
  return detail::concentric_whole_spheres(r.model, r.v(), surfs[0], surfs[1]);
}

/// A named scheme that scheme auto takes before weaving, with the reason: tetprimitive for a volume shaped like a
/// tet (four three-sided surfaces, four vertices, six curves: a tet, a sphere octant), submap for an axis-aligned
/// rectilinear volume that is no box (a box is mapped; an L or T is swept first). Only when none of its surfaces is
/// meshed or has a scheme given: the named schemes mesh the surfaces their own way.
std::optional<std::pair<VolumeScheme, std::string>> auto_named_scheme(const VolumeRun& r) {
  const int v = r.v();
  const std::vector<int> surfs = r.model.volume_surfaces(v);
  for (int f : surfs)
    if (user_scheme(r, f) != Scheme::Auto || r.mesh.is_meshed(GeomRef::surface(f))) return std::nullopt;
  const std::size_t nv = r.model.volume_vertices(v).size(), nc = r.model.volume_curves(v).size();
  if (surfs.size() == 4 && nv == 4 && nc == 6) {
    bool three_sided = true;
    for (int f : surfs) {
      const auto loops = r.model.surface_loops(f);
      three_sided = three_sided && loops.size() == 1 && loops[0].size() == 3;
    }
    if (three_sided) return std::make_pair(VolumeScheme::Tetprimitive, std::string("shaped like a tet"));
  }
  if (nv <= 8) return std::nullopt;
  auto along_axis = [](const Vec3& d) {
    const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return m > (1 - 1e-9) * norm(d);
  };
  for (int f : surfs) {
    const geom::Projection p = r.model.surface_interior_point(f);
    if (r.model.surface_kind(f) != geom::SurfaceKind::Plane || !along_axis(r.model.surface_normal(f, p.u, p.v)))
      return std::nullopt;
  }
  for (int c : r.model.volume_curves(v)) {
    const auto cv = r.model.curve_vertices(c);
    if (r.model.curve_kind(c) != geom::CurveKind::Line || cv[0] == cv[1] ||
        !along_axis(r.model.vertex_position(cv[1]) - r.model.vertex_position(cv[0])))
      return std::nullopt;
  }
  return std::make_pair(VolumeScheme::Submap, std::string("axis-aligned and rectilinear"));
}

/// Mesh one volume: its scheme (auto's choice), the surfaces, the hexes, the checks.
void mesh_volume(VolumeRun& r, const Timer& timer) {
  const int v = r.v();
  VolumeScheme scheme = r.rq.scheme;
  if (detail::is_named_scheme(scheme)) return mesh_named(r, timer, scheme, r.rq.scheme_options);
  if (scheme == VolumeScheme::Auto && auto_hollow_sphere(r)) {
    r.info("mesh", "volume {}: a hollow sphere; meshed with scheme sphere (cubed-sphere layers)", v);
    return mesh_named(r, timer, VolumeScheme::Sphere, SchemeOptions{});
  }
  if (scheme == VolumeScheme::Auto && detail::is_whole_torus(r.model, v)) {
    const int f = r.model.volume_surfaces(v).front();
    if (user_scheme(r, f) == Scheme::Auto && !r.mesh.is_meshed(GeomRef::surface(f))) {
      r.info("mesh", "volume {}: a whole torus; its tube's O-grid revolved about the axis", v);
      detail::NamedSchemeResult n = detail::torus_volume(r.model, r.mesh, r.specs, v);
      return keep_named(r, timer, VolumeScheme::Sweep, n);
    }
  }
  std::optional<sweep::SweepPlan> plan;
  if (scheme == VolumeScheme::Auto) plan = auto_sweep_plan(r);
  const bool auto_sweep = plan.has_value();
  if (auto_sweep) r.info("mesh", "volume {}: an extrusion or revolution of a non-mapped surface; sweeping", v);
  // a surface that a tet volume meshed with triangles first cannot bound hexes
  for (int f : r.model.volume_surfaces(v))
    if (auto t = r.mesh.surface_tris.find(f); t != r.mesh.surface_tris.end() && !t->second.empty()) {
      auto q = r.mesh.surface_quads.find(f);
      if (q != r.mesh.surface_quads.end() && !q->second.empty()) continue;
      std::string by;
      for (int o : r.model.surface_volumes(f))
        if (o != v && r.mesh.volume_tets.count(o)) by = fmt::format(" (by volume {}'s tets)", o);
      throw MeshError(fmt::format("volume {}: surface {} is meshed with triangles{}; its hex schemes need quads: mesh "
                                  "volume {} first (a tet mesh next to it then splits its quads), or delete the "
                                  "triangle mesh",
                                  v, f, by, v));
    }
  if ((auto_sweep || scheme == VolumeScheme::Sweep) && try_sweep(r, std::move(plan), auto_sweep, timer)) return;
  if (scheme == VolumeScheme::Auto)
    if (const auto named = auto_named_scheme(r)) {
      const char* name = named->first == VolumeScheme::Tetprimitive ? "tetprimitive" : "submap";
      r.info("mesh", "volume {}: {}; meshing it with scheme {}", v, named->second, name);
      try {
        detail::NamedSchemeResult n = detail::mesh_named_scheme(r.model, r.mesh, r.specs, v, named->first, SchemeOptions{});
        return keep_named(r, timer, named->first, n);
      } catch (const MeshError& e) {
        // its refusals come before any surface is meshed (curves may be): the usual path takes the volume then
        for (int f : r.model.volume_surfaces(v))
          if (r.mesh.is_meshed(GeomRef::surface(f))) throw;
        r.info("mesh", "volume {}: scheme {} refused it ({}); meshing it as scheme auto does otherwise", v, name, e.what());
      }
    }
  // logs one line per surface; the surfaces meshed here (not before, by the user) may be remeshed by a retry
  const auto reports = r.mesh_surfaces();
  std::vector<NodeId> l2g;
  QuadMesh qm = checked_volume_quads(r, l2g, r.opts.fill.after_stall || scheme == VolumeScheme::Fill);
  HexMesh hm;
  VolumeScheme used = VolumeScheme::Auto;
  const bool odd = qm.num_quads() % 2 != 0;
  if (scheme == VolumeScheme::Fill || odd) {
    std::string why;
    fill_group(r, why);
    if (!why.empty())
      throw MeshError(fmt::format("volume {}: {}; the fill cannot replace its surface mesh: {}", v,
                                  odd ? fmt::format("its surface mesh has an odd number of quads ({}); no all-hex mesh "
                                                    "with that boundary exists", qm.num_quads())
                                      : std::string("scheme fill"),
                                  why));
    hm = fill_volume(r, qm, l2g,
                     odd ? fmt::format("its surface mesh has an odd number of quads ({}): no all-hex mesh with that "
                                       "boundary exists", qm.num_quads())
                         : std::string("scheme fill"));
    r.report().method = "fill: tet dicing";
    used = VolumeScheme::Fill;
  }
  if (used == VolumeScheme::Auto && (scheme == VolumeScheme::Map || scheme == VolumeScheme::Auto)) {
    try {
      primal::MapResult m = primal::map_volume(qm);
      hm = std::move(m.hexes);
      r.report().method = fmt::format("map {}x{}x{}", m.a, m.b, m.c);
      used = VolumeScheme::Map;
    } catch (const MeshError& e) {
      if (scheme == VolumeScheme::Map) throw MeshError(fmt::format("volume {}: {}", v, e.what()));
      r.info("mesh", "volume {}: not a mapped box ({}); weaving", v, e.what());
    }
  }
  if (used == VolumeScheme::Auto) {
    hm = weave_volume(r, qm, l2g, reports);
    r.report().method = r.report().fill_hexes ? "weave stalled, fill: tet dicing" : "weave";
    used = r.report().fill_hexes ? VolumeScheme::Fill : VolumeScheme::Weave;
  }
  std::optional<phases::Scope> checks(std::in_place, "final checks");
  if (auto errs = check_valid(hm, &qm, false, r.faces.get()); !errs.empty())
    throw MeshError(fmt::format("volume {}: invalid hex mesh ({}), not kept", v, errs.front()));
  checks.reset();
  // the quality of every hex once: the inversion count below and the summary line come from it
  primal::MeshSummary quality = primal::mesh_summary(hm, 0);
  auto inversions = [](const primal::MeshSummary& q) { return primal::InversionCount{q.negative, q.min_sj}; };
  primal::InversionCount inv = inversions(quality);
  if (inv.inverted > 0 && used == VolumeScheme::Weave && fill_allowed(r)) {
    // a complete weave whose hexes no placement makes valid: the fill takes the volume
    hm = fill_volume(r, qm, l2g,
                     fmt::format("{} woven hexes stay inverted after placement (min scaled Jacobian {:.3f})",
                                 inv.inverted, inv.min_sj));
    r.report().method = "weave inverted, fill: tet dicing";
    used = VolumeScheme::Fill;
    if (auto errs = check_valid(hm, &qm); !errs.empty())
      throw MeshError(fmt::format("volume {}: invalid hex mesh ({}), not kept", v, errs.front()));
    quality = primal::mesh_summary(hm, 0);
    inv = inversions(quality);
  }
  if (inv.inverted > 0) {
    // CUBIT prints "Negative Jacobian Element Generated"; a solver cannot use such a mesh
    std::string msg = fmt::format("volume {}: {} hex{} inverted (min scaled Jacobian {:.3f}) after untangling ({})", v,
                                  inv.inverted, inv.inverted == 1 ? " is" : "es are", inv.min_sj, r.report().method);
    // say when no placement can help: the connectivity itself has no valid embedding
    if (primal::LinkReport links = primal::find_link_defects(hm); !links.empty())
      msg += fmt::format("; the connectivity has no valid embedding: {}", links.to_string());
    if (!r.opts.keep_invalid_mesh)
      throw MeshError(msg + "; the mesh is not kept ('set keep invalid mesh on' keeps it for inspection)");
    r.say(log::Level::Error, "mesh",
          fmt::format("ERROR: Negative Jacobian Element Generated: {}; kept because 'keep invalid mesh' is on", msg));
  }
  keep_volume(r, used, hm, qm, l2g, timer, &quality);
}

}  // namespace

Result mesh_volumes(const geom::Model& model, ModelMesh& mesh, surfmesh::MeshSpecs& specs,
                    const std::vector<VolumeRequest>& volumes, const Options& options) {
  Result res;
  res.volumes.reserve(volumes.size());
  std::map<int, VolumeReport> filled_with;
  for (const VolumeRequest& rq : volumes) {
    VolumeRun r{model, mesh, specs, options, rq, res.volumes.emplace_back(), &volumes, &res, &filled_with, {}, {}};
    r.report().volume = rq.volume;
    if (auto it = filled_with.find(rq.volume); it != filled_with.end()) {
      // filled with an earlier volume of this call (fill_group_members)
      apply_member_report(r.report(), it->second);
      continue;
    }
    if (mesh.is_meshed(GeomRef::volume(rq.volume))) {
      r.report().already_meshed = true;
      if (auto it = mesh.volume_hexes.find(rq.volume); it != mesh.volume_hexes.end()) r.report().hexes = it->second.size();
      r.info("mesh", "volume {} is already meshed", rq.volume);
      continue;
    }
    Timer timer;
    const phases::Context context(fmt::format("volume {}", rq.volume));  // named by progress lines
    try {
      mesh_volume(r, timer);
    } catch (const std::exception& e) {
      r.report().error = e.what();
      r.report().seconds = timer.seconds();
      res.error = std::current_exception();
      break;
    }
  }
  return res;
}

}  // namespace hexloom::volmesh

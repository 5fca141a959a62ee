/// @file weave.cpp
/// Whisker weaving driver (Tautges, Blacker & Mitchell, IJNME 39, 1996): runs the moves, converts the woven
/// front into a HexMesh (primal construction of the connectivity, simple node placement) and the statistics.
#include "hexloom/weave/weave.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "front_closure.hpp"
#include "hexloom/weave/closure.hpp"
#include "weaver.hpp"

namespace hexloom::weave {

using detail::kNone;
using detail::U;

namespace {

void place_interior_nodes(HexMesh& m, std::size_t nb, int iterations) {
  const std::size_t nn = m.num_nodes();
  if (nn == nb || iterations <= 0) return;
  std::vector<std::uint32_t> off(nn + 1, 0);
  for (const Hex& h : m.hexes())
    for (const auto& e : hexdesc::edge_nodes) {
      ++off[h[e[0]].idx() + 1];
      ++off[h[e[1]].idx() + 1];
    }
  for (std::size_t i = 0; i < nn; ++i) off[i + 1] += off[i];
  std::vector<std::uint32_t> adj(off.back()), fill(off.begin(), off.end() - 1);
  for (const Hex& h : m.hexes())
    for (const auto& e : hexdesc::edge_nodes) {
      adj[fill[h[e[0]].idx()]++] = h[e[1]].v;
      adj[fill[h[e[1]].idx()]++] = h[e[0]].v;
    }
  // Jacobi sweeps: every node's new position from the old ones, so the nodes move in parallel blocks with the
  // same result for any thread count. A sweep that moves no node (bit for bit) is a fixed point: the remaining
  // sweeps would repeat it, so they are skipped (the grid of a mapped brick after one sweep).
  auto& pos = m.positions().raw();
  std::vector<Vec3> next(pos.begin(), pos.end());
  constexpr std::size_t kGrain = 8192;
  const std::size_t nfree = nn - nb, nblocks = (nfree + kGrain - 1) / kGrain;
  std::vector<char> moved(nblocks);
  for (int it = 0; it < iterations; ++it) {
    parallel::for_each(nblocks, 1, [&](std::size_t blk) {
      bool any = false;
      const std::size_t e = std::min(nn, nb + (blk + 1) * kGrain);
      for (std::size_t v = nb + blk * kGrain; v < e; ++v) {
        if (off[v] == off[v + 1]) continue;
        Vec3 s;
        for (std::uint32_t k = off[v]; k < off[v + 1]; ++k) s += pos[adj[k]];
        next[v] = s / static_cast<double>(off[v + 1] - off[v]);
        any = any || std::memcmp(&next[v], &pos[v], sizeof(Vec3)) != 0;
      }
      moved[blk] = any;
    });
    std::copy(next.begin() + static_cast<std::ptrdiff_t>(nb), next.end(),
              pos.begin() + static_cast<std::ptrdiff_t>(nb));
    if (std::find(moved.begin(), moved.end(), char(1)) == moved.end()) {
      log::debug("weave", "first positions: sweep {} of {} moved no node; the others are skipped", it + 1, iterations);
      break;
    }
  }
}

}  // namespace

WeaveResult weave(const QuadMesh& surface, const WeaveOptions& opts) {
  phases::Scope phase("weave");
  Timer timer;
  WeaveResult res;
  if (!surface.is_closed())
    throw MeshError(fmt::format("weave: the surface mesh ({} quads) is not closed", surface.num_quads()));
  if (auto bad = check_valid(surface, true); !bad.empty())
    throw MeshError(fmt::format("weave: the surface mesh is not a valid closed oriented quad mesh: {}", bad.front()));
  auto wp = std::make_unique<detail::Weaver>(surface, opts);
  {
    phases::Scope p("weave/moves");
    wp->run();
  }
  detail::FrontClosure fc;
  std::size_t retries = 0, retries_skipped = 0;  // earlier fronts woven again for the closure, or skipped
  std::size_t closure_budget_hits = 0;  // cavities whose closure search ran out of surfaces or seconds
  bool closure_out_of_time = false;     // the time budget ran out during the closure or its retries
  if (!wp->complete() && opts.constructive_closure) {
    phases::Scope p("weave/closure");
    // what is left of the time budget (0: none; a tiny positive figure when it has run out)
    auto remaining = [&] { return opts.max_seconds > 0 ? std::max(opts.max_seconds - timer.seconds(), 1e-9) : 0.0; };
    auto out_of_time = [&] { return opts.max_seconds > 0 && timer.seconds() >= opts.max_seconds; };
    fc = detail::close_front(wp->front(), opts, remaining());
    closure_budget_hits += fc.budget_exhausted;
    closure_out_of_time = closure_out_of_time || fc.out_of_time;
    // The moves can leave a cavity whose loops cross themselves, which the closure cannot contract. Earlier
    // fronts of the same (layer-ordered, deterministic) weave have fewer such crossings: weave again with fewer
    // moves and close that front instead, down to the bare surface (no move at all: the whole volume is filled
    // by loop contraction, which gives the structured mesh of a mapped brick and nested sheets otherwise).
    // (Not tried when the surface's own loops cross themselves: the earlier fronts then cross themselves too, and
    // each retry costs a full closure search with its pillowed second try.)
    const std::size_t moves = wp->moves();
    std::vector<CavityQuad> sq;
    for (const Quad& q : surface.quads()) sq.push_back({q[0].v, q[1].v, q[2].v, q[3].v});
    const bool retry = loop_self_crossings(sq) == 0;
    std::vector<std::size_t> first_front_at(moves + 1);
    for (std::size_t m = 0; m <= moves; ++m) first_front_at[m] = wp->front_faces_first_at(m);
    for (std::size_t div : {2, 4, 8, 16, 0}) {
      if (!retry || fc.closed == fc.cavities) break;
      if (out_of_time()) {
        closure_out_of_time = true;
        break;
      }
      WeaveOptions o = opts;
      o.max_seconds = remaining();
      if (div) {
        o.max_moves = std::max<std::size_t>(moves / div, 1);
        if (o.max_moves >= moves) continue;
      }
      // A front with more faces than the closure attempts is not woven again to find that out (one part of it at
      // least is too large, unless it falls into several parts under the limit, which no measured front did).
      if (const std::size_t front = div ? first_front_at[o.max_moves] : surface.num_quads();
          front > opts.closure_max_cavity) {
        log::debug("weave", "closure after {} of {} moves not tried: that front had {} faces (closure limit {})",
                   o.max_moves, moves, front, opts.closure_max_cavity);
        ++retries_skipped;
        continue;
      }
      ++retries;
      auto w2 = std::make_unique<detail::Weaver>(surface, o);
      if (div) w2->run();  // div 0: the bare surface, no move
      detail::FrontClosure fc2 = detail::close_front(w2->front(), opts, remaining());
      closure_budget_hits += fc2.budget_exhausted;
      closure_out_of_time = closure_out_of_time || fc2.out_of_time || w2->out_of_time();
      log::debug("weave", "closure after {} of {} moves: {} of {} cavities closed: {}", w2->moves(), moves, fc2.closed,
                 fc2.cavities, fc2.report);
      if (fc2.closed == fc2.cavities) {
        fc2.report = fmt::format("the front after {} moves could not be closed; the front after {} moves was:\n{}",
                                 moves, w2->moves(), fc2.report);
        wp = std::move(w2);
        fc = std::move(fc2);
      }
    }
  }
  const detail::Weaver& w = *wp;
  const detail::Front& F = w.front();
  res.complete = w.complete() || (fc.cavities > 0 && fc.closed == fc.cavities);
  res.front_faces = res.complete ? 0 : F.front_faces - fc.closed_faces;
  // --- primal connectivity: nodes 0..n-1 are the surface nodes, alive interior nodes follow
  std::optional<phases::Scope> build_phase(std::in_place, "weave/hexes and first positions");
  std::vector<U> map(F.nodes.size(), kNone);
  res.hexes.reserve(F.nodes.size() + fc.new_pos.size(), F.hexes.size() + fc.hexes.size());
  for (NodeId n : id_range<NodeId>(surface.num_nodes())) {
    map[n.idx()] = static_cast<U>(n.idx());
    res.hexes.add_node(surface.position(n), surface.node_owner(n));
  }
  for (U v = static_cast<U>(surface.num_nodes()); v < F.nodes.size(); ++v)
    if (F.nodes[v].alive && !F.nodes[v].hexes.empty()) map[v] = res.hexes.add_node(F.nodes[v].pos).v;
  for (U h = 0; h < F.hexes.size(); ++h) {
    if (F.hex_dead[h]) continue;
    Hex hx;
    for (int k = 0; k < 8; ++k) hx[k] = NodeId(map[F.hexes[h].n[k]]);
    if (F.is_knife(h)) {
      res.knives.push_back({hx[0], hx[1], hx[2], hx[3], hx[4], hx[5], hx[6], hx[7]});
      continue;
    }
    res.hexes.add_hex(hx);
  }
  map.resize(F.nodes.size() + fc.new_pos.size(), kNone);
  for (std::size_t i = 0; i < fc.new_pos.size(); ++i) map[F.nodes.size() + i] = res.hexes.add_node(fc.new_pos[i]).v;
  for (const auto& h : fc.hexes) {
    Hex hx;
    for (int k = 0; k < 8; ++k) hx[k] = NodeId(map[h[k]]);
    res.hexes.add_hex(hx);
  }
  // a constructive fill is nested sheets whose first positions are rough: let the Laplacian settle them
  place_interior_nodes(res.hexes, surface.num_nodes(),
                       fc.hexes.empty() ? opts.smooth_iterations : std::max(opts.smooth_iterations, 300));
  build_phase.reset();
  // --- statistics from the dual labels
  WeaveStats& st = res.stats;
  st.hexes = res.hexes.num_hexes();
  st.seams = F.counters.seams;
  st.sheet_merges = F.counters.sheet_merges;
  st.geometric_sheet_merges = F.counters.geometric_merges;
  st.crossings = F.counters.crossings;
  st.blind_chord_hexes = F.counters.blind_hexes;
  st.removed_hex_seams = F.counters.removed_hex_seams;
  st.knives_prevented = F.knives_prevented;
  st.knives = res.knives.size();
  st.moves = w.moves();
  st.rejected_moves = w.rejected();
  st.cached_lookaheads = w.cached_lookaheads();
  st.lookahead_cache_disagreements = w.lookahead_cache_disagreements();
  st.closure_searches = w.closures();
  st.rule1_relaxed_seeds = w.relaxed_seeds();
  st.closed_cavities = fc.closed;
  st.closure_hexes = fc.hexes.size();
  st.closure_sheets = fc.sheets;
  st.closure_retries = retries;
  st.closure_retries_skipped = retries_skipped;
  {
    std::vector<std::array<LoopId, 2>> loop_of;
    auto loops = surface_loops(surface, loop_of);
    st.initial_sheets = loops.size();
    for (const Loop& l : loops) st.self_intersecting_loops += l.self_intersections ? 1 : 0;
    std::vector<U> loops_on(F.sheets.parent.size(), 0);
    for (U s = 0; s < loops.size(); ++s) ++loops_on[F.sheets.find(s)];
    std::vector<char> sheet_self(F.sheets.parent.size(), 0), chord_self(F.chords.parent.size(), 0),
        chord_surface(F.chords.parent.size(), 0);
    for (const auto& r : F.faces) {
      U c = F.chords.find(r.chord);
      if (r.quad != kNone) chord_surface[c] = 1;
      if (F.sheets.find(r.sheet[0]) == F.sheets.find(r.sheet[1])) {
        sheet_self[F.sheets.find(r.sheet[0])] = 1;
        chord_self[c] = 1;
      }
    }
    for (U h = 0; h < F.hexes.size(); ++h) {
      if (F.hex_dead[h]) continue;
      const auto& s = F.hexes[h].sheet;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < a; ++b)
          if (F.sheets.find(s[a]) == F.sheets.find(s[b])) sheet_self[F.sheets.find(s[a])] = 1;
    }
    for (U s = 0; s < F.sheets.parent.size(); ++s) {
      if (F.sheets.find(s) != s) continue;
      ++st.sheets;
      if (loops_on[s] > 1) ++st.merged_sheets;
      if (sheet_self[s]) ++st.self_intersecting_sheets;
    }
    for (U c = 0; c < F.chords.parent.size(); ++c) {
      if (F.chords.find(c) != c) continue;
      ++st.chords;
      if (!chord_surface[c]) ++st.blind_chords;
      if (chord_self[c]) ++st.self_intersecting_chords;
    }
  }
  if (!res.complete) {
    // the budgets that stopped work, each with its size (the caller adds what to change)
    if (wp->out_of_moves())
      res.budget_stop += fmt::format("the move budget ran out ({} moves{})\n", wp->max_moves(),
                                     opts.max_moves ? ", WeaveOptions::max_moves" : "");
    if (wp->out_of_time() || closure_out_of_time)
      res.budget_stop += fmt::format("the time budget ran out ({:.1f} s{})\n", opts.max_seconds,
                                     wp->out_of_time() ? ", during the moves" : ", during the closure");
    if (wp->out_of_trials())
      res.budget_stop += fmt::format("the budget of trial moves ran out ({} moves rolled back{})\n", wp->trial_moves(),
                                     opts.max_trial_moves ? ", WeaveOptions::max_trial_moves" : "");
    if (wp->closure_budget_hits())
      res.budget_stop += fmt::format("{} closure search{} of the moves stopped at {} blind-chord attempts\n",
                                     wp->closure_budget_hits(), wp->closure_budget_hits() == 1 ? "" : "es",
                                     opts.closure_budget);
    if (closure_budget_hits)
      res.budget_stop += fmt::format("{} cavit{} left open when the constructive closure's search ran out of its "
                                     "budget ({} surfaces per cavity)\n",
                                     closure_budget_hits, closure_budget_hits == 1 ? "y was" : "ies were",
                                     opts.closure_cavity_budget);
    res.report = w.stall_report() + fc.report;
    log::warn("weave", "{}", res.report);
  }
  if (opts.build_stc || !fc.hexes.empty()) {
    phases::Scope p("weave/STC");
    // also for a stall: the STC of the partial weave, whose whiskers are the unwoven front
    res.stc = stc_of(res.hexes, surface);
  }
  if (!fc.hexes.empty()) {
    // the closure's sheets and chords are not in the moves' union-finds: count them on the final STC
    st.sheets = res.stc.sheets.size();
    st.merged_sheets = res.stc.num_merged_sheets();
    st.self_intersecting_sheets = res.stc.num_self_intersecting_sheets();
    st.chords = res.stc.chords.size();
    st.blind_chords = res.stc.num_blind_chords();
    st.self_intersecting_chords = 0;
    for (const Chord& c : res.stc.chords) st.self_intersecting_chords += c.self_intersecting ? 1 : 0;
  }
  st.seconds = timer.seconds();
  log::debug("weave", "weave: {} hexes, {} sheets, {} chords, {} seams, {} moves, {:.3f} s", st.hexes, st.sheets,
             st.chords, st.seams, st.moves, st.seconds);
  return res;
}

std::string to_string(const WeaveStats& s) {
  return fmt::format(
      "hexes {}\nsheets {}\nmerged sheets {}\nself-intersecting sheets {}\nchords {}\nblind chords {}\n"
      "self-intersecting chords {}\nseams {}\nremoved-hex seams {}\nknives {}\nmoves {}\nseconds {:.3f}\n"
      "crossings {}\nblind-chord hexes {}\nsheet merges {}\ngeometric sheet merges {}\nrejected moves {}\nknives prevented {}\n"
      "closure searches {}\nrule 1 relaxed {}\ninitial sheets {}\nself-intersecting loops {}\n"
      "closed cavities {}\nclosure hexes {}\nclosure sheets {}\nclosure retries {}\nclosure retries skipped {}\n",
      s.hexes, s.sheets, s.merged_sheets, s.self_intersecting_sheets, s.chords, s.blind_chords,
      s.self_intersecting_chords, s.seams, s.removed_hex_seams, s.knives, s.moves, s.seconds, s.crossings,
      s.blind_chord_hexes, s.sheet_merges, s.geometric_sheet_merges, s.rejected_moves, s.knives_prevented, s.closure_searches,
      s.rule1_relaxed_seeds, s.initial_sheets, s.self_intersecting_loops, s.closed_cavities, s.closure_hexes,
      s.closure_sheets, s.closure_retries, s.closure_retries_skipped);
}

std::vector<std::array<std::uint32_t, 8>> connectivity_signature(const HexMesh& m) {
  std::vector<std::array<std::uint32_t, 8>> out;
  out.reserve(m.num_hexes());
  for (const Hex& h : m.hexes()) {
    std::array<std::uint32_t, 8> k;
    for (int i = 0; i < 8; ++i) k[i] = h[i].v;
    std::sort(k.begin(), k.end());
    out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  return out;
}

NodeValenceSummary node_valences(const HexMesh& m, std::size_t nb) {
  NodeValenceSummary s;
  std::vector<std::uint32_t> hexes_at(m.num_nodes(), 0);
  std::vector<std::vector<std::uint32_t>> nbrs(m.num_nodes());
  for (const Hex& h : m.hexes()) {
    for (NodeId n : h) ++hexes_at[n.idx()];
    for (const auto& e : hexdesc::edge_nodes) {
      nbrs[h[e[0]].idx()].push_back(h[e[1]].v);
      nbrs[h[e[1]].idx()].push_back(h[e[0]].v);
    }
  }
  for (std::size_t v = nb; v < m.num_nodes(); ++v) {
    auto& l = nbrs[v];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    ++s.interior_nodes;
    if (l.size() == 6 && hexes_at[v] == 8) ++s.regular_interior_nodes;
  }
  return s;
}

}  // namespace hexloom::weave

/// @file weaver_fallbacks.cpp
/// Moves for a stalled whisker weave (Tautges, Blacker & Mitchell 1996, section 4): hexes from two faces (blind
/// chords) kept under a transactional lookahead, a bounded closure search over them, and the Rule 1 relaxation
/// used when nothing else applies (surfaces without geometric corners).
#include <algorithm>
#include <iterator>
#include <cmath>
#include <tuple>

#include "hexloom/core/log.hpp"
#include "weaver.hpp"

namespace hexloom::weave::detail {
namespace {
Vec3 face_normal(const Front& F, U f) {
  const auto& n = F.faces[f].n;
  return normalized(cross(F.nodes[n[2]].pos - F.nodes[n[0]].pos, F.nodes[n[3]].pos - F.nodes[n[1]].pos));
}
}  // namespace

void Weaver::face_glue_candidates(U fb, double max_angle, std::vector<GlueCand>& cands) const {
  const Front& F = front_;
  for (int k = 0; k < 4; ++k) {
    U v = F.faces[fb].n[k], r = F.faces[fb].n[(k + 1) % 4];
    U fa = F.face_with_next(r, v);
    if (fa >= kNone - 1) continue;
    Vec3 na = face_normal(F, fa), nb = face_normal(F, fb);
    double bend = std::acos(std::clamp(dot(na, nb), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    Vec3 ca;
    for (U x : F.faces[fa].n) ca += F.nodes[x].pos;
    Vec3 mid = (F.nodes[v].pos + F.nodes[r].pos) * 0.5;
    double side = dot(nb, ca * 0.25 - mid);
    double ang = side <= 0 ? 180.0 - bend : 180.0 + bend;
    if (ang > max_angle - 1e-6) continue;
    cands.push_back({ang, v, r, fa, fb, std::lround(ang * 16.0)});
  }
}

std::vector<Weaver::GlueCand> Weaver::glue_candidates(double max_angle) {
  // Front edges ordered by their estimated dihedral angle inside the unwoven region (most convex first),
  // ties by node ids: only angles and ids, so the order does not depend on the frame. (v, r) is a directed front
  // edge, so the order is total.
  const Front& F = front_;
  // angles are compared in 1/16 degree steps, so rounding noise of a rotated frame cannot reorder them
  const auto before = [](const GlueCand& a, const GlueCand& b) { return std::tie(a.q, a.v, a.r) < std::tie(b.q, b.v, b.r); };
  std::vector<GlueCand> cands;
  cands.reserve(4 * F.front_faces);
  // With committed versions (Front::track_versions) and no transaction open, the full list of the last call is
  // kept: a face's candidates depend only on its nodes' positions (fixed), on the face across each edge (in the
  // face lists of its nodes) and on that face's nodes, which include the edge's: a face none of whose nodes changed
  // since has the same candidates. Those are kept in their order; the others are made again, sorted and merged in:
  // the same list as sorting everything.
  const bool incremental = F.track_versions && max_angle == 360.0 && !F.in_transaction();
  if (incremental && gc_valid_) {
    std::vector<GlueCand> fresh;
    if (gc_changed_.size() < F.faces.size()) gc_changed_.resize(F.faces.size() + F.faces.size() / 2 + 64);
    for (U fb = 0; fb < F.faces.size(); ++fb) {
      if (!F.faces[fb].front) continue;
      bool changed = false;
      for (U v : F.faces[fb].n) changed = changed || F.version_of(v) > gc_stamp_;
      gc_changed_[fb] = changed;
      if (changed) face_glue_candidates(fb, max_angle, fresh);
    }
    std::sort(fresh.begin(), fresh.end(), before);
    std::vector<GlueCand> kept;
    kept.reserve(gc_sorted_.size());
    for (const GlueCand& c : gc_sorted_)
      if (F.faces[c.fb].front && !gc_changed_[c.fb]) kept.push_back(c);
    std::merge(kept.begin(), kept.end(), fresh.begin(), fresh.end(), std::back_inserter(cands), before);
  } else {
    for (U fb = 0; fb < F.faces.size(); ++fb)
      if (F.faces[fb].front) face_glue_candidates(fb, max_angle, cands);
    std::sort(cands.begin(), cands.end(), before);
  }
  if (incremental && gc_valid_ && opts_.verify_lookahead_cache) {  // the list made again from scratch must agree
    std::vector<GlueCand> all;
    for (U fb = 0; fb < F.faces.size(); ++fb)
      if (F.faces[fb].front) face_glue_candidates(fb, max_angle, all);
    std::sort(all.begin(), all.end(), before);
    const auto same = [](const GlueCand& a, const GlueCand& b) {
      return a.q == b.q && a.v == b.v && a.r == b.r && a.fa == b.fa && a.fb == b.fb && a.angle == b.angle;
    };
    if (all.size() != cands.size() || !std::equal(all.begin(), all.end(), cands.begin(), same))
      ++lookahead_disagreements_;
  }
  if (incremental) {
    gc_sorted_ = cands;
    gc_stamp_ = F.version_clock;
    gc_valid_ = true;
  }
  return cands;
}

bool Weaver::glue_and_advance(const GlueCand& c, std::size_t lookahead) {
  read(front_.faces[c.fa].n);
  read(front_.faces[c.fb].n);
  if (!front_.faces[c.fa].front || !front_.faces[c.fb].front) return false;
  if (!try_glue2(c.fa, c.fb, c.v, c.r)) return false;
  const std::size_t moves0 = moves_;
  advance(lookahead);
  while (front_.front_faces > 0 && moves_ - moves0 < lookahead && reseed()) advance(lookahead);
  return true;
}

void Weaver::undo_to(std::size_t moves0, std::size_t rejected0) {
  trial_moves_ += moves_ - moves0;
  front_.rollback();
  moves_ = moves0;
  rejected_ = rejected0 + 1;
  for (auto& b : buckets_) b.clear();
  std::fill(queued_level_.begin(), queued_level_.end(), kNone);
}

bool Weaver::blind_chord_pass(const std::vector<GlueCand>* front_edges) {
  // Transactional lookahead: a hex from two faces (a blind chord) is kept only if the crossings it enables
  // shrink the front below its size before the hex; otherwise everything is rolled back.
  Front& F = front_;
  const std::size_t before = F.front_faces;
  bool flat4 = true;  // no front node in fewer or more than four front faces
  for (U v = 0; v < F.nodes.size() && flat4; ++v)
    if (F.nodes[v].alive && !F.nodes[v].faces.empty() && F.nodes[v].faces.size() != 4) flat4 = false;
  // the candidates below the angle, most convex first: the caller's list filtered (glue_candidates keeps the same
  // ones in the same order: a total order on (angle step, node ids))
  std::vector<GlueCand> own;
  if (!front_edges) own = glue_candidates(opts_.blind_chord_max_angle_deg);
  const std::vector<GlueCand>& cands = front_edges ? *front_edges : own;
  // The lookahead cache (WeaveOptions::cache_lookaheads). Every pass starts from a stall state S (reseed just tried
  // every node with a 3-fan and rejected each crossing, stall_tried_) and tries the candidates in order; a candidate
  // not kept is rolled back to S, so the next pass starts from S', a stall state that differs from S only where the
  // kept hex and the crossings after it changed the front, in committed versions of nodes (Front::track_versions).
  // A lookahead L from S is a sequence of events: the glue, crossings kept, crossings rejected. Each reads the front
  // only through the nodes tracked in reads_ (their face and hex lists and the faces and hexes listed there; a
  // change to any of those bumps one of these nodes), and changes only the nodes its journal names (W). Replayed
  // from S', every event reads the same state, and so does the same, if
  //  (1) no node read or changed by the glue, the kept crossings and the rejected crossings that read W (depends) has
  //      changed since S (versions), and no two sheets were united since (the runaway guard reads sheet sizes);
  //  (2) every other crossing tried during the replay is rejected again: the replay can only try crossings at nodes
  //      with a 3-fan, which are those of S' (rejected there, stall_tried_, each with what it read) and nodes of W
  //      (whose lists are as in S by (1)); a crossing of S' that read nothing of W reads in the replay what it read
  //      in S' and is rejected again; one that read W must be one L tried as well (dependent_tries), where (1)
  //      says it reads the same.
  // Then the replay is L again: its moves, kept and rolled back, leave the front as S', and the cache replays its
  // bookkeeping (trial moves, rejections, knives prevented, the front sizes first seen at each move count). The
  // chord-length guard reads chord lengths, which are not versioned; verify_lookahead_cache checks the whole
  // argument by running every skipped lookahead (tests).
  const bool cache = lookahead_cache_on_ && stall_valid_;
  stall_nodes_ = F.nodes.size();
  if (cache) index_stall_reads();
  for (const GlueCand& c : cands) {
    if (front_edges && c.angle > opts_.blind_chord_max_angle_deg - 1e-6) continue;
    if (out_of_trials()) return false;
    const std::size_t moves0 = moves_, rejected0 = rejected_;
    // On a front with no valence-3 node (every node in four faces: polar-meshed faces around a hole with mapped
    // sides, and each layer peeled off them) nothing but a blind-chord hex can start a layer; it is kept when the
    // crossings it enables do not grow the front.
    // (a layer started so closes as a ring, which can take as many moves as the front has faces)
    const std::size_t lookahead = flat4 ? std::max(opts_.lookahead_moves, before) : opts_.lookahead_moves;
    const Lookahead* known = nullptr;
    std::vector<std::int32_t> trace;
    if (cache) {
      const auto it = lookaheads_.find((std::uint64_t{c.fa} << 32) | c.fb);
      if (it != lookaheads_.end() && lookahead_still_holds(it->second, c, lookahead, flat4)) known = &it->second;
      if (known && !opts_.verify_lookahead_cache) {
        ++lookahead_hits_;
        trial_moves_ += known->moves;
        F.knives_prevented += known->knives;
        for (std::size_t m = 1; m <= known->moves; ++m)
          if (first_front_at_.size() == moves0 + m)
            first_front_at_.push_back(static_cast<U>(static_cast<std::int64_t>(before) + known->front_delta[m - 1]));
        rejected_ = rejected0 + 1;
        for (auto& b : buckets_) b.clear();
        std::fill(queued_level_.begin(), queued_level_.end(), kNone);
        continue;
      }
      reads_.clear();
      tried_.clear();
      kept_tries_.clear();
      scan_max_ = 0;
      track_reads_ = true;
      front_trace_ = &trace;
    }
    const std::size_t knives0 = F.knives_prevented;
    F.begin();
    const bool kept = glue_and_advance(c, lookahead) &&
                      (F.front_faces < before || (flat4 && F.front_faces <= before && moves_ > moves0 + 1));
    track_reads_ = false;
    front_trace_ = nullptr;
    if (known) {  // verify_lookahead_cache
      if (kept || moves_ - moves0 != known->moves) ++lookahead_disagreements_;
      else ++lookahead_hits_;
    }
    if (kept) {
      F.commit();
      log::debug("weave", "blind chord hex at edge n{}-n{} kept: front {} -> {}", c.v, c.r, before, F.front_faces);
      return true;
    }
    log::debug("weave", "blind chord hex at edge n{}-n{} ({:.1f} deg) not kept: front {} -> {}", c.v, c.r, c.angle,
               before, F.front_faces);
    if (cache && !F.journal_unites_sheets()) {  // a union of two sheets changes the runaway guard's bounds
      for (auto& t : trace) t -= static_cast<std::int32_t>(before);
      remember_lookahead(c, lookahead, flat4, moves_ - moves0, F.knives_prevented - knives0, std::move(trace));
    }
    undo_to(moves0, rejected0);
  }
  if (F.front_faces <= opts_.closure_max_front) {
    budget_ = opts_.closure_budget;
    if (closure_search(opts_.closure_depth)) {
      ++closures_;
      return true;
    }
    if (budget_ == 0) ++closure_budget_hits_;
  }
  return false;
}

U Weaver::new_mark_epoch() {
  if (mark_.size() < front_.nodes.size()) mark_.resize(front_.nodes.size() + front_.nodes.size() / 2 + 64, 0);
  if (++mark_epoch_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    mark_epoch_ = 1;
  }
  return mark_epoch_;
}

bool Weaver::lookahead_still_holds(const Lookahead& e, const GlueCand& c, std::size_t lookahead, bool flat4) {
  // conditions (1) and (2) of blind_chord_pass
  const Front& F = front_;
  if (e.v != c.v || e.r != c.r || e.lookahead != lookahead || e.flat4 != flat4 ||
      e.sheet_unions != F.committed_sheet_unions)
    return false;
  for (U x : e.depends)
    if (F.version_of(x) > e.stamp) return false;
  const U ep = new_mark_epoch();
  for (U x : e.writes) mark_[x] = ep;
  // the stall state's rejected crossings that read a node L changed (stall_by_node_: per node, the crossings whose
  // reads include it)
  for (U x : e.writes) {
    if (x + 1 >= stall_by_node_start_.size()) continue;
    for (std::uint32_t k = stall_by_node_start_[x]; k < stall_by_node_start_[x + 1]; ++k) {
      const U y = stall_tried_[stall_by_node_[k]].node;
      if (e.scan_max != kNone && y > e.scan_max) continue;  // the replay's reseeds stop before it
      if (y < mark_.size() && mark_[y] == ep) continue;      // changed by L: tried in the replay as in L
      if (!std::binary_search(e.dependent_tries.begin(), e.dependent_tries.end(), y)) return false;
    }
  }
  return true;
}

void Weaver::index_stall_reads() {
  // per node, the rejected crossings of the stall state whose reads include it (each crossing once per node)
  const std::size_t n = front_.nodes.size();
  stall_by_node_start_.assign(n + 2, 0);
  std::vector<std::pair<U, std::uint32_t>> pairs;
  for (std::uint32_t t = 0; t < stall_tried_.size(); ++t) {
    const U ep_t = new_mark_epoch();
    for (std::uint32_t i = stall_tried_[t].begin; i < stall_tried_[t].end; ++i) {
      const U x = stall_reads_[i];
      if (x >= n || mark_[x] == ep_t) continue;
      mark_[x] = ep_t;
      pairs.push_back({x, t});
    }
  }
  for (const auto& [x, t] : pairs) ++stall_by_node_start_[x + 1];
  for (std::size_t i = 1; i < stall_by_node_start_.size(); ++i) stall_by_node_start_[i] += stall_by_node_start_[i - 1];
  stall_by_node_.assign(pairs.size(), 0);
  std::vector<std::uint32_t> fill(stall_by_node_start_.begin(), stall_by_node_start_.end() - 1);
  for (const auto& [x, t] : pairs) stall_by_node_[fill[x]++] = t;
}

void Weaver::remember_lookahead(const GlueCand& c, std::size_t lookahead, bool flat4, std::size_t moves,
                                std::size_t knives, std::vector<std::int32_t>&& front_delta) {
  // called before the rollback: the journal of the candidate's transaction is what it changed (W). Nodes made by
  // the lookahead are left out (they are made again, with other ids, by a replay; ids only compare as newer).
  const Front& F = front_;
  const std::size_t old_nodes = stall_nodes_;
  Lookahead e;
  e.stamp = F.version_clock;
  e.sheet_unions = F.committed_sheet_unions;
  e.lookahead = lookahead;
  e.flat4 = flat4;
  e.moves = moves;
  e.knives = knives;
  e.v = c.v;
  e.r = c.r;
  e.front_delta = std::move(front_delta);
  std::vector<U> w;
  F.journal_nodes(w);
  U ep = new_mark_epoch();
  for (U x : w)
    if (x < old_nodes && mark_[x] != ep) {
      mark_[x] = ep;
      e.writes.push_back(x);
    }
  // reads of the rejected crossings that did not read W are not dependencies; the rest are
  std::vector<char> own(reads_.size(), 0);
  for (const Tried& t : tried_) {
    bool reads_w = false;
    for (std::uint32_t i = t.begin; i < t.end && !reads_w; ++i) reads_w = reads_[i] < mark_.size() && mark_[reads_[i]] == ep;
    if (reads_w) {
      if (t.node < old_nodes) e.dependent_tries.push_back(t.node);
    } else {
      std::fill(own.begin() + t.begin, own.begin() + t.end, 1);
    }
  }
  for (U y : kept_tries_)
    if (y < old_nodes) e.dependent_tries.push_back(y);
  e.scan_max = scan_max_;
  std::sort(e.dependent_tries.begin(), e.dependent_tries.end());
  e.dependent_tries.erase(std::unique(e.dependent_tries.begin(), e.dependent_tries.end()), e.dependent_tries.end());
  const U ep2 = new_mark_epoch();
  for (U x : e.writes) {
    mark_[x] = ep2;
    e.depends.push_back(x);
  }
  for (std::size_t i = 0; i < reads_.size(); ++i) {
    const U x = reads_[i];
    if (!own[i] && x < old_nodes && mark_[x] != ep2) {
      mark_[x] = ep2;
      e.depends.push_back(x);
    }
  }
  lookaheads_[(std::uint64_t{c.fa} << 32) | c.fb] = std::move(e);
}

bool Weaver::closure_search(int depth) {
  // Bounded depth-first search for a sequence of blind-chord hexes (each followed by the greedy crossings it
  // enables) that closes a small stalled front. Every branch is a transaction; only a closing branch is kept.
  Front& F = front_;
  if (F.front_faces == 0) return true;
  if (depth == 0) return false;
  const std::size_t before = F.front_faces;
  for (const GlueCand& c : glue_candidates(360.0)) {
    if (budget_ == 0 || out_of_trials() || check_clock()) return false;
    --budget_;
    const std::size_t moves0 = moves_, rejected0 = rejected_;
    F.begin();
    if (glue_and_advance(c, opts_.lookahead_moves) && F.front_faces <= before + 4 && closure_search(depth - 1)) {
      F.commit();
      return true;
    }
    undo_to(moves0, rejected0);
  }
  return false;
}

bool Weaver::relaxed_seed() {
  // Last resort when nothing else applies (and on surfaces without geometric corners, such as a sphere): one
  // crossing that Rule 1 forbids, at the valence-3 front node whose bare-bare edges are the most corner-like
  // (smallest largest dihedral angle, in 1/16 degree, ties by id): angles only, so frame-free.
  Front& F = front_;
  std::vector<std::pair<long, U>> seeds;
  for (U v = 0; v < F.num_surface_nodes; ++v) {
    std::array<U, 3> fan;
    if (!F.nodes[v].alive || F.nodes[v].faces.size() < 3 || !find_fan3(v, fan)) continue;
    double worst = 0;
    bool bare_pair = false;
    for (int i = 0; i < 3; ++i) {
      const FaceRec& r = F.faces[fan[i]];
      const FaceRec& o = F.faces[fan[(i + 1) % 3]];
      if (r.hex_in != kNone || o.hex_in != kNone || r.quad == kNone || o.quad == kNone) continue;
      bare_pair = true;
      int k = F.index_in(fan[i], v);
      // fan[i+1] follows fan[i] across the edge (prev(fan[i]), v): slot k-1 of fan[i]
      worst = std::max(worst, dihedral_[r.quad][(k + 3) % 4]);
    }
    if (bare_pair) seeds.push_back({std::lround(worst * 16.0), v});
  }
  std::sort(seeds.begin(), seeds.end());
  for (auto [a, v] : seeds) {
    std::array<U, 3> fan;
    if (!find_fan3(v, fan)) continue;
    relax_rule1_ = true;
    bool ok = try_cross(v, fan);
    relax_rule1_ = false;
    if (ok) {
      log::debug("weave", "crossing at n{} without a geometric corner (Rule 1 relaxed)", v);
      ++relaxed_seeds_;
      return true;
    }
  }
  return false;
}

}  // namespace hexloom::weave::detail

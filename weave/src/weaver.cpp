/// @file weaver.cpp
/// Whisker weaving moves, Tautges, Blacker & Mitchell 1996: step 2 (find three pairwise adjacent chords),
/// step 3 (cross them into a whisker hex), step 4 (repeated STC edges: seam, or roll the hex back), Rule 1
/// and Rule 2, and blind chords (a hex from two faces).
#include "weaver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/weave/corner_marks.hpp"
#include "keys.hpp"

namespace hexloom::weave::detail {

namespace {
bool reject(const char* why) {
  log::debug("weave", "move rejected: {}", why);
  return false;
}
int axis_between(int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (hexdesc::node_param[a][k] != hexdesc::node_param[b][k]) return k;
  return -1;
}
}  // namespace

Weaver::Weaver(const QuadMesh& surface, const WeaveOptions& opts) : surface_(surface), opts_(opts) {
  std::vector<std::array<LoopId, 2>> loop_of;
  auto loops = surface_loops(surface, loop_of);
  Front& F = front_;
  F.corner = corner_marks(surface, opts.corner_angle_deg);
  dihedral_ = dihedral_angles(surface);
  F.num_surface_nodes = surface.num_nodes();
  F.nodes.resize(surface.num_nodes());
  for (NodeId n : id_range<NodeId>(surface.num_nodes())) F.nodes[n.idx()].pos = surface.position(n);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    F.sheets.make();
    F.sheets.size.back() = static_cast<U>(loops[l].steps.size());  // union weight: loop faces of the sheet
  }
  F.faces.reserve(surface.num_quads() * 4);
  for (QuadId q : id_range<QuadId>(surface.num_quads())) {
    FaceRec r;
    const Quad& qn = surface.quad(q);
    for (int k = 0; k < 4; ++k) r.n[k] = qn[k].v;
    r.sheet = {static_cast<U>(loop_of[q.idx()][0].idx()), static_cast<U>(loop_of[q.idx()][1].idx())};
    r.chord = F.chords.make();
    r.quad = static_cast<U>(q.idx());
    F.faces.push_back(r);
    for (U v : r.n) F.nodes[v].faces.push_back(static_cast<U>(q.idx()));
  }
  F.front_faces = surface.num_quads();
  first_front_at_.push_back(static_cast<U>(F.front_faces));
  // versions are kept from the first stall on (run()): nothing before it reads them, so a weave that never stalls
  // (every mapped block) pays nothing for them
  lookahead_cache_on_ = opts.cache_lookaheads && !opts.form_knives && !opts.check_invariants;
  max_trial_moves_ = opts.max_trial_moves;
  if (max_trial_moves_ == 0)
    max_trial_moves_ = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::min(
               opts.move_budget_scale * (20000.0 + 100.0 * static_cast<double>(surface.num_quads())), 1e15)));
  if (opts.max_moves) {
    max_moves_ = opts.max_moves;
    max_moves_given_ = true;
  } else {
    // runaway guard: 8 x the hex count the enclosed volume suggests at the surface's mean quad size
    double vol = 0, area = 0;
    for (QuadId q : id_range<QuadId>(surface.num_quads())) {
      const Quad& n = surface.quad(q);
      Vec3 a = surface.position(n[0]), b = surface.position(n[1]), c = surface.position(n[2]),
           d = surface.position(n[3]);
      vol += (dot(a, cross(b, c)) + dot(a, cross(c, d))) / 6.0;
      area += 0.5 * norm(cross(c - a, d - b));
    }
    double h = std::sqrt(area / std::max<double>(1.0, static_cast<double>(surface.num_quads())));
    double est = h > 0 ? std::abs(vol) / (h * h * h) : 0.0;
    max_moves_ = std::min<std::size_t>(50 * surface.num_quads() + 1000, static_cast<std::size_t>(8.0 * est) + 1000);
    if (opts.move_budget_scale != 1.0)
      max_moves_ = std::max<std::size_t>(
          1, static_cast<std::size_t>(std::min(opts.move_budget_scale * static_cast<double>(max_moves_), 1e15)));
    // capacity for the expected weave (flat arrays, no reallocation in the hot path on blocks)
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(1.05 * est) + 16, max_moves_);
    F.hexes.reserve(n);
    F.hex_dead.reserve(n);
    F.nodes.reserve(surface.num_nodes() + n);
    F.faces.reserve(surface.num_quads() + 3 * n);
  }
}

U Weaver::level_of(const std::array<U, 3>& fan) const {
  U l = 0;
  for (U f : fan) {
    U h = front_.faces[f].hex_in;
    if (h != kNone) l = std::max(l, front_.hexes[h].level);
  }
  return l + 1;
}

U Weaver::queue_level(const std::array<U, 3>& fan) const { return opts_.layer_order ? level_of(fan) : 1; }

void Weaver::enqueue(U v) {
  std::array<U, 3> fan;
  if (!front_.nodes[v].alive || !find_fan3(v, fan)) return;
  U l = queue_level(fan);
  if (v >= queued_level_.size()) queued_level_.resize(front_.nodes.size(), kNone);
  if (queued_level_[v] == l) return;  // already waiting in that bucket
  queued_level_[v] = l;
  if (l >= buckets_.size()) buckets_.resize(l + 1);
  buckets_[l].push_back(v);
  if (l < cur_level_) cur_level_ = l;
}

bool Weaver::pop(U& v) {
  while (cur_level_ < buckets_.size()) {
    auto& b = buckets_[cur_level_];
    if (b.empty()) {
      ++cur_level_;
      continue;
    }
    if (opts_.layer_order) {
      v = b.front();
      b.pop_front();
    } else {  // depth first: the newest candidate (fronts run ahead and meet out of step)
      v = b.back();
      b.pop_back();
    }
    if (v >= front_.nodes.size()) continue;  // created by a move that was rolled back
    if (v < queued_level_.size() && queued_level_[v] == cur_level_) queued_level_[v] = kNone;
    return true;
  }
  return false;
}

bool Weaver::find_fan3(U v, std::array<U, 3>& fan) const {
  // A 3-fan at v: faces fa, fb, fc with prev(fa) = next(fb), prev(fb) = next(fc), prev(fc) = next(fa).
  // On a manifold node that is the whole fan (valence 3); on a pinched node it is one of its fans.
  const Front& F = front_;
  const auto& L = F.nodes[v].faces;
  const std::size_t k = L.size();
  if (k < 3 || k > 16) return false;
  std::array<U, 16> nx, pv;
  for (std::size_t i = 0; i < k; ++i) {
    const auto& n = F.faces[L[i]].n;
    int j = n[0] == v ? 0 : n[1] == v ? 1 : n[2] == v ? 2 : 3;
    nx[i] = n[(j + 1) & 3];
    pv[i] = n[(j + 3) & 3];
  }
  auto with_next = [&](U x) {
    std::size_t found = k;
    for (std::size_t i = 0; i < k; ++i)
      if (nx[i] == x) {
        if (found != k) return k + 1;  // non-manifold edge
        found = i;
      }
    return found;
  };
  for (std::size_t a = 0; a < k; ++a) {
    std::size_t b = with_next(pv[a]);
    if (b >= k) continue;
    std::size_t c = with_next(pv[b]);
    if (c >= k || pv[c] != nx[a] || a == b || b == c || a == c) continue;
    fan = {L[a], L[b], L[c]};
    return true;
  }
  return false;
}

bool Weaver::rule1_ok(U f, U g, U a, U b) const {
  const Front& F = front_;
  const FaceRec& rf = F.faces[f];
  const FaceRec& rg = F.faces[g];
  if (relax_rule1_ || rf.quad == kNone || rg.quad == kNone || rf.hex_in != kNone || rg.hex_in != kNone) return true;
  // both bare: the surface edge (a,b) must carry a corner mark
  for (int k = 0; k < 4; ++k) {
    U x = rf.n[k], y = rf.n[(k + 1) % 4];
    if ((x == a && y == b) || (x == b && y == a)) return F.corner[rf.quad][k];
  }
  return false;
}

bool Weaver::chord_too_long(U f) const {
  // A chord is a column of hexes between two faces of its sheets' loops; a column longer than the longer loop of
  // its two sheets only arises when the weave spirals without closing (a runaway), never on blocks.
  const Front& F = front_;
  const FaceRec& r = F.faces[f];
  U len = F.chords.size[F.chords.find(r.chord)];
  U bound = std::max(F.sheets.size[F.sheets.find(r.sheet[0])], F.sheets.size[F.sheets.find(r.sheet[1])]) + 2;
  return len + 1 > bound;
}

U Weaver::find_partner(U f) const {
  const Front& F = front_;
  const auto& n = F.faces[f].n;
  read(n);
  for (int i = 0; i < 4; ++i) {
    U u = n[i], a = n[(i + 3) % 4], b = n[(i + 1) % 4];
    for (U g : F.nodes[u].faces) {
      if (g == f) continue;
      int j = F.index_in(g, u);
      const auto& m = F.faces[g].n;
      if (m[(j + 3) % 4] == b && m[(j + 1) % 4] == a) return g;
    }
  }
  return kNone;
}

bool Weaver::node_manifold(U y) {
  Front& F = front_;
  // every front edge at y: used once in each direction; unite the sheets of the two uses
  read(y);
  const auto& L = F.nodes[y].faces;
  for (std::size_t i = 0; i < L.size(); ++i) {
    U f = L[i];
    int k = F.index_in(f, y);
    U nx = F.faces[f].n[(k + 1) % 4], pv = F.faces[f].n[(k + 3) % 4];
    if (nx == y || pv == y) return reject("manifold: self edge");
    int out = 0, in = 0;
    for (U g : L) {
      int j = F.index_in(g, y);
      if (F.faces[g].n[(j + 1) % 4] == nx) ++out;
      if (F.faces[g].n[(j + 3) % 4] == nx) {
        ++in;
        F.unite_sheets(F.edge_sheet(f, y, nx), F.edge_sheet(g, y, nx));
      }
    }
    if (out != 1 || in != 1) {
      log::debug("weave", "node n{}: edge n{}-n{} used {} out / {} in; faces at node: {}", y, y, nx, out, in, L.size());
      return reject("manifold: edge use count");
    }
  }
  return true;
}

bool Weaver::merge(U x, U y) {
  Front& F = front_;
  if (x == y) return true;
  read(x);
  read(y);
  const std::size_t ns = F.num_surface_nodes;
  if (x < ns && y < ns) return reject("merge: two surface nodes");  // two surface nodes are distinct nodes of the mesh
  U keep = (x < ns || (y >= ns && x < y)) ? x : y;
  U drop = keep == x ? y : x;
  // A front face with both nodes, at opposite corners, would fold onto itself along its other diagonal: the
  // two sheetchords of its chord become adjacent. With knife formation on (and that chord crossing itself, as
  // in the paper) the face is collapsed and the hex behind it left as a knife; otherwise the move is refused.
  U fold = kNone;
  for (U g : F.nodes[drop].faces) {
    int kd = F.index_in(g, drop);
    int kk = F.index_in(g, keep);
    if (kk < 0) continue;
    const FaceRec& r = F.faces[g];
    const bool opposite = (kd + 2) % 4 == kk;
    if (opposite && fold == kNone && opts_.form_knives && r.hex_in != kNone && !F.is_knife(r.hex_in) &&
        F.sheets.find(r.sheet[0]) == F.sheets.find(r.sheet[1])) {
      fold = g;
      continue;
    }
    if (opposite) ++F.knives_prevented;  // the face would fold onto itself: a knife
    return reject("merge: nodes on one face");
  }
  for (U a : F.nodes[keep].hexes)  // a hex would repeat a node (only the knife may)
    if (!F.hex_dead[a] && (fold == kNone || a != F.faces[fold].hex_in) &&
        std::find(F.nodes[drop].hexes.begin(), F.nodes[drop].hexes.end(), a) != F.nodes[drop].hexes.end())
      return reject("merge: nodes share a hex");
  if (fold != kNone) {
    const auto n = F.faces[fold].n;
    log::debug("weave", "knife: face f{} folds onto itself (n{} = n{})", fold, drop, keep);
    F.leave_front(fold);
    ++F.counters.knives;
    for (U v : n)
      if (v != drop) {
        check_nodes_.push_back(v);
        for (U g : F.nodes[v].faces) seam_q_.push_back(g);  // the folded face's neighbours now share an edge
      }
  }
  F.merge_node(drop, keep);
  merged_keep_.push_back(keep);
  return true;
}

bool Weaver::meets_properly(U h) const {
  const Front& F = front_;
  // knives (only with form_knives) are degenerate by construction and resolved after the weave
  const bool knives = opts_.form_knives;
  if (knives && F.is_knife(h)) return true;
  // every hex sharing a node with h, once (a stamp per hex instead of sorting: the answer does not depend on the
  // order in which they are tested)
  if (contact_stamp_.size() < F.hexes.size()) contact_stamp_.resize(F.hexes.size() + F.hexes.size() / 2 + 64, 0);
  if (++contact_epoch_ == 0) {  // wrapped: clear the stamps
    std::fill(contact_stamp_.begin(), contact_stamp_.end(), 0);
    contact_epoch_ = 1;
  }
  const auto& hn = F.hexes[h].n;
  read(hn);
  for (U v : hn)
    for (U g : F.nodes[v].hexes) {
      if (g == h || contact_stamp_[g] == contact_epoch_) continue;
      contact_stamp_[g] = contact_epoch_;
      if (F.hex_dead[g] || (knives && F.is_knife(g))) continue;
      if (!hexes_meet_properly(hn, F.hexes[g].n)) return false;
    }
  return true;
}

bool Weaver::move_meets_properly(std::initializer_list<U> moved) const {
  if (!opts_.check_hex_contacts) return true;
  for (U h : moved)
    if (h != kNone && !meets_properly(h)) return reject("contact: the new hex meets another improperly");
  for (U v : merged_keep_)
    for (U g : front_.nodes[v].hexes)
      if (!front_.hex_dead[g] && std::find(moved.begin(), moved.end(), g) == moved.end() && !meets_properly(g))
        return reject("contact: a merged node's hexes meet improperly");
  return true;
}

bool Weaver::settle_move(bool ok, std::initializer_list<U> moved) {
  Front& F = front_;
  if (!ok || !seam_cascade() || !move_meets_properly(moved) || (opts_.check_invariants && !F.verify().empty())) {
    if (track_reads_) F.journal_nodes(reads_);  // what the try changed counts as read
    F.rollback();
    seam_q_.clear();
    ++rejected_;
    return false;
  }
  finish_move();
  return true;
}


bool Weaver::seam(U f, U g) {
  Front& F = front_;
  const FaceRec& rf = F.faces[f];
  const FaceRec& rg = F.faces[g];
  U A = rf.hex_in, B = rg.hex_in;
  read(rf.n);
  read(rg.n);
  if (A != kNone) read(F.hexes[A].n);
  if (B != kNone) read(F.hexes[B].n);
  if (A != kNone && B != kNone && (A == B || F.hexes_adjacent(A, B))) return reject("seam: hexes would share two faces");  // two hexes, two faces
  if (A == kNone && B == kNone) return reject("seam: two surface quads");  // two surface quads cannot be one face
  int shared = 0;
  U x = kNone, y = kNone;
  for (U v : rf.n)
    if (F.index_in(g, v) >= 0) ++shared; else x = v;
  for (U v : rg.n)
    if (F.index_in(f, v) < 0) y = v;
  if (shared < 3) return reject("seam: <3 shared");
  if (shared == 3 && !merge(x, y)) return false;
  // orientation: f and g must now be the same quad, reversed
  {
    int j = F.index_in(g, F.faces[f].n[0]);
    for (int k = 0; k < 4; ++k)
      if (F.faces[g].n[(j + 4 - k) % 4] != F.faces[f].n[k]) return reject("seam: orientation");
  }
  std::vector<U>& around = around_scratch_;
  around.clear();
  for (U v : F.faces[f].n)
    for (U h : F.nodes[v].faces)
      if (h != f && h != g) around.push_back(h);
  F.leave_front(f);
  F.leave_front(g);
  F.set_twin(f, g);
  F.set_twin(g, f);
  F.unite_chords(F.faces[f].chord, F.faces[g].chord);
  for (int k = 0; k < 4; ++k)
    F.unite_sheets(F.faces[f].sheet[k % 2], F.edge_sheet(g, F.faces[f].n[k], F.faces[f].n[(k + 1) % 4]));
  ++F.counters.seams;
  for (U v : F.faces[f].n) check_nodes_.push_back(v);
  for (U h : around) seam_q_.push_back(h);
  return true;
}

U Weaver::find_interior_partner(U f) const {
  // A repeated STC edge whose other STC edge is not a whisker: an interior face sharing two consecutive edges
  // with the front face f (the seed paper's removed-hex seam case).
  const Front& F = front_;
  const auto& n = F.faces[f].n;
  read(n);
  for (int i = 0; i < 4; ++i) {
    U u = n[i], a = n[(i + 3) % 4], b = n[(i + 1) % 4];
    for (U h : F.nodes[u].hexes) {
      if (F.hex_dead[h]) continue;
      const auto& hn = F.hexes[h].n;
      if (std::find(hn.begin(), hn.end(), a) == hn.end() || std::find(hn.begin(), hn.end(), b) == hn.end()) continue;
      read(hn);  // the fields of its faces are read below
      for (U e : F.hexes[h].face) {
        if (e == f || F.faces[e].front) continue;
        int j = F.index_in(e, u);
        if (j < 0) continue;
        const auto& m = F.faces[e].n;
        U p = m[(j + 3) % 4], q = m[(j + 1) % 4];
        if ((p == a && q == b) || (p == b && q == a)) return e;
      }
    }
  }
  return kNone;
}

bool Weaver::remove_in_front(U e, U keep, std::vector<U>& returned) {
  // The seed's removed-hex seam takes hexes back "from the chord through the edge until the edge is on the
  // meshing front". Here one hex: the one glued on e, when nothing else was built or seamed on it. (Columns of
  // several hexes were tried: on the whole paved sphere r 2 at size 0.35 they were taken, up to 3 hexes, and the
  // result had a face pair sharing two edges and 4 hex pairs meeting improperly that the move checks missed.)
  Front& F = front_;
  const U h = F.faces[e].hex_out;
  if (h == kNone || F.hex_dead[h]) return false;
  read(F.hexes[h].n);
  if (h == keep || F.is_knife(h)) return reject("removed-hex seam: the hex is the new whisker's or a knife");
  if (!F.removable(h)) return reject("removed-hex seam: the hex has others built or seamed on it");
  // the faces it was glued on come back to the front: they are checked like new whiskers
  for (U g : F.hexes[h].face)
    if (F.faces[g].hex_in != h && g != e) returned.push_back(g);
  F.remove_hex(h);
  return true;
}

bool Weaver::seam_cascade() {
  std::vector<U>& seen = seen_scratch_;
  seen.clear();
  while (!seam_q_.empty()) {
    U f = seam_q_.back();
    seam_q_.pop_back();
    if (!front_.faces[f].front) continue;
    if (f >= first_new_face_) seen.push_back(f);  // whiskers made by this move
    U g = find_partner(f);
    if (g == kNone) continue;
    if (!seam(f, g)) return false;
  }
  // removed-hex seams: a front face repeating two edges of an interior face e; take back the hex in front of e
  // (when nothing was built on it) so that e is a whisker again, then seam normally; repeat until stable.
  for (std::size_t i = 0; i < seen.size(); ++i) {
    U f = seen[i];
    if (!front_.faces[f].front) continue;
    U e = find_interior_partner(f);
    if (e == kNone) continue;
    U h = front_.faces[e].hex_out;
    if (h == kNone) log::debug("weave", "removed-hex seam: interior face f{} is a seam (twin f{}), not a glued face", e, front_.faces[e].twin);
    std::vector<U> returned;
    if (!opts_.removed_hex_seams || h == kNone || !remove_in_front(e, front_.faces[f].hex_in, returned))
      return reject("repeated STC edge with an interior face (removed-hex seam not possible)");
    ++front_.counters.removed_hex_seams;
    seen.insert(seen.end(), returned.begin(), returned.end());
    seam_q_.insert(seam_q_.end(), returned.begin(), returned.end());
    if (!seam(f, e)) return false;
    while (!seam_q_.empty()) {
      U g = seam_q_.back();
      seam_q_.pop_back();
      if (!front_.faces[g].front) continue;
      if (g >= first_new_face_) seen.push_back(g);
      U p = find_partner(g);
      if (p != kNone && !seam(g, p)) return false;
    }
  }
  // after all forced seams: the front must be a manifold surface again around every node they touched
  for (U v : check_nodes_) {
    read(v);
    if (!front_.nodes[v].alive) continue;
    if (!node_manifold(v)) return false;
    // a priori prevention of folds: an interior node gathering many front faces becomes a hub that no
    // crossing can resolve (the progress report's "resolve by preventing formation")
    if (v >= front_.num_surface_nodes && front_.nodes[v].faces.size() > opts_.max_front_valence)
      return reject("fold: front valence too high");
  }
  return true;
}

bool Weaver::try_cross(U v, const std::array<U, 3>& fan) {
  if (!track_reads_) return try_cross_impl(v, fan);
  // tracked: the crossing's reads (its fan first: the checks before the transaction read only those faces), and
  // when it is rejected, which reads were its own
  const auto begin = static_cast<std::uint32_t>(reads_.size());
  read(v);
  for (U f : fan) read(front_.faces[f].n);
  const bool ok = try_cross_impl(v, fan);
  if (!ok) tried_.push_back({v, begin, static_cast<std::uint32_t>(reads_.size())});
  else kept_tries_.push_back(v);
  return ok;
}

bool Weaver::try_cross_impl(U v, const std::array<U, 3>& fan) {
  Front& F = front_;
  U fa = fan[0], fb = fan[1], fc = fan[2];
  int ka = F.index_in(fa, v), kb = F.index_in(fb, v), kc = F.index_in(fc, v);
  const auto& na = F.faces[fa].n;
  const auto& nb = F.faces[fb].n;
  const auto& nc = F.faces[fc].n;
  U p = na[(ka + 1) % 4], q = na[(ka + 2) % 4], r = na[(ka + 3) % 4];
  U s = nb[(kb + 2) % 4], t = nb[(kb + 3) % 4];
  U u = nc[(kc + 2) % 4];
  std::array<U, 7> all{v, p, q, r, s, t, u};
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < i; ++j)
      if (all[i] == all[j]) return false;
  std::array<U, 3> hin{F.faces[fa].hex_in, F.faces[fb].hex_in, F.faces[fc].hex_in};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      if (hin[i] != kNone && hin[i] == hin[j]) return false;
  if (!rule1_ok(fa, fb, v, r) || !rule1_ok(fb, fc, v, t) || !rule1_ok(fc, fa, v, p)) return false;
  for (U f : fan)
    if (chord_too_long(f)) return reject("runaway: chord longer than the loops of its sheets");
  F.begin();
  first_new_face_ = static_cast<U>(F.faces.size());
  const Vec3 pw = (F.nodes[q].pos + F.nodes[s].pos + F.nodes[u].pos - F.nodes[v].pos) * 0.5;
  U w = F.new_node(pw);
  HexRec h;
  h.n = {v, r, q, p, t, s, w, u};
  h.level = level_of(fan);
  h.sheet = {F.edge_sheet(fa, v, r), F.edge_sheet(fa, v, p), F.edge_sheet(fb, v, t)};
  F.unite_sheets(h.sheet[0], F.edge_sheet(fb, v, r));
  F.unite_sheets(h.sheet[1], F.edge_sheet(fc, v, p));
  F.unite_sheets(h.sheet[2], F.edge_sheet(fc, v, t));
  h.face[4] = fa;
  h.face[0] = fb;
  h.face[3] = fc;
  U hid = static_cast<U>(F.hexes.size());
  const std::array<std::pair<int, U>, 3> fresh{{{1, F.faces[fc].chord}, {2, F.faces[fb].chord}, {5, F.faces[fa].chord}}};
  for (auto [slot, chord] : fresh) {
    const auto& L = hexdesc::face_nodes[slot];
    std::array<int, 4> loc{L[0], L[3], L[2], L[1]};
    std::array<U, 4> g{h.n[loc[0]], h.n[loc[1]], h.n[loc[2]], h.n[loc[3]]};
    std::array<U, 2> sh{h.sheet[axis_between(loc[0], loc[1])], h.sheet[axis_between(loc[1], loc[2])]};
    h.face[slot] = F.new_face(g, sh, chord, hid);
  }
  F.new_hex(h);
  for (U f : fan) {
    F.leave_front(f);
    F.set_hex_out(f, hid);
  }
  ++F.counters.crossings;
  seam_q_.clear();
  merged_keep_.clear();
  check_nodes_.clear();
  for (int slot : {1, 2, 5}) seam_q_.push_back(h.face[slot]);
  if (!settle_move(true, {hid})) {
    log::debug("weave", "crossing at n{} (faces f{} f{} f{}) rolled back at move {}", v, fa, fb, fc, moves_);
    return false;
  }
  return true;
}

bool Weaver::try_glue2(U fa, U fb, U v, U r) {
  Front& F = front_;
  // fa = (v, p, q, r) has r -> v ; fb = (v, r, s, t) has v -> r
  int ka = F.index_in(fa, v), kb = F.index_in(fb, v);
  const auto& na = F.faces[fa].n;
  const auto& nb = F.faces[fb].n;
  if (na[(ka + 3) % 4] != r || nb[(kb + 1) % 4] != r) return reject("blind chord: faces not around the edge");
  U p = na[(ka + 1) % 4], q = na[(ka + 2) % 4];
  U s = nb[(kb + 2) % 4], t = nb[(kb + 3) % 4];
  std::array<U, 6> all{v, p, q, r, s, t};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j)
      if (all[i] == all[j]) return reject("blind chord: the two faces share more than the edge");
  U ha = F.faces[fa].hex_in, hb = F.faces[fb].hex_in;
  if (ha != kNone && ha == hb) return reject("blind chord: both faces are on one hex");
  if (!rule1_ok(fa, fb, v, r)) return reject("blind chord: Rule 1 (two bare whiskers away from a corner)");
  F.begin();
  first_new_face_ = static_cast<U>(F.faces.size());
  const Vec3 pu = F.nodes[p].pos + F.nodes[t].pos - F.nodes[v].pos;
  const Vec3 pw = F.nodes[q].pos + F.nodes[s].pos - F.nodes[r].pos;
  U w = F.new_node(pw);
  U u = F.new_node(pu);
  HexRec h;
  h.n = {v, r, q, p, t, s, w, u};
  h.level = level_of({fa, fb, fb});
  h.sheet = {F.edge_sheet(fa, v, r), F.edge_sheet(fa, v, p), F.edge_sheet(fb, v, t)};
  F.unite_sheets(h.sheet[0], F.edge_sheet(fb, v, r));
  h.face[4] = fa;
  h.face[0] = fb;
  U hid = static_cast<U>(F.hexes.size());
  U blind = F.new_chord();
  const std::array<std::pair<int, U>, 4> fresh{
      {{1, blind}, {3, blind}, {2, F.faces[fb].chord}, {5, F.faces[fa].chord}}};
  for (auto [slot, chord] : fresh) {
    const auto& L = hexdesc::face_nodes[slot];
    std::array<int, 4> loc{L[0], L[3], L[2], L[1]};
    std::array<U, 4> g{h.n[loc[0]], h.n[loc[1]], h.n[loc[2]], h.n[loc[3]]};
    std::array<U, 2> sh{h.sheet[axis_between(loc[0], loc[1])], h.sheet[axis_between(loc[1], loc[2])]};
    h.face[slot] = F.new_face(g, sh, chord, hid);
  }
  F.new_hex(h);
  for (U f : {fa, fb}) {
    F.leave_front(f);
    F.set_hex_out(f, hid);
  }
  ++F.counters.blind_hexes;
  seam_q_.clear();
  merged_keep_.clear();
  check_nodes_.clear();
  for (int slot : {1, 2, 3, 5}) seam_q_.push_back(h.face[slot]);
  return settle_move(true, {hid});
}

U Weaver::surface_face_at(U h, U a, U b) const {
  const Front& F = front_;
  for (U f : F.hexes[h].face) {
    const FaceRec& r = F.faces[f];
    if (r.quad == kNone) continue;
    for (int k = 0; k < 4; ++k)
      if ((r.n[k] == a && r.n[(k + 1) % 4] == b) || (r.n[k] == b && r.n[(k + 1) % 4] == a)) return f;
  }
  return kNone;
}

bool Weaver::sheet_merge_candidate(U c, int k, U d) const {
  // The paper's sheet-merge criteria (section 4): two hexes share an edge; one face of each at that edge is on
  // the geometric boundary and the two are nearly co-planar; the two other faces at the edge, one per hex (here
  // the two front faces c and d), do not have the same two sheets. Then c and d are seamed, merging the sheets.
  const Front& F = front_;
  const FaceRec& rc = F.faces[c];
  U e0 = rc.n[k], e1 = rc.n[(k + 1) % 4];
  const FaceRec& rd = F.faces[d];
  U A = rc.hex_in, B = rd.hex_in;
  if (A == kNone || B == kNone || A == B || F.hexes_adjacent(A, B)) return false;
  U a = surface_face_at(A, e0, e1), b = surface_face_at(B, e0, e1);
  if (a == kNone || b == kNone || a == b) return false;
  const U qa = F.faces[a].quad;
  int slot = -1;
  for (int j = 0; j < 4; ++j) {
    U x = F.faces[a].n[j], y = F.faces[a].n[(j + 1) % 4];
    if ((x == e0 && y == e1) || (x == e1 && y == e0)) slot = j;
  }
  if (slot < 0 || F.corner[qa][slot]) return false;  // not co-planar: a corner mark (dihedral below the threshold)
  if (std::abs(dihedral_[qa][slot] - 180.0) > 180.0 - opts_.corner_angle_deg + 1e-6) return false;
  std::array<U, 2> sc{F.sheets.find(rc.sheet[0]), F.sheets.find(rc.sheet[1])};
  std::array<U, 2> sd{F.sheets.find(rd.sheet[0]), F.sheets.find(rd.sheet[1])};
  std::sort(sc.begin(), sc.end());
  std::sort(sd.begin(), sd.end());
  return sc != sd;
}

bool Weaver::try_sheet_merge(U c, int k, U d) {
  Front& F = front_;
  const auto nc = F.faces[c].n;
  U e1 = nc[(k + 1) % 4], c2 = nc[(k + 2) % 4];
  int j = F.index_in(d, e1);
  U d3 = F.faces[d].n[(j + 3) % 4];  // d = (e1, e0, d2, d3): d3 meets e1 as c2 does
  U A = F.faces[c].hex_in, B = F.faces[d].hex_in;
  F.begin();
  first_new_face_ = static_cast<U>(F.faces.size());
  seam_q_.clear();
  merged_keep_.clear();
  check_nodes_.clear();
  if (!settle_move(merge(c2, d3) && seam(c, d), {A, B})) return false;
  ++F.counters.geometric_merges;  // counted once the move is kept
  return true;
}

bool Weaver::sheet_merge_pass(const std::vector<GlueCand>& front_edges) {
  // Front edges, most acute first (glue_candidates' order: angle, then node ids, frame-independent): seam the
  // two faces when they meet the paper's criteria or fold onto each other (interior angle below
  // fold_seam_angle_deg: fronts meeting face to face, or a front closing onto the boundary).
  Front& F = front_;
  for (const GlueCand& g : front_edges) {
    if (!F.faces[g.fa].front || !F.faces[g.fb].front) continue;
    const U c = g.fb, d = g.fa;  // d is the front face across c's edge k = (g.v, g.r)
    const int k = F.index_in(c, g.v);
    const bool paper = sheet_merge_candidate(c, k, d);
    if (!paper && !(g.angle < opts_.fold_seam_angle_deg - 1e-6)) continue;
    const U A = F.faces[c].hex_in, B = F.faces[d].hex_in;
    if (A == kNone && B == kNone) continue;  // two surface quads are two faces of the mesh
    if (A != kNone && B != kNone && (A == B || F.hexes_adjacent(A, B))) continue;
    if (try_sheet_merge(c, k, d)) {
      log::debug("weave", "geometric seam of f{} and f{} at n{}-n{} ({}, front angle {:.1f} deg)", c, d, g.v, g.r,
                 paper ? "co-planar boundary faces" : "folded front", g.angle);
      return true;
    }
  }
  return false;
}

void Weaver::finish_move() {
  std::vector<U>& touched = touched_scratch_;
  touched.clear();
  front_.touched_nodes(touched);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  front_.commit();
  ++moves_;
  if (front_trace_) front_trace_->push_back(static_cast<std::int32_t>(front_.front_faces));
  if (first_front_at_.size() == moves_) first_front_at_.push_back(static_cast<U>(front_.front_faces));
  for (U v : touched)
    if (front_.nodes[v].alive) enqueue(v);
}

bool Weaver::check_clock() {
  if (out_of_time_) return true;
  if (opts_.max_seconds > 0 && clock_.seconds() >= opts_.max_seconds) {
    out_of_time_ = true;
    log::info("weave", "{}{}weave: time budget of {:.1f} s ran out after {} moves, {} faces on the front",
              phases::context(), phases::context().empty() ? "" : ": ", opts_.max_seconds, moves_, front_.front_faces);
    return true;
  }
  if (progress_.due())
    progress_.say(fmt::format("{} moves ({} rejected), {} hexes, {} faces on the front", moves_, rejected_,
                              front_.hexes.size(), front_.front_faces));
  return false;
}

void Weaver::advance(std::size_t limit) {
  Front& F = front_;
  U v;
  const std::size_t stop = std::min(max_moves_, moves_ + limit);
  std::size_t polls = 0;
  while (moves_ < stop && !out_of_time_ && pop(v)) {
    // the time budget and the progress line: a clock read every 64 candidates (the first one too)
    if ((polls++ & 0x3f) == 0 && check_clock()) break;
    std::array<U, 3> fan;
    if (!F.nodes[v].alive || !find_fan3(v, fan)) continue;
    U l = queue_level(fan);
    if (l != cur_level_) {  // the node's best crossing changed level since it was queued
      enqueue(v);
      continue;
    }
    try_cross(v, fan);
  }
}

bool Weaver::reseed() {
  // The first node by id with a 3-fan whose crossing is accepted. Nodes already seen without a 3-fan are skipped
  // while no mutation has touched them since (Front::fan_changed): find_fan3 would say the same. (A crossing that is
  // tried and rolled back marks the nodes it touched; they are looked at again next time, which is only slower.)
  Front& F = front_;
  const std::size_t n = F.nodes.size(), words = (n + 63) / 64;
  if (no_fan_.size() < words) no_fan_.resize(words, 0);
  if (F.fan_changed.size() < words) F.fan_changed.resize(words, 0);
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t todo = ~no_fan_[w] | F.fan_changed[w];
    if (w + 1 == words && (n & 63)) todo &= (std::uint64_t{1} << (n & 63)) - 1;
    while (todo) {
      const int b = __builtin_ctzll(todo);
      todo &= todo - 1;
      const std::uint64_t bit = std::uint64_t{1} << b;
      const U v = static_cast<U>(w * 64 + static_cast<std::size_t>(b));
      F.fan_changed[w] &= ~bit;
      std::array<U, 3> fan;
      if (!F.nodes[v].alive || F.nodes[v].faces.size() < 3 || !find_fan3(v, fan)) {
        no_fan_[w] |= bit;
        continue;
      }
      no_fan_[w] &= ~bit;
      if (try_cross(v, fan)) {
        log::debug("weave", "new front seeded at n{} (move {})", v, moves_);
        if (track_reads_) scan_max_ = std::max(scan_max_, v);
        return true;
      }
    }
  }
  if (track_reads_) scan_max_ = kNone;
  return false;
}

void Weaver::run() {
  // One front at a time: seed with the first node (by id) that admits a crossing, then advance in layers: a
  // crossing's level is one more than the deepest hex behind its three whiskers, and all crossings of a level
  // are tried before the next one (a bucket queue, O(1) per move). Only when that front cannot advance, look
  // for a new seed (again by id). Fronts started at several corners at once, or a front running ahead along
  // the boundary, meet out of step; layer order keeps the woven region a staircase (every crossing closes a
  // minimal cell), which on mapped blocks gives the structured grid.
  Front& F = front_;
  while (F.front_faces > 0 && moves_ < max_moves_ && !check_clock()) {
    advance(max_moves_);
    if (F.front_faces == 0 || moves_ >= max_moves_ || out_of_time_) break;
    // a stall state: reseed tries every node with a 3-fan; with the lookahead cache, what each rejected crossing
    // read is kept for the blind-chord pass below
    stall_valid_ = false;
    if (lookahead_cache_on_) {
      F.track_versions = true;
      reads_.clear();
      tried_.clear();
      track_reads_ = true;
    }
    const bool seeded = reseed();
    track_reads_ = false;
    if (seeded) continue;
    if (lookahead_cache_on_) {
      stall_reads_.swap(reads_);
      stall_tried_.swap(tried_);
      stall_valid_ = true;
    }
    // both passes look at the front's edges most acute first: one list for both (a pass that changes nothing
    // leaves the front as it was, bit for bit)
    std::vector<GlueCand> edges;
    if (opts_.geometric_sheet_merges) {
      edges = glue_candidates(360.0);
      if (sheet_merge_pass(edges)) continue;
    }
    if (opts_.allow_blind_chords && blind_chord_pass(opts_.geometric_sheet_merges ? &edges : nullptr)) continue;
    if (out_of_trials()) break;  // the passes stopped at the trial budget: a stall, not a relaxed seed
    if (opts_.relax_rule1_when_stalled && relaxed_seed()) continue;
    break;
  }
}

std::string Weaver::stall_report() const {
  const Front& F = front_;
  std::string out = fmt::format("weave stalled: {} faces left on the front after {} moves ({} rejected)\n",
                                F.front_faces, moves_, rejected_);
  if (moves_ >= max_moves_)
    out += max_moves_given_
               ? fmt::format("  the move budget ran out ({} moves, WeaveOptions::max_moves)\n", max_moves_)
               : fmt::format("  the move budget ran out ({} moves: {}8 x the hexes the enclosed volume holds at the "
                             "mean quad size, or 50 x the quads): the weave was not closing; a coarser or structured "
                             "surface mesh (scheme map/circle/hole), a sweep, or the fill ('set fill on') meshes such "
                             "a volume\n",
                             max_moves_,
                             opts_.move_budget_scale != 1.0 ? fmt::format("{} x ", opts_.move_budget_scale) : "");
  if (out_of_time_)
    out += fmt::format("  the time budget ran out ({:.1f} s, WeaveOptions::max_seconds) after {} moves\n",
                       opts_.max_seconds, moves_);
  if (out_of_trials())
    out += fmt::format("  the budget of trial moves ran out ({} moves rolled back by blind-chord lookaheads and "
                       "closure searches, WeaveOptions::max_trial_moves)\n",
                       trial_moves_);
  if (closure_budget_hits_)
    out += fmt::format("  {} closure search{} stopped at the budget of {} blind-chord attempts "
                       "(WeaveOptions::closure_budget)\n",
                       closure_budget_hits_, closure_budget_hits_ == 1 ? "" : "es", opts_.closure_budget);
  std::vector<U> sheets;
  std::size_t listed = 0;
  for (U f = 0; f < F.faces.size(); ++f) {
    const FaceRec& r = F.faces[f];
    if (!r.front) continue;
    U s0 = F.sheets.find(r.sheet[0]), s1 = F.sheets.find(r.sheet[1]);
    sheets.push_back(s0);
    sheets.push_back(s1);
    if (listed++ < 200)
      out += fmt::format("  whisker f{} nodes n{} n{} n{} n{} chord c{} sheets s{} s{} {}\n", f, r.n[0], r.n[1],
                         r.n[2], r.n[3], F.chords.find(r.chord), s0, s1,
                         r.hex_in == kNone ? fmt::format("bare (surface quad q{})", r.quad)
                                           : fmt::format("on hex h{}", r.hex_in));
  }
  std::sort(sheets.begin(), sheets.end());
  sheets.erase(std::unique(sheets.begin(), sheets.end()), sheets.end());
  out += "  sheets involved:";
  for (U s : sheets) out += fmt::format(" s{}", s);
  out += "\n  front node valences:";
  std::vector<std::size_t> hist(10, 0);
  for (U v = 0; v < F.nodes.size(); ++v)
    if (F.nodes[v].alive && !F.nodes[v].faces.empty()) ++hist[std::min<std::size_t>(F.nodes[v].faces.size(), 9)];
  for (std::size_t k = 1; k < hist.size(); ++k)
    if (hist[k]) out += fmt::format(" {}{}:{}", k, k == 9 ? "+" : "", hist[k]);
  out += "\n";
  return out;
}

}  // namespace hexloom::weave::detail

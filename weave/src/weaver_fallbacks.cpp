/// @file weaver_fallbacks.cpp
/// Moves for a stalled whisker weave (Tautges, Blacker & Mitchell 1996, section 4): hexes from two faces (blind
/// chords) kept under a transactional lookahead, a bounded closure search over them, and the Rule 1 relaxation
/// used when nothing else applies (surfaces without geometric corners).
#include <algorithm>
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

std::vector<Weaver::GlueCand> Weaver::glue_candidates(double max_angle) const {
  // Front edges ordered by their estimated dihedral angle inside the unwoven region (most convex first),
  // ties by node ids: only angles and ids, so the order does not depend on the frame.
  const Front& F = front_;
  std::vector<GlueCand> cands;
  for (U fb = 0; fb < F.faces.size(); ++fb) {
    if (!F.faces[fb].front) continue;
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
  // angles are compared in 1/16 degree steps, so rounding noise of a rotated frame cannot reorder them
  std::sort(cands.begin(), cands.end(),
            [](const GlueCand& a, const GlueCand& b) { return std::tie(a.q, a.v, a.r) < std::tie(b.q, b.v, b.r); });
  return cands;
}

bool Weaver::glue_and_advance(const GlueCand& c, std::size_t lookahead) {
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
  std::vector<GlueCand> cands;
  if (front_edges) {
    for (const GlueCand& c : *front_edges)
      if (!(c.angle > opts_.blind_chord_max_angle_deg - 1e-6)) cands.push_back(c);
  } else {
    cands = glue_candidates(opts_.blind_chord_max_angle_deg);
  }
  for (const GlueCand& c : cands) {
    if (out_of_trials()) return false;
    const std::size_t moves0 = moves_, rejected0 = rejected_;
    F.begin();
    // On a front with no valence-3 node (every node in four faces: polar-meshed faces around a hole with mapped
    // sides, and each layer peeled off them) nothing but a blind-chord hex can start a layer; it is kept when the
    // crossings it enables do not grow the front.
    // (a layer started so closes as a ring, which can take as many moves as the front has faces)
    const std::size_t lookahead = flat4 ? std::max(opts_.lookahead_moves, before) : opts_.lookahead_moves;
    if (glue_and_advance(c, lookahead) &&
        (F.front_faces < before || (flat4 && F.front_faces <= before && moves_ > moves0 + 1))) {
      F.commit();
      log::debug("weave", "blind chord hex at edge n{}-n{} kept: front {} -> {}", c.v, c.r, before, F.front_faces);
      return true;
    }
    log::debug("weave", "blind chord hex at edge n{}-n{} ({:.1f} deg) not kept: front {} -> {}", c.v, c.r, c.angle,
               before, F.front_faces);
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

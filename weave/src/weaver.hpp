#pragma once
/// @file weaver.hpp
/// Moves of whisker weaving (Tautges, Blacker & Mitchell 1996, sections 3-5) on the primal front:
/// crossing three pairwise adjacent chords (a hex glued on a valence-3 front corner), a hex from two faces
/// (blind chord), and the seams (chord joins) that Rule 2 applies after every hex, with invalid connectivity
/// (repeated STC edges = two faces sharing two edges that cannot be seamed) rolling the move back.
#include <deque>
#include <initializer_list>
#include <string>

#include "front.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/weave/weave.hpp"

namespace hexloom::weave::detail {

class Weaver {
 public:
  Weaver(const QuadMesh& surface, const WeaveOptions& opts);
  /// Run steps 2-4 until no dangling whisker is left or no move applies.
  void run();
  [[nodiscard]] bool complete() const { return front_.front_faces == 0; }
  [[nodiscard]] const Front& front() const { return front_; }
  [[nodiscard]] std::size_t moves() const { return moves_; }
  [[nodiscard]] std::size_t rejected() const { return rejected_; }
  [[nodiscard]] std::size_t closures() const { return closures_; }
  [[nodiscard]] std::size_t relaxed_seeds() const { return relaxed_seeds_; }
  /// Budgets that ran out: the move budget, the time budget (WeaveOptions::max_seconds), and how many closure
  /// searches stopped at closure_budget.
  [[nodiscard]] bool out_of_moves() const { return moves_ >= max_moves_; }
  [[nodiscard]] std::size_t max_moves() const { return max_moves_; }
  [[nodiscard]] bool out_of_time() const { return out_of_time_; }
  /// The budget of trial moves ran out (WeaveOptions::max_trial_moves): moves rolled back so far, and the budget.
  [[nodiscard]] bool out_of_trials() const { return trial_moves_ >= max_trial_moves_; }
  [[nodiscard]] std::size_t trial_moves() const { return trial_moves_; }
  [[nodiscard]] std::size_t max_trial_moves() const { return max_trial_moves_; }
  [[nodiscard]] std::size_t closure_budget_hits() const { return closure_budget_hits_; }
  /// Faces on the front when the move count first reached `m` (the initial front for 0; 0 past the last move).
  /// A weave with the same options stopped at m moves has that front unless a lookahead running over m was rolled
  /// back; the closure's retries use it to skip fronts too large to close.
  [[nodiscard]] std::size_t front_faces_first_at(std::size_t m) const {
    return m < first_front_at_.size() ? first_front_at_[m] : 0;
  }
  /// Human-readable description of the unwoven front.
  [[nodiscard]] std::string stall_report() const;

 private:
  bool find_fan3(U v, std::array<U, 3>& fan) const;
  bool try_cross(U v, const std::array<U, 3>& fan);
  bool try_glue2(U fa, U fb, U v, U r);
  struct GlueCand {
    double angle;
    U v, r, fa, fb;
    long q;  ///< the angle in 1/16 degree steps (the sort key)
  };
  /// @param[in] front_edges glue_candidates(360) of the current front when the caller has them (the blind-chord
  /// candidates are those below blind_chord_max_angle_deg, in the same order), else null.
  bool blind_chord_pass(const std::vector<GlueCand>* front_edges = nullptr);
  std::vector<GlueCand> glue_candidates(double max_angle) const;
  bool glue_and_advance(const GlueCand& c, std::size_t lookahead);
  void undo_to(std::size_t moves0, std::size_t rejected0);
  bool closure_search(int depth);
  void advance(std::size_t limit);
  bool reseed();
  bool relaxed_seed();
  bool seam_cascade();
  /// Take back the hex glued on face e (removed-hex seam); never `keep`. @param[out] returned the other faces
  /// it was glued on, back on the front.
  bool remove_in_front(U e, U keep, std::vector<U>& returned);
  /// Surface face of hex h at the edge (a, b), kNone if none.
  [[nodiscard]] U surface_face_at(U h, U a, U b) const;
  /// Whether edge k of front face c and the front face d across it meet the paper's sheet-merge criteria.
  [[nodiscard]] bool sheet_merge_candidate(U c, int k, U d) const;
  bool try_sheet_merge(U c, int k, U d);
  /// @param[in] front_edges glue_candidates(360) of the current front.
  bool sheet_merge_pass(const std::vector<GlueCand>& front_edges);
  bool seam(U f, U g);
  bool merge(U x, U y);
  bool node_manifold(U y);
  U find_partner(U f) const;
  U find_interior_partner(U f) const;
  bool chord_too_long(U f) const;
  bool rule1_ok(U f, U g, U a, U b) const;
  void finish_move();
  void enqueue(U v);
  bool pop(U& v);
  U level_of(const std::array<U, 3>& fan) const;
  /// Bucket of a crossing: its level in layer order, one bucket otherwise (WeaveOptions::layer_order).
  U queue_level(const std::array<U, 3>& fan) const;

  const QuadMesh& surface_;
  WeaveOptions opts_;
  Front front_;
  std::vector<std::deque<U>> buckets_;  ///< candidate nodes by crossing level
  U cur_level_ = 0;
  std::vector<U> queued_level_;  ///< bucket a node waits in (kNone: none)
  std::vector<U> seam_q_;
  std::vector<U> merged_keep_;  ///< nodes kept by merges in the current move
  mutable std::vector<U> contact_stamp_;  ///< per hex: the meets_properly() call that last saw it
  mutable U contact_epoch_ = 0;
  std::vector<U> touched_scratch_;         ///< finish_move()'s touched nodes (reused buffer)
  std::vector<U> around_scratch_;          ///< seam()'s faces around the seamed face (reused buffer)
  std::vector<U> seen_scratch_;            ///< seam_cascade()'s whiskers of the move (reused buffer)
  /// Whether hex h meets every hex it shares nodes with in one node, an edge or a face of both (an embedded mesh
  /// has no other contact: a pair sharing three nodes, or two nodes that are not an edge, cannot both be valid).
  [[nodiscard]] bool meets_properly(U h) const;
  /// meets_properly for the hexes a move made or seamed (kNone entries skipped) and every hex at a node merged
  /// during the move.
  [[nodiscard]] bool move_meets_properly(std::initializer_list<U> moved) const;
  /// End of every move: when `ok` (its own steps succeeded), the seam cascade, the contact check of `moved` and,
  /// if asked, the invariants; then commit (finish_move) or roll the whole move back. @return whether kept.
  bool settle_move(bool ok, std::initializer_list<U> moved);
  std::vector<U> check_nodes_;
  U first_new_face_ = 0;  ///< faces with this id or more were made by the current move
  std::vector<std::array<double, 4>> dihedral_;
  bool relax_rule1_ = false;
  std::size_t relaxed_seeds_ = 0;
  std::size_t moves_ = 0, rejected_ = 0, max_moves_ = 0, budget_ = 0, closures_ = 0;
  bool max_moves_given_ = false;  ///< WeaveOptions::max_moves set (else the runaway guard from the volume)
  Timer clock_;                   ///< since the start, for the time budget
  phases::Progress progress_{"weave"};
  std::vector<U> first_front_at_;  ///< front_faces_first_at()
  std::size_t trial_moves_ = 0, max_trial_moves_ = 0;  ///< out_of_trials()
  std::vector<std::uint64_t> no_fan_;  ///< reseed(): nodes seen without a 3-fan (valid while Front::fan_changed is clear)
  bool out_of_time_ = false;      ///< WeaveOptions::max_seconds ran out: no more moves
  std::size_t closure_budget_hits_ = 0;
  /// Whether the time budget has run out (reads the clock; sets out_of_time_), and the progress line when due.
  bool check_clock();
};

}  // namespace hexloom::weave::detail

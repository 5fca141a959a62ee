#pragma once
/// @file weaver.hpp
/// Moves of whisker weaving (Tautges, Blacker & Mitchell 1996, sections 3-5) on the primal front:
/// crossing three pairwise adjacent chords (a hex glued on a valence-3 front corner), a hex from two faces
/// (blind chord), and the seams (chord joins) that Rule 2 applies after every hex, with invalid connectivity
/// (repeated STC edges = two faces sharing two edges that cannot be seamed) rolling the move back.
#include <deque>
#include <initializer_list>
#include <unordered_map>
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
  [[nodiscard]] std::size_t cached_lookaheads() const { return lookahead_hits_; }
  [[nodiscard]] std::size_t lookahead_cache_disagreements() const { return lookahead_disagreements_; }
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
  bool try_cross_impl(U v, const std::array<U, 3>& fan);
  bool try_glue2(U fa, U fb, U v, U r);
  struct GlueCand {
    double angle;
    U v, r, fa, fb;
    long q;  ///< the angle in 1/16 degree steps (the sort key)
  };
  /// @param[in] front_edges glue_candidates(360) of the current front when the caller has them (the blind-chord
  /// candidates are those below blind_chord_max_angle_deg, in the same order), else null.
  bool blind_chord_pass(const std::vector<GlueCand>* front_edges = nullptr);
  std::vector<GlueCand> glue_candidates(double max_angle);
  void face_glue_candidates(U fb, double max_angle, std::vector<GlueCand>& out) const;
  std::vector<GlueCand> gc_sorted_;  ///< glue_candidates(360) of the committed front at gc_stamp_
  std::uint64_t gc_stamp_ = 0;
  bool gc_valid_ = false;
  std::vector<char> gc_changed_;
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
  // --- the cache of blind-chord lookaheads (WeaveOptions::cache_lookaheads; the argument is at blind_chord_pass)
  /// A crossing tried and rejected while reads are tracked: its node and its range of reads_.
  struct Tried {
    U node;
    std::uint32_t begin, end;
  };
  /// A lookahead that was not kept, from the stall state of time `stamp`.
  struct Lookahead {
    std::uint64_t stamp = 0;
    std::size_t sheet_unions = 0, lookahead = 0, moves = 0, knives = 0;
    U v = 0, r = 0;
    bool flat4 = false;
    std::vector<U> depends;          ///< nodes read or changed by what it kept and by the crossings that depended on it
    std::vector<U> writes;           ///< nodes it changed
    std::vector<U> dependent_tries;  ///< nodes of crossings it kept, or rejected that read what it changed (sorted)
    U scan_max = 0;                  ///< the highest node its reseeds reached (kNone: one found none, so all)
    std::vector<std::int32_t> front_delta;  ///< front faces after each move, minus the front before it
  };
  bool lookahead_cache_on_ = false;
  bool track_reads_ = false;  ///< record what crossings read (reads_, tried_)
  mutable std::vector<U> reads_;
  std::vector<Tried> tried_;
  std::vector<U> kept_tries_;  ///< while tracking: nodes of the crossings kept
  U scan_max_ = 0;             ///< while tracking: the highest node reseed reached (kNone: all)
  std::vector<std::int32_t>* front_trace_ = nullptr;  ///< finish_move(): front faces after each move
  std::unordered_map<std::uint64_t, Lookahead> lookaheads_;
  bool stall_valid_ = false;  ///< stall_reads_/stall_tried_ are the rejected crossings of this stall state
  std::size_t stall_nodes_ = 0;  ///< nodes of the stall state (blind_chord_pass)
  std::vector<std::uint32_t> stall_by_node_start_, stall_by_node_;  ///< index_stall_reads(): node -> stall_tried_
  void index_stall_reads();
  std::vector<U> stall_reads_;
  std::vector<Tried> stall_tried_;
  std::vector<U> mark_;  ///< per node: the epoch that last marked it
  U mark_epoch_ = 0;
  std::size_t lookahead_hits_ = 0, lookahead_disagreements_ = 0;
  void read(U v) const {
    if (track_reads_) reads_.push_back(v);
  }
  template <std::size_t N>
  void read(const std::array<U, N>& nodes) const {
    if (track_reads_) reads_.insert(reads_.end(), nodes.begin(), nodes.end());
  }
  U new_mark_epoch();
  [[nodiscard]] bool lookahead_still_holds(const Lookahead& e, const GlueCand& c, std::size_t lookahead, bool flat4);
  void remember_lookahead(const GlueCand& c, std::size_t lookahead, bool flat4, std::size_t moves, std::size_t knives,
                          std::vector<std::int32_t>&& front_delta);
  /// Whether the time budget has run out (reads the clock; sets out_of_time_), and the progress line when due.
  bool check_clock();
};

}  // namespace hexloom::weave::detail

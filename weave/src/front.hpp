#pragma once
/// @file front.hpp
/// The advancing front of whisker weaving (Tautges, Blacker & Mitchell 1996) kept in primal form, with its
/// dual labels: every front face is a whisker (the last STC edge of its chord) and carries its chord and the
/// two sheets crossing it; two whiskers adjacent on a sheet are two front faces sharing a front edge.
/// Every mutation is journalled so that a move can be rolled back exactly (moves are transactional).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::weave::detail {

using U = std::uint32_t;
inline constexpr U kNone = 0xffffffffu;

/// Union-find without path compression (so unions can be undone); union by size keeps find O(log n).
struct UnionFind {
  std::vector<U> parent, size;
  U make() {
    parent.push_back(static_cast<U>(parent.size()));
    size.push_back(1);
    return parent.back();
  }
  [[nodiscard]] U find(U x) const {
    while (parent[x] != x) x = parent[x];
    return x;
  }
};

/// A face of the weave: a surface quad or a hex face created by a move.
struct FaceRec {
  std::array<U, 4> n{};      ///< nodes, oriented outward of the unwoven region while on the front
  std::array<U, 2> sheet{};  ///< sheet of edges (n0n1, n2n3) and of (n1n2, n3n0)
  U chord = kNone;
  U hex_in = kNone;   ///< the hex this face belongs to (kNone for a surface quad)
  U hex_out = kNone;  ///< the hex glued onto it
  U twin = kNone;     ///< the face it was seamed with
  U quad = kNone;     ///< surface quad id
  bool front = true;
};

struct HexRec {
  std::array<U, 8> n{};
  std::array<U, 6> face{};
  std::array<U, 3> sheet{};
  U level = 0;  ///< layer: 1 + the deepest hex behind the faces it was glued on
};

struct NodeRec {
  std::vector<U> faces;  ///< front faces using the node
  std::vector<U> hexes;  ///< hexes using the node
  Vec3 pos;
  bool alive = true;
};

enum class Op : std::uint8_t {
  NodeNew, FaceNew, HexNew, FaceListPush, FaceListErase, HexListPush, FaceNode, FaceFront, FaceTwin,
  FaceHexOut, HexNode, NodeDead, SheetUnion, ChordUnion, ChordNew, FaceReturn, HexDead, HexListErase
};
struct Undo {
  Op op;
  U a, b, c;
};

/// Counters that roll back with a move.
struct Counters {
  std::size_t seams = 0, sheet_merges = 0, crossings = 0, blind_hexes = 0, removed_hex_seams = 0, knives = 0,
              geometric_merges = 0;
};

/// The weave state.
class Front {
 public:
  std::vector<NodeRec> nodes;
  std::vector<FaceRec> faces;
  std::vector<HexRec> hexes;
  std::vector<bool> hex_dead;
  UnionFind sheets, chords;
  std::size_t num_surface_nodes = 0;
  std::size_t front_faces = 0;
  Counters counters;
  std::vector<std::array<bool, 4>> corner;  ///< corner marks of surface quads
  std::size_t knives_prevented = 0;         ///< not rolled back: a statistic of rejected moves
  /// One bit per node, set by every mutation (and every undo) that can change what find_fan3 sees at the node:
  /// its liveness, its face list, or the nodes of a face in that list. The weaver clears the bits it has looked
  /// at (its reseed skips nodes known to have no 3-fan whose bit is clear).
  std::vector<std::uint64_t> fan_changed;
  void mark_fan_changed(U v) {
    const std::size_t w = v >> 6;
    if (w >= fan_changed.size()) fan_changed.resize(w + 1 + (w >> 2), 0);
    fan_changed[w] |= std::uint64_t{1} << (v & 63);
  }

  /// Committed versions, for the weaver's cache of blind-chord lookaheads (kept when track_versions is set): when
  /// the outermost transaction commits, every node its journal names (the nodes of every face and hex it changed,
  /// old and new, and every node whose face or hex list it changed) gets version_clock + 1, and real unions of two
  /// sheets are counted. Rolled-back changes leave no trace: a state read only through nodes whose version is at
  /// most t is the committed state of time t there.
  bool track_versions = false;
  std::vector<std::uint64_t> node_version;
  std::uint64_t version_clock = 0;
  std::size_t committed_sheet_unions = 0;
  [[nodiscard]] std::uint64_t version_of(U v) const { return v < node_version.size() ? node_version[v] : 0; }
  /// Every node the journal of the innermost transaction names (as above): call before its rollback or commit.
  void journal_nodes(std::vector<U>& out) const;
  /// Whether the journal of the innermost transaction has a real union of two sheets.
  [[nodiscard]] bool journal_unites_sheets() const;

  // --- transactions (nestable: a rollback undoes everything since the matching begin)
  void begin();
  void commit();
  [[nodiscard]] bool in_transaction() const { return !frames_.empty(); }
  void rollback();
  /// Nodes touched since the innermost begin() (for re-queueing candidates).
  void touched_nodes(std::vector<U>& out) const;

  // --- primitive, journalled mutations
  U new_node(const Vec3& p);
  U new_face(const std::array<U, 4>& n, const std::array<U, 2>& sheet, U chord, U hex_in);
  void leave_front(U f);
  U new_hex(const HexRec& h);
  void set_face_node(U f, int k, U v);
  void set_twin(U f, U g);
  void set_hex_out(U f, U h);
  void set_hex_node(U h, int k, U v);
  void unite_sheets(U a, U b);
  void unite_chords(U a, U b);
  U new_chord();
  /// Identify node `drop` with `keep` in every front face and hex (journalled).
  void merge_node(U drop, U keep);
  /// True when every own face of hex h is still on the front (nothing was glued or seamed onto it).
  [[nodiscard]] bool removable(U h) const;
  /// Take hex h back (journalled): its own faces leave the front, the faces it was glued on return to it, nodes
  /// left in no hex and no front face die. @pre removable(h).
  void remove_hex(U h);
  /// Human-readable invariant violations of the front (empty when consistent). O(size).
  [[nodiscard]] std::string verify() const;

  // --- queries (the small ones are defined inline: the moves call them millions of times)
  [[nodiscard]] int index_in(U f, U v) const {
    const auto& n = faces[f].n;
    return n[0] == v ? 0 : n[1] == v ? 1 : n[2] == v ? 2 : n[3] == v ? 3 : -1;
  }
  /// The front face at v whose next node after v is `nxt` (kNone if none, kNone-1 if several).
  [[nodiscard]] U face_with_next(U v, U nxt) const;
  /// Sheet of the edge (a,b) of face f.
  [[nodiscard]] U edge_sheet(U f, U a, U b) const {
    const auto& n = faces[f].n;
    for (int k = 0; k < 4; ++k) {
      U x = n[k], y = n[(k + 1) % 4];
      if ((x == a && y == b) || (x == b && y == a)) return faces[f].sheet[k % 2];
    }
    edge_not_in_face();
    return kNone;
  }
  /// The hex across face f of hex h (kNone if none).
  [[nodiscard]] U hex_across(U h, U f) const {
    const FaceRec& r = faces[f];
    if (r.hex_in == h) {
      if (r.hex_out != kNone) return r.hex_out;
      if (r.twin != kNone) return faces[r.twin].hex_in;
    } else if (r.hex_out == h) {
      if (r.hex_in != kNone) return r.hex_in;
      if (r.twin != kNone) return faces[r.twin].hex_in;
    }
    return kNone;
  }
  /// Neighbouring hexes of h across its faces.
  void hex_neighbors(U h, std::vector<U>& out) const;
  [[nodiscard]] bool hexes_adjacent(U a, U b) const {
    for (U f : hexes[a].face)
      if (hex_across(a, f) == b && b != kNone) return true;
    return false;
  }
  [[nodiscard]] bool share_hex(U x, U y) const;
  /// Pairs of equal node slots of hex h (0 for a hex, 1 for a knife).
  [[nodiscard]] int repeated_nodes(U h) const {
    const auto& n = hexes[h].n;
    int repeats = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (n[i] == n[j]) ++repeats;
    return repeats;
  }
  /// Whether hex h is a knife (two of its nodes identified by a knife formation).
  [[nodiscard]] bool is_knife(U h) const { return repeated_nodes(h) > 0; }

 private:
  [[noreturn]] static void edge_not_in_face();
  void push(Op op, U a, U b = 0, U c = 0) {
    log_.push_back({op, a, b, c});
    mark_op(op, a);
  }
  /// Marks the nodes whose 3-fans op (done or undone) on a may change (fan_changed).
  void mark_op(Op op, U a) {
    switch (op) {
      case Op::NodeNew:
      case Op::NodeDead:
      case Op::FaceListPush:
      case Op::FaceListErase: mark_fan_changed(a); break;
      case Op::FaceNew:
      case Op::FaceNode:
      case Op::FaceFront:
      case Op::FaceReturn:
        for (U v : faces[a].n) mark_fan_changed(v);
        break;
      default: break;
    }
  }
  void list_erase(U v, U f);
  void journal_nodes_from(std::size_t from, std::vector<U>& out) const;
  std::vector<U> commit_scratch_;
  std::vector<Undo> log_;
  struct Frame {
    std::size_t log_size;
    Counters counters;
  };
  std::vector<Frame> frames_;
};

}  // namespace hexloom::weave::detail

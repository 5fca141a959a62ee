#pragma once
/// @file pave_front_mesh.hpp
/// Internal: the working mesh of the advancing-front paver (Blacker & Stephenson 1991): 2-D nodes with
/// the FASTQ node attributes (fixed flag, reference size, row depth, source node), quads with their
/// node incidence, the fronts as circular doubly linked lists of nodes, and a uniform hash grid of
/// front nodes for near-linear collision queries.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "detail/surface_domain.hpp"

namespace hexloom::surfmesh::detail {

/// Minimum over the 4 corners of the sine of the corner angle (2-D scaled Jacobian; <= 0 inverted).
double pf_quad_quality(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
/// True when the open segments p0p1 and q0q1 cross (strictly).
bool pf_segments_cross(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1);
/// Distance from point x to the segment ab.
double pf_point_segment_distance(Vec2 x, Vec2 a, Vec2 b);

struct PaveMesh {
  // ---- nodes
  std::vector<Vec2> p;
  std::vector<char> fixed;
  std::vector<double> ref;    ///< reference size (inherited from the source node)
  std::vector<double> thick;  ///< layer thickness the node was placed at (0 for boundary nodes)
  std::vector<int> depth;     ///< row depth, 0 on the boundary
  std::vector<int> from;      ///< source node of the row that created it (-1 on the boundary)
  std::vector<char> dead;     ///< merged away by a seam or cleanup
  std::vector<std::vector<int>> nq;  ///< node -> live quads
  // ---- quads
  std::vector<std::array<int, 4>> quads;
  std::vector<char> quad_alive;
  // ---- fronts
  struct Loop {
    int head = -1;
    int size = 0;
    bool alive = false;
  };
  std::vector<int> nxt, prv, loop_of;  ///< loop_of = -1 when the node is not on a front
  std::vector<Loop> loops;
  // ---- grid of front nodes (lazy: stale entries are skipped by the queries)
  double cell = 1;
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  std::vector<std::uint64_t> cell_of;

  [[nodiscard]] int num_nodes() const { return static_cast<int>(p.size()); }
  int add_node(Vec2 x, bool is_fixed, double ref_size, int row_depth, int source);
  int add_quad(int a, int b, int c, int d);
  void kill_quad(int q);
  /// Replace node `gone` by `keep` in every quad; `gone` becomes dead.
  void merge_node(int gone, int keep);
  void move(int n, Vec2 x);
  [[nodiscard]] bool on_front(int n) const { return loop_of[n] >= 0; }
  /// Distinct edge neighbours (quad edges plus front edges).
  [[nodiscard]] int edge_count(int n) const;
  /// Interior angle at front node n (CCW sweep from the next edge to the previous one), in [0, 2pi).
  [[nodiscard]] double angle(int n) const;
  /// New loop id with `head`; sets loop_of and the size by walking nxt.
  int make_loop(int head);
  /// Re-walk a loop from its head: set loop_of and size.
  void relabel(int id);
  void kill_loop(int id) { loops[id].alive = false; }
  /// Nodes of a loop in order from its head.
  [[nodiscard]] std::vector<int> loop_nodes(int id) const;
  [[nodiscard]] double loop_area(int id) const;
  void grid_insert(int n);
  [[nodiscard]] std::uint64_t key_of(Vec2 x) const;
  /// Visit every front node within distance r of x (each at most once per cell entry).
  template <class F>
  void near(Vec2 x, double r, F&& f) const {
    const auto cx0 = static_cast<std::int64_t>(std::floor((x.x - r) / cell)),
               cx1 = static_cast<std::int64_t>(std::floor((x.x + r) / cell));
    const auto cy0 = static_cast<std::int64_t>(std::floor((x.y - r) / cell)),
               cy1 = static_cast<std::int64_t>(std::floor((x.y + r) / cell));
    const double r2 = r * r;
    for (auto i = cx0; i <= cx1; ++i)
      for (auto j = cy0; j <= cy1; ++j) {
        const std::uint64_t k = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
                                static_cast<std::uint32_t>(j);
        auto it = grid.find(k);
        if (it == grid.end()) continue;
        for (int n : it->second) {
          if (loop_of[n] < 0 || cell_of[n] != k) continue;
          Vec2 d = p[n] - x;
          if (dot(d, d) <= r2) f(n);
        }
      }
  }
  /// Quad quality of live quad q with node n moved to x.
  [[nodiscard]] double quality_with(int q, int n, Vec2 x) const;
  [[nodiscard]] double quad_quality(int q) const;
};

/// Even-odd test of point x against the polygon of front loop `id` (whatever the loop's orientation).
bool point_in_loop(const PaveMesh& m, int id, Vec2 x);

}  // namespace hexloom::surfmesh::detail

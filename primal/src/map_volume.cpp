// Mapped volume meshing: structured lattice recovered from the surface mesh topology (frame-free),
// interior by 3D transfinite interpolation (Gordon & Hall 1973).
#include "hexloom/primal/map_volume.hpp"

#include "detail/doublets.hpp"

#include <fmt/format.h>

#include <array>
#include <deque>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/smooth.hpp"

namespace hexloom::primal {

namespace {
using Ijk = std::array<int, 3>;

/// Nodes adjacent to n on the surface (through quad edges).
std::vector<NodeId> neighbours(const QuadMesh& m, NodeId n) {
  std::vector<NodeId> out;
  for (QuadId q : m.node_quads(n)) {
    const Quad& qd = m.quad(q);
    for (int k = 0; k < 4; ++k)
      if (qd[k] == n) {
        for (NodeId o : {qd[(k + 1) % 4], qd[(k + 3) % 4]})
          if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
      }
  }
  return out;
}
}  // namespace

MapResult map_volume(const QuadMesh& s, const MapOptions& opt) {
  phases::Scope phase("map");
  if (!s.is_closed()) throw MeshError("map: the surface mesh of the volume is not closed");
  const std::size_t nn = s.num_nodes();
  // corners: valence 3
  NodeId c0;
  int ncorner = 0;
  for (NodeId n : id_range<NodeId>(nn)) {
    auto v = s.node_quads(n).size();
    if (v == 3) {
      ++ncorner;
      if (!c0.valid()) c0 = n;
    } else if (v != 4) {
      throw MeshError(fmt::format("map: surface node {} has {} quads; a mapped volume needs valence 3 at its 8 corners "
                                  "and 4 elsewhere (use scheme weave)", n.v, v));
    }
  }
  if (ncorner != 8)
    throw MeshError(fmt::format("map: the surface mesh has {} corner nodes, a logical box has 8 (use scheme weave)", ncorner));

  // the three axes at c0: in the quad holding c0, the cyclic order is c0, y-neighbour, *, x-neighbour
  const Quad& q0 = s.quad(s.node_quads(c0)[0]);
  int k0 = 0;
  while (q0[k0] != c0) ++k0;
  NodeId ny = q0[(k0 + 1) % 4], nx = q0[(k0 + 3) % 4];
  NodeId nz;
  for (NodeId o : neighbours(s, c0))
    if (o != nx && o != ny) nz = o;
  if (!nz.valid()) throw MeshError("map: corner node has fewer than three edges");

  // walk straight from c0 along each axis to the next corner
  auto straight_next = [&](NodeId prev, NodeId cur) -> NodeId {
    // the neighbour of cur sharing no quad with the edge prev-cur
    for (NodeId o : neighbours(s, cur)) {
      if (o == prev) continue;
      bool shares = false;
      for (QuadId q : s.node_quads(cur)) {
        const Quad& qd = s.quad(q);
        bool hp = std::find(qd.begin(), qd.end(), prev) != qd.end();
        bool ho = std::find(qd.begin(), qd.end(), o) != qd.end();
        if (hp && ho) shares = true;
      }
      if (!shares) return o;
    }
    return {};
  };
  auto axis_length = [&](NodeId first) {
    int len = 1;
    NodeId prev = c0, cur = first;
    while (s.node_quads(cur).size() == 4) {
      NodeId nxt = straight_next(prev, cur);
      if (!nxt.valid()) throw MeshError("map: cannot follow a mesh line along a box edge");
      prev = cur;
      cur = nxt;
      if (++len > static_cast<int>(nn)) throw MeshError("map: mesh line does not end at a corner");
    }
    return len;
  };
  MapResult r;
  r.a = axis_length(nx);
  r.b = axis_length(ny);
  r.c = axis_length(nz);
  const Ijk dims{r.a, r.b, r.c};
  const std::size_t expect = 2u * (r.a * r.b + r.b * r.c + r.a * r.c);
  if (s.num_quads() != expect)
    throw MeshError(fmt::format("map: {} surface quads, a {}x{}x{} box has {}: opposite faces do not match", s.num_quads(),
                                r.a, r.b, r.c, expect));

  // propagate lattice coordinates across quads
  std::vector<Ijk> ijk(nn, Ijk{-1, -1, -1});
  std::vector<char> known(nn, 0);
  auto set = [&](NodeId n, Ijk v) {
    if (known[n.idx()]) {
      if (ijk[n.idx()] != v) throw MeshError("map: the surface mesh is not structured (inconsistent lattice)");
      return;
    }
    for (int d = 0; d < 3; ++d)
      if (v[d] < 0 || v[d] > dims[d]) throw MeshError("map: the surface mesh is not structured (outside the box)");
    ijk[n.idx()] = v;
    known[n.idx()] = 1;
  };
  set(c0, {0, 0, 0});
  set(nx, {1, 0, 0});
  set(ny, {0, 1, 0});
  std::vector<char> done(s.num_quads(), 0);
  std::deque<QuadId> work;
  // the first quad: c0, ny, diag, nx
  {
    QuadId q = s.node_quads(c0)[0];
    set(q0[(k0 + 2) % 4], {1, 1, 0});
    done[q.idx()] = 1;
    work.push_back(q);
  }
  auto in_box = [&](const Ijk& v) {
    for (int d = 0; d < 3; ++d)
      if (v[d] < 0 || v[d] > dims[d]) return false;
    return true;
  };
  while (!work.empty()) {
    QuadId q = work.front();
    work.pop_front();
    const Quad& qd = s.quad(q);
    for (int e = 0; e < 4; ++e) {
      NodeId a = qd[e], b = qd[(e + 1) % 4];
      EdgeId ed = s.quad_edge(q, e);
      for (QuadId nq : s.edge_quads(ed)) {
        if (nq == q || done[nq.idx()]) continue;
        // neighbour quad nq = [.. b a y x ..] in its own order; x follows a? find positions
        const Quad& nd = s.quad(nq);
        int ia = 0;
        while (nd[ia] != a) ++ia;
        // in nq the edge is traversed b->a, so nd[ia-1] == b; a's other neighbour in nq is nd[ia+1]
        NodeId ya = nd[(ia + 1) % 4], xb = nd[(ia + 2) % 4];
        // previous-quad nodes adjacent to a and b (off the shared edge)
        NodeId pa = qd[(e + 3) % 4], pb = qd[(e + 2) % 4];
        auto step = [&](NodeId base, NodeId prev_other, NodeId other_end) {
          const Ijk& B = ijk[base.idx()];
          const Ijk& P = ijk[prev_other.idx()];
          const Ijk& O = ijk[other_end.idx()];
          Ijk cand{2 * B[0] - P[0], 2 * B[1] - P[1], 2 * B[2] - P[2]};
          if (in_box(cand)) return cand;
          int A = 0, E = 0;
          for (int d = 0; d < 3; ++d) {
            if (B[d] != P[d]) A = d;
            if (B[d] != O[d]) E = d;
          }
          int C = 3 - A - E;
          Ijk f = B;
          f[C] += (B[C] == 0) ? 1 : -1;
          return f;
        };
        Ijk va = step(a, pa, b), vb = step(b, pb, a);
        set(ya, va);
        set(xb, vb);
        done[nq.idx()] = 1;
        work.push_back(nq);
      }
    }
  }
  // every lattice boundary position must be hit exactly once
  const int A = r.a, B = r.b, C = r.c;
  auto lin = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * (B + 1) + j) * (A + 1) + i; };
  std::vector<NodeId> grid(static_cast<std::size_t>(A + 1) * (B + 1) * (C + 1));
  for (NodeId n : id_range<NodeId>(nn)) {
    if (!known[n.idx()]) throw MeshError("map: surface mesh is not connected");
    const Ijk& v = ijk[n.idx()];
    NodeId& g = grid[lin(v[0], v[1], v[2])];
    if (g.valid()) throw MeshError("map: two surface nodes map to one lattice position (not a structured box)");
    g = n;
  }
  for (NodeId n : id_range<NodeId>(nn)) r.hexes.add_node(s.position(n), s.node_owner(n));
  auto P = [&](int i, int j, int k) { return s.position(grid[lin(i, j, k)]); };
  for (int k = 1; k < C; ++k)
    for (int j = 1; j < B; ++j)
      for (int i = 1; i < A; ++i) {
        double u = double(i) / A, v = double(j) / B, w = double(k) / C;
        Vec3 faces = (1 - u) * P(0, j, k) + u * P(A, j, k) + (1 - v) * P(i, 0, k) + v * P(i, B, k) +
                     (1 - w) * P(i, j, 0) + w * P(i, j, C);
        Vec3 edges = (1 - u) * (1 - v) * P(0, 0, k) + (1 - u) * v * P(0, B, k) + u * (1 - v) * P(A, 0, k) +
                     u * v * P(A, B, k) + (1 - u) * (1 - w) * P(0, j, 0) + (1 - u) * w * P(0, j, C) +
                     u * (1 - w) * P(A, j, 0) + u * w * P(A, j, C) + (1 - v) * (1 - w) * P(i, 0, 0) +
                     (1 - v) * w * P(i, 0, C) + v * (1 - w) * P(i, B, 0) + v * w * P(i, B, C);
        Vec3 corners = (1 - u) * (1 - v) * (1 - w) * P(0, 0, 0) + u * (1 - v) * (1 - w) * P(A, 0, 0) +
                       (1 - u) * v * (1 - w) * P(0, B, 0) + u * v * (1 - w) * P(A, B, 0) +
                       (1 - u) * (1 - v) * w * P(0, 0, C) + u * (1 - v) * w * P(A, 0, C) +
                       (1 - u) * v * w * P(0, B, C) + u * v * w * P(A, B, C);
        grid[lin(i, j, k)] = r.hexes.add_node(faces - edges + corners);
      }
  for (int k = 0; k < C; ++k)
    for (int j = 0; j < B; ++j)
      for (int i = 0; i < A; ++i)
        r.hexes.add_hex({grid[lin(i, j, k)], grid[lin(i + 1, j, k)], grid[lin(i + 1, j + 1, k)], grid[lin(i, j + 1, k)],
                         grid[lin(i, j, k + 1)], grid[lin(i + 1, j, k + 1)], grid[lin(i + 1, j + 1, k + 1)],
                         grid[lin(i, j + 1, k + 1)]});
  r.fill_min_sj = count_inverted(r.hexes).min_sj;
  if (opt.pillow_doublets) {
    // find_doublets on the grid, knowing its structure: only hexes on two or more sides of the box have two
    // boundary faces, and no two hexes of a grid share two faces. The same report, without matching 6n faces.
    DoubletReport d;
    {
      int side_face[3][2];  // local face of the x-, x+, y-, y+, z-, z+ side
      const std::array<std::array<int, 4>, 6> sides{{{0, 3, 4, 7}, {1, 2, 5, 6}, {0, 1, 4, 5}, {2, 3, 6, 7},
                                                      {0, 1, 2, 3}, {4, 5, 6, 7}}};
      for (int sd = 0; sd < 6; ++sd)
        for (int f = 0; f < 6; ++f) {
          std::array<int, 4> fn{hexdesc::face_nodes[f][0], hexdesc::face_nodes[f][1], hexdesc::face_nodes[f][2],
                                hexdesc::face_nodes[f][3]};
          std::sort(fn.begin(), fn.end());
          if (fn == sides[sd]) side_face[sd / 2][sd % 2] = f;
        }
      std::vector<int> bf;
      std::uint32_t h = 0;
      for (int k = 0; k < C; ++k)
        for (int j = 0; j < B; ++j)
          for (int i = 0; i < A; ++i, ++h) {
            const int ijk[3] = {i, j, k}, n[3] = {A, B, C};
            bf.clear();
            for (int d3 = 0; d3 < 3; ++d3) {
              if (ijk[d3] == 0) bf.push_back(side_face[d3][0]);
              if (ijk[d3] == n[d3] - 1) bf.push_back(side_face[d3][1]);
            }
            if (bf.size() < 2) continue;
            std::sort(bf.begin(), bf.end());
            if (detail::boundary_doublet(r.hexes, HexId(h), bf, opt.doublets)) d.flat_boundary_hexes.push_back(HexId(h));
          }
    }
    r.doublet_hexes = d.flat_boundary_hexes.size();
    if (!d.empty()) {
      HexMesh pillowed = r.hexes;
      PillowResult pr = auto_pillow(pillowed, opt.pillow, opt.doublets);
      const InversionCount after = count_inverted(pillowed);
      if (pr.status.is_ok() && after.inverted == 0 && after.min_sj > r.fill_min_sj) {
        r.hexes = std::move(pillowed);
        r.pillow_hexes = pr.new_hexes;
      }
      log::info("primal", "map: {} doublet hexes on smooth surfaces; pillowing {} (min scaled Jacobian {:.3f} -> {:.3f})",
                r.doublet_hexes, r.pillow_hexes > 0 ? "kept" : "rejected", r.fill_min_sj, after.min_sj);
    }
  }
  return r;
}

}  // namespace hexloom::primal

/// @file loops.cpp
/// Step 1 of whisker weaving (Tautges, Blacker & Mitchell 1996, section 3): loops walked across opposite quad
/// edges, one sheet per loop, one chord (two sheetchords) per surface quad.
#include <fmt/format.h>

#include "hexloom/core/error.hpp"
#include "hexloom/weave/stc.hpp"

namespace hexloom::weave {

std::vector<Loop> surface_loops(const QuadMesh& surface, std::vector<std::array<LoopId, 2>>& loop_of) {
  const std::size_t nq = surface.num_quads();
  loop_of.assign(nq, {LoopId(), LoopId()});
  std::vector<Loop> loops;
  for (QuadId q0 : id_range<QuadId>(nq)) {
    for (int d = 0; d < 2; ++d) {
      if (loop_of[q0.idx()][d].valid()) continue;
      LoopId lid(loops.size());
      Loop loop;
      QuadId q = q0;
      int entry = d;
      while (true) {
        int dir = entry % 2;
        if (loop_of[q.idx()][dir].valid()) break;  // back at the start
        loop_of[q.idx()][dir] = lid;
        loop.steps.push_back({q, static_cast<std::int8_t>(entry)});
        int exit = (entry + 2) % 4;
        EdgeId e = surface.quad_edge(q, exit);
        auto qs = surface.edge_quads(e);
        if (qs.size() != 2)
          throw MeshError(fmt::format("weave: edge {} of quad {} is in {} quads (need a closed surface)", e.v, q.v,
                                      qs.size()));
        QuadId nxt = qs[0] == q ? qs[1] : qs[0];
        if (qs[0] == qs[1]) nxt = q;
        int k = -1;
        for (int j = 0; j < 4; ++j)
          if (surface.quad_edge(nxt, j) == e && !(nxt == q && j == exit)) k = j;
        if (k < 0) throw MeshError(fmt::format("weave: quad {} does not contain edge {}", nxt.v, e.v));
        q = nxt;
        entry = k;
      }
      for (const LoopStep& s : loop.steps)
        if (loop_of[s.quad.idx()][0] == lid && loop_of[s.quad.idx()][1] == lid && s.entry % 2 == 0)
          ++loop.self_intersections;
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

Stc initial_stc(const QuadMesh& surface) {
  Stc stc;
  stc.loops = surface_loops(surface, stc.loop_of);
  stc.sheets.resize(stc.loops.size());
  for (std::size_t l = 0; l < stc.loops.size(); ++l) {
    stc.loops[l].sheet = SheetId(l);
    stc.sheets[l].loops.push_back(LoopId(l));
    stc.sheets[l].self_intersecting = stc.loops[l].self_intersections > 0;
  }
  const std::size_t nq = surface.num_quads();
  stc.edges.resize(nq);
  stc.chords.resize(nq);
  for (QuadId q : id_range<QuadId>(nq)) {
    StcEdge& e = stc.edges[q.idx()];
    e.nodes = surface.quad(q);
    e.quad = q;
    e.chord = ChordId(q.idx());
    for (int d = 0; d < 2; ++d) e.sheets[d] = SheetId(stc.loop_of[q.idx()][d].idx());
    Chord& c = stc.chords[q.idx()];
    c.sheets = e.sheets;
    c.edges.push_back(static_cast<std::uint32_t>(q.idx()));
    c.self_intersecting = e.sheets[0] == e.sheets[1];
    for (int d = 0; d < 2; ++d) {
      stc.sheets[e.sheets[d].idx()].sheetchords.push_back(static_cast<std::uint32_t>(stc.sheetchords.size()));
      stc.sheetchords.push_back({e.chord, e.sheets[d], e.sheets[1 - d]});
    }
    stc.whiskers.push_back(static_cast<std::uint32_t>(q.idx()));
  }
  // 2-cells of the surface: one per surface edge, uncompleted (two whiskers each).
  for (EdgeId e : id_range<EdgeId>(surface.num_edges())) {
    Cell2 c;
    c.nodes = {surface.edge(e).a, surface.edge(e).b};
    c.boundary = true;
    auto qs = surface.edge_quads(e);
    QuadId q = qs[0];
    int k = 0;
    while (surface.quad_edge(q, k) != e) ++k;
    c.sheet = SheetId(stc.loop_of[q.idx()][k % 2].idx());
    for (QuadId o : qs) c.edges.push_back(static_cast<std::uint32_t>(o.idx()));
    stc.cells.push_back(std::move(c));
  }
  return stc;
}

std::size_t Stc::num_self_intersecting_sheets() const {
  std::size_t n = 0;
  for (const Sheet& s : sheets) n += s.self_intersecting ? 1 : 0;
  return n;
}
std::size_t Stc::num_merged_sheets() const {
  std::size_t n = 0;
  for (const Sheet& s : sheets) n += s.merged() ? 1 : 0;
  return n;
}
std::size_t Stc::num_blind_chords() const {
  std::size_t n = 0;
  for (const Chord& c : chords) n += c.blind ? 1 : 0;
  return n;
}
std::size_t Stc::num_self_intersecting_chords() const {
  std::size_t n = 0;
  for (const Chord& c : chords) n += c.self_intersecting ? 1 : 0;
  return n;
}

}  // namespace hexloom::weave

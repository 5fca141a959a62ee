/// @file stc_of.cpp
/// The STC of a woven hex mesh (the dual, Tautges, Blacker & Mitchell 1996 Table 1): sheets as classes of
/// parallel hex edges, chords as classes of opposite hex faces, ordered chord sequences and 2-cells.
#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/weave/stc.hpp"
#include "keys.hpp"

namespace hexloom::weave {

namespace {
using U = std::uint32_t;
constexpr U kNone = 0xffffffffu;

using detail::Dsu;
using detail::pair_key;
// the four faces around local axis a, in cyclic order
constexpr std::array<std::array<int, 4>, 3> kAround{{{0, 5, 2, 4}, {5, 1, 4, 3}, {0, 1, 2, 3}}};
}  // namespace

Stc stc_of(const HexMesh& hm, const QuadMesh& surface) {
  Stc stc;
  stc.loops = surface_loops(surface, stc.loop_of);
  const std::size_t nh = hm.num_hexes();
  // --- edges and sheets
  std::unordered_map<std::uint64_t, U> edge_index;
  edge_index.reserve(nh * 4);
  std::vector<std::array<U, 2>> edge_nodes;
  std::vector<std::array<U, 12>> hex_edges(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const Hex& n = hm.hex(HexId(h));
    for (int e = 0; e < 12; ++e) {
      U a = n[hexdesc::edge_nodes[e][0]].v, b = n[hexdesc::edge_nodes[e][1]].v;
      auto [it, ins] = edge_index.try_emplace(pair_key(a, b), static_cast<U>(edge_nodes.size()));
      if (ins) edge_nodes.push_back({std::min(a, b), std::max(a, b)});
      hex_edges[h][e] = it->second;
    }
  }
  // surface edges too (a partial weave leaves quads that are in no hex), united across opposite quad edges
  std::vector<std::array<U, 4>> quad_edges(surface.num_quads());
  for (QuadId q : id_range<QuadId>(surface.num_quads()))
    for (int k = 0; k < 4; ++k) {
      U a = surface.quad(q)[k].v, b = surface.quad(q)[(k + 1) % 4].v;
      auto [it, ins] = edge_index.try_emplace(pair_key(a, b), static_cast<U>(edge_nodes.size()));
      if (ins) edge_nodes.push_back({std::min(a, b), std::max(a, b)});
      quad_edges[q.idx()][k] = it->second;
    }
  Dsu es(edge_nodes.size());
  for (std::size_t h = 0; h < nh; ++h)
    for (int a = 0; a < 3; ++a)
      for (int j = 1; j < 4; ++j) es.unite(hex_edges[h][4 * a], hex_edges[h][4 * a + j]);
  for (const auto& qe : quad_edges) {
    es.unite(qe[0], qe[2]);
    es.unite(qe[1], qe[3]);
  }
  std::vector<U> sheet_of_root(edge_nodes.size(), kNone);
  auto sheet_of_edge = [&](U e) {
    U r = es.find(e);
    if (sheet_of_root[r] == kNone) {
      sheet_of_root[r] = static_cast<U>(stc.sheets.size());
      stc.sheets.emplace_back();
    }
    return SheetId(sheet_of_root[r]);
  };
  auto edge_of = [&](U a, U b) {
    auto it = edge_index.find(pair_key(a, b));
    if (it == edge_index.end()) throw MeshError(fmt::format("stc_of: edge n{}-n{} is in no hex", a, b));
    return it->second;
  };
  // --- faces (STC edges)
  std::unordered_map<std::array<U, 4>, U, FaceKeyHash> face_index;
  face_index.reserve(nh * 4);
  std::vector<std::array<U, 6>> hex_faces(nh);
  for (std::size_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) {
      Quad q = hm.face_nodes(HexId(h), f);
      auto [it, ins] = face_index.try_emplace(face_key(q), static_cast<U>(stc.edges.size()));
      if (ins) {
        StcEdge e;
        e.nodes = q;
        e.hexes = {HexId(h), HexId()};
        stc.edges.push_back(e);
      } else {
        StcEdge& e = stc.edges[it->second];
        if (e.hexes[1].valid()) throw MeshError(fmt::format("stc_of: a face of hex {} is in three hexes", h));
        e.hexes[1] = HexId(h);
      }
      hex_faces[h][f] = it->second;
    }
  for (QuadId q : id_range<QuadId>(surface.num_quads())) {
    auto it = face_index.find(face_key(surface.quad(q)));
    if (it == face_index.end()) {  // partial weave: a bare whisker still on the front
      it = face_index.try_emplace(face_key(surface.quad(q)), static_cast<U>(stc.edges.size())).first;
      StcEdge e;
      e.nodes = surface.quad(q);
      stc.edges.push_back(e);
    }
    stc.edges[it->second].quad = q;
    stc.edges[it->second].nodes = surface.quad(q);
  }
  // --- chords
  Dsu cs(stc.edges.size());
  for (std::size_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) cs.unite(hex_faces[h][f], hex_faces[h][hexdesc::opposite_face[f]]);
  std::vector<U> chord_of_root(stc.edges.size(), kNone);
  // number chords by their first boundary face (surface quad order), then the rest
  std::vector<U> quad_face(surface.num_quads());
  for (QuadId q : id_range<QuadId>(surface.num_quads())) quad_face[q.idx()] = face_index.at(face_key(surface.quad(q)));
  auto assign_chord = [&](U f) {
    U r = cs.find(f);
    if (chord_of_root[r] == kNone) {
      chord_of_root[r] = static_cast<U>(stc.chords.size());
      stc.chords.emplace_back();
      stc.chords.back().blind = true;
    }
    return chord_of_root[r];
  };
  for (U f : quad_face) assign_chord(f);
  for (U f = 0; f < stc.edges.size(); ++f) assign_chord(f);
  for (U f = 0; f < stc.edges.size(); ++f) {
    StcEdge& e = stc.edges[f];
    e.chord = ChordId(chord_of_root[cs.find(f)]);
    e.sheets[0] = sheet_of_edge(edge_of(e.nodes[0].v, e.nodes[1].v));
    e.sheets[1] = sheet_of_edge(edge_of(e.nodes[1].v, e.nodes[2].v));
    if (e.quad.valid()) stc.chords[e.chord.idx()].blind = false;
  }
  // --- whiskers: the front of a partial weave (hex faces on one hex only that are not surface quads, and surface
  // quads in no hex); empty for a complete weave
  for (U f = 0; f < stc.edges.size(); ++f) {
    const StcEdge& e = stc.edges[f];
    bool bare = e.quad.valid() && !e.hexes[0].valid();
    bool open = !e.quad.valid() && !e.hexes[1].valid();
    if (bare || open) stc.whiskers.push_back(f);
  }
  // --- vertices
  stc.vertices.resize(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    StcVertex& v = stc.vertices[h];
    v.hex = HexId(h);
    v.nodes = hm.hex(HexId(h));
    for (int a = 0; a < 3; ++a) {
      v.sheets[a] = sheet_of_edge(hex_edges[h][4 * a]);
      int f = a == 0 ? 3 : a == 1 ? 0 : 4;  // a face normal to axis a
      v.chords[a] = stc.edges[hex_faces[h][f]].chord;
      for (int j = 0; j < 4; ++j) v.cyclic[a][j] = hex_faces[h][kAround[a][j]];
      stc.sheets[v.sheets[a].idx()].vertices.push_back({HexId(h), a});
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < a; ++b)
        if (v.sheets[a] == v.sheets[b]) stc.sheets[v.sheets[a].idx()].self_intersecting = true;
  }
  // --- ordered chords
  std::vector<bool> used(stc.edges.size(), false);
  auto walk = [&](U f0) {
    Chord& c = stc.chords[stc.edges[f0].chord.idx()];
    c.sheets = stc.edges[f0].sheets;
    c.self_intersecting = c.sheets[0] == c.sheets[1];
    U f = f0;
    HexId from;
    for (std::size_t guard = 0; guard <= stc.edges.size(); ++guard) {
      used[f] = true;
      c.edges.push_back(f);
      const StcEdge& e = stc.edges[f];
      HexId h = e.hexes[0] == from ? e.hexes[1] : e.hexes[0];
      if (!h.valid() || (f != f0 && !e.quad.valid() && !e.hexes[1].valid())) return;  // surface or front
      int k = 0;
      while (hex_faces[h.idx()][k] != f) ++k;
      U nf = hex_faces[h.idx()][hexdesc::opposite_face[k]];
      c.vertices.push_back(h);
      from = h;
      if (nf == f0) {  // closed chord
        return;
      }
      f = nf;
    }
  };
  for (U f : quad_face)
    if (!used[f]) walk(f);
  for (U f = 0; f < stc.edges.size(); ++f)
    if (!used[f]) walk(f);
  for (std::size_t c = 0; c < stc.chords.size(); ++c) {
    const Chord& ch = stc.chords[c];
    for (int d = 0; d < (ch.self_intersecting ? 1 : 2); ++d) {
      SheetId s = ch.sheets[d];
      stc.sheets[s.idx()].sheetchords.push_back(static_cast<U>(stc.sheetchords.size()));
      stc.sheetchords.push_back({ChordId(c), s, ch.sheets[1 - d]});
      if (ch.self_intersecting) stc.sheets[s.idx()].self_intersecting = true;
    }
  }
  // --- loops on sheets
  for (std::size_t l = 0; l < stc.loops.size(); ++l) {
    Loop& lp = stc.loops[l];
    const LoopStep& st = lp.steps.front();
    const Quad& q = surface.quad(st.quad);
    lp.sheet = sheet_of_edge(edge_of(q[st.entry].v, q[(st.entry + 1) % 4].v));
    stc.sheets[lp.sheet.idx()].loops.push_back(LoopId(l));
    if (lp.self_intersections) stc.sheets[lp.sheet.idx()].self_intersecting = true;
  }
  // --- 2-cells: faces around every edge in cyclic order
  std::vector<std::vector<U>> edge_faces(edge_nodes.size());
  for (U f = 0; f < stc.edges.size(); ++f)
    for (int k = 0; k < 4; ++k)
      edge_faces[edge_of(stc.edges[f].nodes[k].v, stc.edges[f].nodes[(k + 1) % 4].v)].push_back(f);
  stc.cells.resize(edge_nodes.size());
  for (U e = 0; e < edge_nodes.size(); ++e) {
    Cell2& c = stc.cells[e];
    c.nodes = {NodeId(edge_nodes[e][0]), NodeId(edge_nodes[e][1])};
    c.sheet = sheet_of_edge(e);
    const auto& fs = edge_faces[e];
    U start = fs[0];
    for (U f : fs)
      if (stc.edges[f].quad.valid()) { start = f; c.boundary = true; break; }
    U f = start;
    HexId from;
    for (std::size_t guard = 0; guard <= fs.size(); ++guard) {
      c.edges.push_back(f);
      const StcEdge& se = stc.edges[f];
      HexId h = se.hexes[0] == from ? se.hexes[1] : se.hexes[0];
      if (!h.valid()) break;
      U nf = kNone;
      for (int k = 0; k < 6; ++k) {
        U g = hex_faces[h.idx()][k];
        if (g != f && std::find(fs.begin(), fs.end(), g) != fs.end()) nf = g;
      }
      if (nf == kNone || nf == start) break;
      from = h;
      f = nf;
    }
  }
  return stc;
}

}  // namespace hexloom::weave

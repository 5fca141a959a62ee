#pragma once
/// @file stc.hpp
/// The Spatial Twist Continuum (Murdoch et al.; Tautges, Blacker & Mitchell 1996), explicit and inspectable.
///
/// Dictionary (seed paper, Table 1): STC vertex = hex, STC edge = face, STC 2-cell = edge, STC 3-cell = node.
/// A loop is an ordered cycle of surface quads pairwise sharing opposite edges; a sheet holds one loop or
/// several (merged sheet) or none; a chord is the intersection of two sheets (a column of hexes) and has one
/// sheetchord on each of them. A whisker is the last STC edge of a chord on the advancing front.
///
/// The same structure describes the initial STC (built from a closed quad mesh: every chord is one bare
/// whisker) and the final STC of a woven hex mesh (chords are full columns).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/weave/ids.hpp"

namespace hexloom::weave {

/// One step of a loop: the loop enters `quad` through edge slot `entry` and leaves through (entry+2)%4.
struct LoopStep {
  QuadId quad;
  std::int8_t entry = -1;
};

/// A loop of surface quads. `self_intersecting` when it passes through one quad twice.
struct Loop {
  SheetId sheet;
  std::vector<LoopStep> steps;
  std::uint32_t self_intersections = 0;  ///< number of quads the loop passes twice
};

/// An STC edge, dual to a mesh face. Boundary faces have `hexes[1]` invalid and `quad` valid.
struct StcEdge {
  std::array<NodeId, 4> nodes{};       ///< face nodes (outward of hexes[0])
  std::array<HexId, 2> hexes{};        ///< the STC vertices at its ends (hexes[1] invalid on the boundary)
  QuadId quad;                         ///< the surface quad, for boundary faces
  ChordId chord;                       ///< the chord it belongs to
  std::array<SheetId, 2> sheets{};     ///< sheets crossing it: [0] through edges 0-1/2-3, [1] through 1-2/3-0
};

/// An STC vertex, dual to a hex: the crossing of three sheets (and three chords). On a self-intersecting
/// sheet the vertex appears twice or three times.
struct StcVertex {
  HexId hex;
  std::array<NodeId, 8> nodes{};  ///< the hex's nodes (hexdesc order)
  std::array<SheetId, 3> sheets{};  ///< sheets[a]: the sheet crossed by the hex edges parallel to local axis a
  std::array<ChordId, 3> chords{};  ///< chords[a]: the chord through the two hex faces normal to axis a
  /// Cyclic order of the STC edges (face indices into Stc::edges) around axis a: the four faces the sheet
  /// `sheets[a]` passes through at this vertex, in the order a sheet diagram draws them.
  std::array<std::array<std::uint32_t, 4>, 3> cyclic{};
};

/// A chord: an alternating sequence edge, vertex, edge, ... along a column of hexes.
struct Chord {
  std::array<SheetId, 2> sheets{};     ///< the two sheets it is the intersection of (equal if self-intersecting)
  std::vector<std::uint32_t> edges;    ///< STC edges in order (indices into Stc::edges)
  std::vector<HexId> vertices;         ///< STC vertices in order (vertices[i] between edges[i] and edges[i+1])
  bool blind = false;                  ///< never reaches the surface (closed ring inside the volume)
  bool self_intersecting = false;      ///< both sheets are the same sheet
  bool is_whisker_only() const { return vertices.empty(); }
};

/// The representation of a chord on one of its sheets.
struct SheetChord {
  ChordId chord;
  SheetId sheet;
  SheetId other;  ///< the other sheet of the chord (the label drawn inside the loop)
};

/// An STC 2-cell, dual to a mesh edge: the cyclic list of STC edges (faces) around that edge, on `sheet`.
struct Cell2 {
  SheetId sheet;
  std::array<NodeId, 2> nodes{};
  std::vector<std::uint32_t> edges;  ///< faces around the edge, in cyclic order (boundary faces at both ends)
  bool boundary = false;             ///< the mesh edge is on the surface (uncompleted 2-cell at the loop)
};

/// A whisker sheet.
struct Sheet {
  std::vector<LoopId> loops;              ///< surface loops (several: merged sheet; none: interior sheet)
  std::vector<std::uint32_t> sheetchords;  ///< indices into Stc::sheetchords
  /// (hex, axis) pairs: the STC vertices on this sheet, a hex twice or thrice on a self-intersecting sheet.
  std::vector<std::pair<HexId, int>> vertices;
  bool self_intersecting = false;
  bool merged() const { return loops.size() > 1; }
};

/// The whole STC.
struct Stc {
  std::vector<Loop> loops;
  std::vector<Sheet> sheets;
  std::vector<Chord> chords;
  std::vector<SheetChord> sheetchords;
  std::vector<StcEdge> edges;
  std::vector<StcVertex> vertices;
  std::vector<Cell2> cells;
  /// Whiskers: STC edges on the advancing front. In the initial STC every surface quad; in a complete weave none.
  std::vector<std::uint32_t> whiskers;
  /// Surface quad -> its two loop passages: loop_of[q][d] is the loop crossing edges d and d+2 of quad q.
  std::vector<std::array<LoopId, 2>> loop_of;

  [[nodiscard]] std::size_t num_self_intersecting_sheets() const;
  [[nodiscard]] std::size_t num_merged_sheets() const;
  [[nodiscard]] std::size_t num_blind_chords() const;
  [[nodiscard]] std::size_t num_self_intersecting_chords() const;
};

/// Loops of a closed quad mesh, walked across opposite edges. loop_of (out) gets the two passages of every quad.
/// @pre every edge of `surface` is in exactly two quads (throws MeshError naming the edge otherwise).
std::vector<Loop> surface_loops(const QuadMesh& surface, std::vector<std::array<LoopId, 2>>& loop_of);

/// Step 1 of the seed algorithm: initial loops, one sheet per loop, one chord per quad with its two
/// sheetchords; every quad is a bare whisker. Edges/cells cover the surface only, there are no vertices.
Stc initial_stc(const QuadMesh& surface);

/// The STC of a hex mesh whose boundary is `surface` (same node ids 0..n-1): sheets, chords (ordered), 2-cells,
/// vertices with cyclic orders, and the surface loops attached to their sheets. Loops that belong to one
/// sheet make a merged sheet. For a partial weave (some quads in no hex) the unwoven front is listed in
/// `whiskers`: surface quads in no hex and hex faces on one hex that are not surface quads.
Stc stc_of(const HexMesh& hexes, const QuadMesh& surface);

}  // namespace hexloom::weave

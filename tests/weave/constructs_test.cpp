// Special constructs of whisker weaving on small hand-built cases with known answers.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/weave/closure.hpp"
#include "hexloom/weave/diagram.hpp"
#include "hexloom/weave/sample_surfaces.hpp"
#include "hexloom/weave/weave.hpp"
#include "mesh_checks.hpp"

using namespace hexloom;
namespace ww = hexloom::weave;

namespace {
/// Number of distinct edge neighbours and of hexes at node n.
std::pair<std::size_t, std::size_t> node_degree(const HexMesh& m, NodeId n) {
  std::set<std::uint32_t> nb;
  std::size_t hexes = 0;
  for (const Hex& h : m.hexes()) {
    bool in = false;
    for (const auto& e : hexdesc::edge_nodes) {
      if (h[e[0]] == n) nb.insert(h[e[1]].v), in = true;
      if (h[e[1]] == n) nb.insert(h[e[0]].v), in = true;
    }
    hexes += in ? 1 : 0;
  }
  return {nb.size(), hexes};
}
struct Silence {
  Silence() { log::set_level(log::Level::Error); }
  ~Silence() { log::set_level(log::Level::Info); }
};
}  // namespace

TEST(WeaveConstructs, LBlockWeavesIntoItsStructuredCount) {
  for (auto [n, m] : {std::pair{1, 1}, std::pair{2, 3}, std::pair{3, 2}}) {
    QuadMesh s = ww::l_block_surface(n, m);
    ww::WeaveResult r = ww::weave(s);
    ASSERT_TRUE(r.complete) << r.report;
    EXPECT_EQ(r.stats.hexes, static_cast<std::size_t>(3 * n * n * m));
    auto nv = ww::node_valences(r.hexes, s.num_nodes());
    EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
    EXPECT_EQ(r.stats.blind_chords + r.stats.merged_sheets + r.stats.knives, 0u);
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(WeaveConstructs, TBlockWeavesIntoItsStructuredCount) {
  for (auto [n, m] : {std::pair{1, 1}, std::pair{1, 2}, std::pair{2, 3}}) {
    QuadMesh s = ww::t_block_surface(n, m);
    ww::WeaveResult r = ww::weave(s);
    ASSERT_TRUE(r.complete) << r.report;
    EXPECT_EQ(r.stats.hexes, static_cast<std::size_t>(5 * n * n * m));  // bar 3n*n*m + stem n*2n*m
    auto nv = ww::node_valences(r.hexes, s.num_nodes());
    EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(WeaveConstructs, ValenceThreeAndFiveSurfaceNodesGiveIrregularInteriorEdges) {
  // A k-gon prism whose caps have a centre node of valence k: the known mesh has k hexes per layer around an
  // axis of interior edges of valence k. Rule 1 forbids crossing at the flat cap centres.
  for (int k : {3, 5, 6})
    for (int m : {1, 3}) {
      QuadMesh s = ww::prism_surface(k, m);
      ww::WeaveResult r = ww::weave(s);
      ASSERT_TRUE(r.complete) << r.report;
      EXPECT_EQ(r.stats.hexes, static_cast<std::size_t>(k * m));
      EXPECT_EQ(r.stats.sheets, static_cast<std::size_t>(k + m));
      EXPECT_EQ(r.hexes.num_nodes(), s.num_nodes() + static_cast<std::size_t>(m - 1));  // the axis nodes
      for (std::size_t v = s.num_nodes(); v < r.hexes.num_nodes(); ++v) {
        auto [edges, hexes] = node_degree(r.hexes, NodeId(v));
        EXPECT_EQ(edges, static_cast<std::size_t>(k + 2));
        EXPECT_EQ(hexes, static_cast<std::size_t>(2 * k));
      }
      EXPECT_EQ(r.stats.knives, 0u);
      EXPECT_TRUE(check_valid(r.hexes, &s).empty());
      EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
    }
}

TEST(WeaveConstructs, CylinderWithOGridCapsNeedsABlindChord) {
  // Mapped side, non-mapped caps: the weave closes with a ring of hexes whose chord never reaches the surface
  // (the seed paper's blind chord around an end cap).
  for (auto [k, m] : {std::pair{2, 3}, std::pair{3, 4}, std::pair{4, 2}}) {
    QuadMesh s = ww::cylinder_surface(k, m);
    ww::WeaveResult r = ww::weave(s);
    ASSERT_TRUE(r.complete) << r.report;
    EXPECT_EQ(r.stats.knives, 0u);
    EXPECT_GT(r.stats.blind_chord_hexes, 0u);
    EXPECT_GE(r.stats.blind_chords, 1u);
    EXPECT_EQ(r.stc.num_blind_chords(), r.stats.blind_chords);
    EXPECT_EQ(r.stc.chords.size(), r.stats.chords);
    EXPECT_EQ(r.stc.sheets.size(), r.stats.sheets);
    for (const ww::Chord& c : r.stc.chords) {
      if (!c.blind) continue;
      EXPECT_EQ(c.edges.size(), c.vertices.size());  // a closed ring: as many faces as hexes
      for (auto e : c.edges) EXPECT_FALSE(r.stc.edges[e].quad.valid());
    }
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(WeaveConstructs, RollbacksAreExact) {
  // The same weave with the expensive invariant check after every move (which also rolls back any move that
  // would break the front) gives identical connectivity, and moves were rolled back along the way.
  for (const QuadMesh& s : {ww::l_block_surface(2, 3), ww::cylinder_surface(3, 4), ww::prism_surface(5, 3)}) {
    ww::WeaveOptions checked;
    checked.check_invariants = true;
    ww::WeaveResult a = ww::weave(s), b = ww::weave(s, checked);
    ASSERT_TRUE(a.complete && b.complete);
    EXPECT_EQ(ww::connectivity_signature(a.hexes), ww::connectivity_signature(b.hexes));
    EXPECT_EQ(a.stats.rejected_moves, b.stats.rejected_moves);
    EXPECT_TRUE(check_valid(b.hexes, &s).empty());
  }
}

TEST(WeaveStall, IrregularCubeReportsTheUnwovenFront) {
  Silence quiet;
  QuadMesh s = ww::irregular_cube_surface(4);
  ww::WeaveResult r = ww::weave(s);
  if (r.complete) {
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    return;
  }
  EXPECT_GT(r.front_faces, 0u);
  EXPECT_NE(r.report.find("weave stalled"), std::string::npos);
  EXPECT_NE(r.report.find("whisker f"), std::string::npos);
  EXPECT_NE(r.report.find("sheets involved"), std::string::npos);
  EXPECT_EQ(r.front_faces % 2, 0u);  // parity: the front stays an even quad surface
  EXPECT_EQ(r.stc.whiskers.size(), r.front_faces);  // the partial STC's whiskers are the unwoven front
  EXPECT_EQ(r.stc.vertices.size(), r.stats.hexes);
  auto dir = std::filesystem::temp_directory_path() / "hexloom_weave_stall";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(ww::write_sheet_diagrams(r.stc, (dir / "sheet").string()).size(), r.stc.sheets.size());
  EXPECT_NE(ww::dump_stc(r.stc).find("whiskers:"), std::string::npos);
  EXPECT_TRUE(check_valid(r.hexes).empty());  // the partial mesh itself is a valid hex complex
}

TEST(WeaveConstructs, RemovedHexSeamsKeepTheFrontConsistent) {
  // On the irregular cube, fronts meet one layer out of step: a new whisker repeats two edges of an interior
  // face. The hex in front of that face is taken back and the faces are seamed. With the invariant check after
  // every move, any inconsistency would roll the move back; the counts must agree with the hexes kept.
  Silence quiet;
  QuadMesh s = ww::irregular_cube_surface(4);
  ww::WeaveOptions checked;
  checked.check_invariants = true;
  ww::WeaveResult r = ww::weave(s, checked);
  EXPECT_GT(r.stats.removed_hex_seams, 0u);
  EXPECT_EQ(r.stats.hexes, r.stats.crossings + r.stats.blind_chord_hexes - r.stats.removed_hex_seams);
  ww::WeaveOptions off = checked;
  off.removed_hex_seams = false;
  ww::WeaveResult q = ww::weave(s, off);
  EXPECT_EQ(q.stats.removed_hex_seams, 0u);
  EXPECT_TRUE(check_valid(r.hexes, r.complete ? &s : nullptr).empty());
  EXPECT_TRUE(check_valid(q.hexes, q.complete ? &s : nullptr).empty());
}

TEST(SheetDiagrams, OneSvgPerSheetAndATextDump) {
  QuadMesh s = ww::brick_surface(2, 2, 3);
  ww::WeaveResult r = ww::weave(s);
  ASSERT_TRUE(r.complete);
  auto dir = std::filesystem::temp_directory_path() / "hexloom_weave_diagrams";
  std::filesystem::create_directories(dir);
  auto files = ww::write_sheet_diagrams(r.stc, (dir / "sheet").string());
  EXPECT_EQ(files.size(), 7u);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<svg"), std::string::npos) << f;
  }
  // layout: a z-sheet of a 2x2x3 brick has a loop of 8 faces and 4 STC vertices joined by 4 interior segments
  for (std::size_t sh = 0; sh < r.stc.sheets.size(); ++sh) {
    ww::SheetLayout L = ww::sheet_layout(r.stc, ww::SheetId(sh));
    std::size_t loop_len = r.stc.loops[r.stc.sheets[sh].loops[0].idx()].steps.size();
    EXPECT_EQ(L.loop_points.size(), loop_len);
    EXPECT_EQ(L.vertex_points.size(), r.stc.sheets[sh].vertices.size());
    std::size_t to_loop = 0;
    for (const auto& sg : L.segments) to_loop += (sg.a < 0 || sg.b < 0) ? 1 : 0;
    EXPECT_EQ(to_loop, loop_len);  // every loop face starts one sheetchord
  }
  std::string dump = ww::dump_stc(r.stc);
  EXPECT_NE(dump.find("STC: 7 loops, 7 sheets"), std::string::npos) << dump.substr(0, 200);
  EXPECT_NE(dump.find("chord c0 = "), std::string::npos);
  EXPECT_NE(dump.find("vertex h11"), std::string::npos);
  EXPECT_THROW(ww::write_sheet_diagrams(r.stc, "/nonexistent-dir/x/sheet"), Error);
  for (auto fmt : {ww::DiagramFormat::Png, ww::DiagramFormat::Pdf}) {
    auto more = ww::write_sheet_diagrams(r.stc, (dir / "sheet").string(), fmt);
    ASSERT_EQ(more.size(), 7u);
    EXPECT_GT(std::filesystem::file_size(more[0]), 1000u);
  }
  EXPECT_TRUE(check_valid(r.hexes, &s).empty());
}

TEST(WeaveInput, OpenOrMisorientedSurfacesAreRejectedWithAMessage) {
  QuadMesh open;
  for (int i = 0; i < 4; ++i) open.add_node(Vec3(i % 2, i / 2, 0));
  open.add_quad({NodeId(0), NodeId(1), NodeId(3), NodeId(2)});
  EXPECT_THROW(ww::weave(open), MeshError);
  QuadMesh cube = ww::brick_surface(1, 1, 1), flipped;
  for (NodeId n : id_range<NodeId>(cube.num_nodes())) flipped.add_node(cube.position(n));
  for (QuadId q : id_range<QuadId>(cube.num_quads())) {
    Quad k = cube.quad(q);
    if (q.v == 0) std::swap(k[1], k[3]);
    flipped.add_quad(k);
  }
  try {
    ww::weave(flipped);
    ADD_FAILURE() << "a misoriented quad was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("weave:"), std::string::npos);
  }
}

TEST(SheetDiagrams, InitialStcDumpListsEveryWhisker) {
  QuadMesh s = ww::prism_surface(3, 1);
  ww::Stc stc = ww::initial_stc(s);
  std::string dump = ww::dump_stc(stc);
  EXPECT_NE(dump.find("12 whiskers"), std::string::npos);
  EXPECT_NE(dump.find("whiskers: e0"), std::string::npos);
}

TEST(WeaveConstructs, CubeWithPillowedPatchesOnEveryFaceWeavesCompletely) {
  // Every face has four valence-3 and four valence-5 nodes (the corners of a pillowed patch): the sheet the
  // patch rings trace must be woven inside as a sheet wrapped around a block, with folds at the patch corners.
  for (auto [n, k] : {std::pair{4, 2}, std::pair{6, 2}, std::pair{6, 4}, std::pair{5, 1}}) {
    QuadMesh s = ww::pillowed_patch_cube_surface(n, k);
    ASSERT_TRUE(check_valid(s, true).empty()) << n << "/" << k;
    std::map<std::size_t, std::size_t> valence;
    for (NodeId v : id_range<NodeId>(s.num_nodes())) ++valence[s.node_quads(v).size()];
    EXPECT_EQ(valence[3], 6u * 4 + 8u) << n << "/" << k;  // the patches' inner corners and the cube's corners
    EXPECT_EQ(valence[5], 6u * 4) << n << "/" << k;
    EXPECT_EQ(ww::loop_self_crossings([&] {
                std::vector<ww::CavityQuad> q;
                for (const Quad& x : s.quads()) q.push_back({x[0].v, x[1].v, x[2].v, x[3].v});
                return q;
              }()),
              0u);
    log::set_level(log::Level::Error);
    ww::WeaveResult r = ww::weave(s);
    log::set_level(log::Level::Info);
    std::printf("pillowed-patch cube %d/%d: %zu quads -> %s, %zu hexes, %zu sheets (%zu merged), %zu blind chords, "
                "%zu closed cavities, %zu knives\n",
                n, k, s.num_quads(), r.complete ? "complete" : "stalled", r.stats.hexes, r.stats.sheets,
                r.stats.merged_sheets, r.stats.blind_chords, r.stats.closed_cavities, r.stats.knives);
    ASSERT_TRUE(r.complete) << n << "/" << k << "\n" << r.report;
    EXPECT_EQ(r.stats.knives, 0u);
    EXPECT_TRUE(check_valid(r.hexes, &s).empty()) << n << "/" << k;
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
    EXPECT_EQ(hexloom::weave_test::improper_hex_pairs(r.hexes), 0u);
  }
}

namespace {
/// Square ring of voxels: an (n x n x h) block without its central (k x k x h) column (n - k even), a volume of
/// genus 1 whose structured mesh has merged sheets: every z-layer is an annulus bounded by two surface loops.
QuadMesh voxel_ring(int n, int k, int h) {
  std::vector<bool> cells(static_cast<std::size_t>(n * n * h), true);
  const int lo = (n - k) / 2;
  for (int z = 0; z < h; ++z)
    for (int y = lo; y < lo + k; ++y)
      for (int x = lo; x < lo + k; ++x) cells[static_cast<std::size_t>(x + n * (y + n * z))] = false;
  return ww::voxel_surface(n, n, h, cells);
}
}  // namespace

TEST(WeaveConstructs, RingWeavesIntoItsStructuredCountWithMergedSheets) {
  // Known answer: (n^2 - k^2) h hexes; sheets: h annular z-layers (each two surface loops: merged), and per
  // direction n - k full slabs plus 2k slab pieces on either side of the hole: h + 2 (n - k + 2k) sheets.
  for (auto [n, k, h] : {std::tuple{3, 1, 1}, std::tuple{3, 1, 2}, std::tuple{4, 2, 3}, std::tuple{5, 1, 2}}) {
    SCOPED_TRACE(testing::Message() << "ring " << n << "/" << k << "/" << h);
    QuadMesh s = voxel_ring(n, k, h);
    ww::WeaveResult r = ww::weave(s);
    ASSERT_TRUE(r.complete) << r.report;
    EXPECT_EQ(r.stats.hexes, static_cast<std::size_t>((n * n - k * k) * h));
    auto nv = ww::node_valences(r.hexes, s.num_nodes());
    EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
    EXPECT_EQ(r.stats.sheets, static_cast<std::size_t>(h + 2 * (n + k)));
    EXPECT_EQ(r.stats.merged_sheets, static_cast<std::size_t>(h));
    EXPECT_EQ(r.stc.num_merged_sheets(), static_cast<std::size_t>(h));
    EXPECT_EQ(r.stats.sheet_merges, static_cast<std::size_t>(h));
    EXPECT_EQ(r.stats.blind_chords + r.stats.knives, 0u);
    EXPECT_TRUE(check_valid(r.hexes, &s).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(WeaveConstructs, RemovedHexSeamsRepairFrontsMeetingOutOfStep) {
  // Hand-built case: the 3x3x3 brick woven depth first (layer_order off) instead of in layers. A front runs
  // ahead and meets another one layer out of step: a new whisker repeats two edges of an interior face. With
  // removed-hex seams the hex in front of that face is taken back and the faces are seamed, and the weave
  // closes with no closure search (a valid but unstructured mesh); without them the same order stalls.
  Silence quiet;
  QuadMesh s = ww::brick_surface(3, 3, 3);
  ww::WeaveOptions o;
  o.layer_order = false;
  o.check_invariants = true;
  o.constructive_closure = false;
  ww::WeaveResult r = ww::weave(s, o);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_GE(r.stats.removed_hex_seams, 1u);
  EXPECT_EQ(r.stats.hexes, r.stats.crossings + r.stats.blind_chord_hexes - r.stats.removed_hex_seams);
  EXPECT_GT(r.stats.hexes, 27u);  // not the structured grid: the out-of-step fronts leave irregular nodes
  EXPECT_TRUE(check_valid(r.hexes, &s).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_EQ(hexloom::weave_test::improper_hex_pairs(r.hexes), 0u);
  o.removed_hex_seams = false;
  ww::WeaveResult q = ww::weave(s, o);
  EXPECT_FALSE(q.complete);
  EXPECT_EQ(q.stats.removed_hex_seams, 0u);
  EXPECT_TRUE(check_valid(q.hexes).empty());
  // in layer order the same brick needs none and is structured
  ww::WeaveResult l = ww::weave(s);
  EXPECT_EQ(l.stats.removed_hex_seams, 0u);
  EXPECT_EQ(l.stats.hexes, 27u);
  EXPECT_TRUE(check_valid(l.hexes, &s).empty());
}

namespace {
/// The 2x2x2 brick surface with the quad pairs at the given edges (from a face centre to an edge midpoint)
/// re-split into three quads each (ww::resplit_quad_pair): one re-split gives 25 quads, two give 26.
QuadMesh resplit_brick_surface(const std::vector<std::pair<Vec3, Vec3>>& edges) {
  QuadMesh b = ww::brick_surface(2, 2, 2);
  for (const auto& [c, m] : edges) b = ww::resplit_quad_pair(b, c, m);
  return b;
}
}  // namespace

namespace {
/// Faces used by the hexes and knives together: every surface quad must be used once, every other face twice.
/// A knife has five faces (its sixth is collapsed onto two edges, the blade). @return the knives' face counts.
std::vector<int> expect_elements_close_surface(const ww::WeaveResult& r, const QuadMesh& s) {
  std::map<std::array<std::uint32_t, 4>, int> uses;
  auto add = [&](const std::array<NodeId, 8>& n) {
    int faces = 0;
    for (const auto& fn : hexdesc::face_nodes) {
      std::array<std::uint32_t, 4> k{n[fn[0]].v, n[fn[1]].v, n[fn[2]].v, n[fn[3]].v};
      std::sort(k.begin(), k.end());
      if (std::adjacent_find(k.begin(), k.end()) != k.end()) continue;  // the collapsed face
      ++uses[k];
      ++faces;
    }
    return faces;
  };
  for (const Hex& h : r.hexes.hexes()) add({h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]});
  std::vector<int> knife_faces;
  for (const auto& k : r.knives) knife_faces.push_back(add(k));
  std::set<std::array<std::uint32_t, 4>> surface;
  for (const Quad& q : s.quads()) {
    std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v};
    std::sort(k.begin(), k.end());
    surface.insert(k);
  }
  for (const auto& [k, n] : uses) EXPECT_EQ(n, surface.count(k) ? 1 : 2);
  for (const auto& k : surface) EXPECT_EQ(uses.count(k), 1u);
  return knife_faces;
}
}  // namespace

namespace {
/// Weave `s` without and with knife formation (invariants checked after every move of the second).
std::pair<ww::WeaveResult, ww::WeaveResult> weave_without_and_with_knives(const QuadMesh& s) {
  ww::WeaveOptions o;
  o.form_knives = true;
  o.check_invariants = true;
  return {ww::weave(s), ww::weave(s, o)};
}
}  // namespace

TEST(WeaveConstructs, OddSurfaceClosesWithAnOddNumberOfKnives) {
  // The paper: "a volume bounded by an odd number of quadrilaterals can be closed using mostly hexes and an odd
  // number of knife elements". Known answer here: the 2x2x2 brick's 8 hexes plus one knife under the re-split
  // hexagon. Without knife formation the weave cannot close (no hex mesh has an odd boundary).
  QuadMesh s = resplit_brick_surface({{Vec3{1, 1, 2}, Vec3{1, 0, 2}}});
  ASSERT_EQ(s.num_quads(), 25u);
  ASSERT_TRUE(check_valid(s, true).empty()) << check_valid(s, true).front();
  Silence quiet;
  auto [off, r] = weave_without_and_with_knives(s);
  EXPECT_FALSE(off.complete);
  EXPECT_EQ(off.stats.knives, 0u);
  EXPECT_GT(off.stats.knives_prevented, 0u);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 8u);
  ASSERT_EQ(r.stats.knives, 1u);
  ASSERT_EQ(r.knives.size(), 1u);
  EXPECT_TRUE(check_valid(r.hexes).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_EQ(expect_elements_close_surface(r, s), std::vector<int>{5});
}

TEST(WeaveConstructs, EvenSurfaceWithTwoSelfCrossingsClosesWithAKnifePair) {
  // Re-splits on the faces z = 2 and x = 0: 26 quads whose loops cross themselves twice. The moves stall on a
  // 14-quad front; with knife formation the weave closes with 9 hexes and two knives (an even count, as the
  // parity argument requires). Resolving the pair into hexes is not done: the constructive closure finds no
  // fill of this 26-quad surface at budget 8000 (docs/weave.md).
  using E = std::pair<Vec3, Vec3>;
  QuadMesh s = resplit_brick_surface({E{{1, 1, 2}, {1, 0, 2}}, E{{0, 1, 1}, {0, 1, 0}}});
  ASSERT_EQ(s.num_quads(), 26u);
  ASSERT_TRUE(check_valid(s, true).empty());
  std::vector<ww::CavityQuad> sq;
  for (const Quad& q : s.quads()) sq.push_back({q[0].v, q[1].v, q[2].v, q[3].v});
  EXPECT_EQ(ww::loop_self_crossings(sq), 2u);
  Silence quiet;
  auto [off, r] = weave_without_and_with_knives(s);
  EXPECT_FALSE(off.complete);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 9u);
  EXPECT_EQ(r.stats.knives, 2u);
  EXPECT_EQ(expect_elements_close_surface(r, s), (std::vector<int>{5, 5}));
  EXPECT_TRUE(check_valid(r.hexes).empty());
}

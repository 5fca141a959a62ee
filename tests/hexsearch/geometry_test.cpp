// The slab cell S (hexsearch::slab_cell_surface / slab_cell_nodes) and the search with the rule from geometry
// (SearchOptions::positions): every glued hex placed with positive corner Jacobians.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch {
namespace {

using P = std::array<double, 3>;

/// Volume enclosed by outward quads (each as two triangles from its first node; divergence theorem).
double enclosed_volume(const std::vector<SQuad>& quads, const std::vector<P>& x) {
  double v = 0;
  auto tri = [&](const P& a, const P& b, const P& c) {
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
  };
  for (const auto& q : quads) {
    tri(x[q[0]], x[q[1]], x[q[2]]);
    tri(x[q[0]], x[q[2]], x[q[3]]);
  }
  return v;
}

/// The smallest corner scaled Jacobian of every hex (Verdict's corner table).
double min_corner(const std::vector<SHex>& hexes, const std::vector<P>& x) {
  constexpr int kCorner[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double m = 1;
  for (const auto& h : hexes)
    for (int k = 0; k < 8; ++k) {
      P e[3];
      double len = 1;
      for (int j = 0; j < 3; ++j) {
        for (int d = 0; d < 3; ++d) e[j][d] = x[h[kCorner[k][j]]][d] - x[h[k]][d];
        len *= std::sqrt(e[j][0] * e[j][0] + e[j][1] * e[j][1] + e[j][2] * e[j][2]);
      }
      const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      m = std::min(m, det / len);
    }
  return m;
}

std::vector<P> unit_cube_corners() {
  std::vector<P> x;
  for (std::uint32_t c = 0; c < 8; ++c) x.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
  return x;
}

/// Positions for cube_2x2_surface(): its corners (ids 0-7, bits x y z) and every other node at the mean of its
/// neighbours along quad edges (edge midpoints and face centres of the unit cube, up to the averaging's rounding).
std::vector<P> cube_2x2_positions(const std::vector<SQuad>& s) {
  const std::uint32_t n = next_free_node(s);
  std::vector<P> p(n, {0.5, 0.5, 0.5});
  const auto corners = unit_cube_corners();
  std::copy(corners.begin(), corners.end(), p.begin());
  std::vector<std::vector<std::uint32_t>> nb(n);
  for (const auto& q : s)
    for (int k = 0; k < 4; ++k) nb[q[k]].push_back(q[(k + 1) & 3]);
  for (int it = 0; it < 200; ++it)
    for (std::uint32_t v = 8; v < n; ++v) {
      P m{0, 0, 0};
      for (auto w : nb[v])
        for (int d = 0; d < 3; ++d) m[d] += p[w][d] / double(nb[v].size());
      p[v] = m;
    }
  return p;
}

TEST(HexSearchSlabCell, IsAClosedSphereOfEighteenQuadsEnclosingTheUnitCube) {
  for (bool mirror : {false, true}) {
    const auto s = slab_cell_surface(mirror);
    const auto x = slab_cell_nodes(mirror);
    ASSERT_EQ(s.size(), 18u);
    ASSERT_EQ(x.size(), 20u);
    EXPECT_EQ(check_sphere(s), "");
    EXPECT_NEAR(enclosed_volume(s, x), 1.0, 1e-12) << "mirror " << mirror;  // outward quads around the unit cube
    std::map<std::uint32_t, int> valence;
    for (const auto& q : s)
      for (auto n : q) ++valence[n];
    int v3 = 0, v4 = 0;
    for (auto [n, v] : valence) (v == 3 ? v3 : v == 4 ? v4 : v) += 1;
    EXPECT_EQ(v3, 8);   // the 4 top corners, the 2 off-diagonal bottom corners, the 2 triangle centroids
    EXPECT_EQ(v4, 12);  // no node of valence 2 (the geode lens has two) and none above 4
  }
  // top 2x2: 4 quads at z = 1; each side 2 full-height quads; bottom 6 quads at z = 0
  const auto s = slab_cell_surface();
  const auto x = slab_cell_nodes();
  int top = 0, bottom = 0, full_height = 0;
  for (const auto& q : s) {
    int z0 = 0, z1 = 0;
    for (auto n : q) (x[n][2] == 0 ? z0 : z1) += 1;
    if (z1 == 4) ++top;
    if (z0 == 4) ++bottom;
    if (z0 == 2 && z1 == 2) ++full_height;
  }
  EXPECT_EQ(top, 4);
  EXPECT_EQ(bottom, 6);
  EXPECT_EQ(full_height, 8);
  // S is achiral: its mirror image (the other bottom diagonal) is S turned by 90 degrees about the vertical axis,
  // the same oriented surface, so one template serves both diagonals
  EXPECT_EQ(canonical_code(s), canonical_code(slab_cell_surface(true)));
  EXPECT_EQ(canonical_code(s, false), canonical_code(slab_cell_surface(true), false));
}

TEST(HexSearchSlabCell, FoldRaisesTheOffDiagonalCornersIntoAValley) {
  // b and e raised to h: the cube loses two tets of volume h / 6 under the triangles; every side stays planar
  const auto s = slab_cell_surface();
  for (double h : {0.0, 0.3, 0.5}) {
    const auto x = slab_cell_nodes(false, h);
    EXPECT_NEAR(enclosed_volume(s, x), 1.0 - h / 3.0, 1e-12) << h;
    EXPECT_EQ(x[1][2], h);
    EXPECT_EQ(x[3][2], h);
    EXPECT_EQ(x[8][2], 0.0);  // the diagonal stays down: a valley seen from inside
    for (std::size_t q = 4; q < 12; ++q) {  // side quads: x or y constant on all four nodes
      bool x_const = true, y_const = true;
      for (auto n : s[q]) {
        x_const = x_const && x[n][0] == x[s[q][0]][0];
        y_const = y_const && x[n][1] == x[s[q][0]][1];
      }
      EXPECT_TRUE(x_const || y_const) << "side quad " << q;
    }
  }
}

TEST(HexSearchGeometry, ClosesOneHexAndTheCubeWithPositiveCorners) {
  for (bool depth_first : {false, true}) {
    {
      SearchOptions o;
      o.positions = unit_cube_corners();
      o.depth_first = depth_first;
      const auto r = search_hex_mesh(hex_surface(), 8, o);
      ASSERT_TRUE(r.closed) << r.reason;
      EXPECT_EQ(r.hexes.size(), 1u);
      EXPECT_EQ(r.positions.size(), 8u);
      EXPECT_NEAR(min_corner(r.hexes, r.positions), 1.0, 1e-12);
      EXPECT_EQ(check_mesh_of(r.hexes, hex_surface()), "");
    }
    const auto s = cube_2x2_surface();
    SearchOptions o;
    o.positions = cube_2x2_positions(s);
    o.depth_first = depth_first;
    o.seconds = 60;
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    ASSERT_TRUE(r.closed) << r.reason;
    EXPECT_EQ(r.hexes.size(), 8u);
    EXPECT_EQ(r.new_nodes, 1u);  // the cube's centre
    ASSERT_EQ(r.positions.size(), next_free_node(s) + 1u);
    for (double c : r.positions.back()) EXPECT_NEAR(c, 0.5, 0.05);
    EXPECT_GT(min_corner(r.hexes, r.positions), o.min_corner);
    EXPECT_GT(r.rejected_by_geometry, 0u);  // e.g. hexes with a face flat on a side of the cube
    EXPECT_EQ(check_mesh_of(r.hexes, s), "");
  }
}

TEST(HexSearchGeometry, RefusesAnInvertedEmbeddingAndTooFewPositions) {
  // the quads are inward when x is mirrored: the only hex they bound is inverted at every corner
  auto x = unit_cube_corners();
  for (auto& p : x) p[0] = -p[0];
  SearchOptions o;
  o.positions = x;
  const auto r = search_hex_mesh(hex_surface(), 8, o);
  EXPECT_FALSE(r.closed);
  EXPECT_GT(r.rejected_by_geometry, 0u);
  EXPECT_NE(r.reason.find("no sequence of glued hexes"), std::string::npos) << r.reason;
  o.positions.resize(5);
  const auto r2 = search_hex_mesh(hex_surface(), 8, o);
  EXPECT_FALSE(r2.closed);
  EXPECT_NE(r2.reason.find("the positions do not cover the input nodes"), std::string::npos) << r2.reason;
}

std::vector<SHex> read_hexes(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') {
      n = std::stoul(line);
      break;
    }
  std::vector<SHex> out(n);
  for (auto& h : out)
    for (auto& v : h) in >> v;
  return in ? out : std::vector<SHex>{};
}

TEST(HexSearchLinksFaces, ClosesTheKnownCellsAndRefusesThreeSharedNodes) {
  MeshTable::Options to;
  to.max_quads = 16;
  to.rule = Rule::links_faces;
  const MeshTable table = MeshTable::build(to);
  ASSERT_TRUE(table.complete());
  EXPECT_EQ(table.rule(), Rule::links_faces);
  for (const auto& [s, hexes] : {std::pair{hex_surface(), 1u}, std::pair{diced_tet_surface(), 4u}, std::pair{cube_2x2_surface(), 8u}}) {
    SearchOptions o;
    o.rule = Rule::links_faces;
    o.table = &table;
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    ASSERT_TRUE(r.closed) << r.reason;
    EXPECT_EQ(r.hexes.size(), hexes);
    EXPECT_EQ(check_mesh_of(r.hexes, s, Rule::links_faces), "");
  }
  // the manifold-links mesh of S (37 hexes, bench/hexsearch/data/manifold_slab.hexes): links fine, but two of its
  // hexes share three nodes
  const auto g = read_hexes(std::string(HEXLOOM_SOURCE_DIR) + "/bench/hexsearch/data/manifold_slab.hexes");
  ASSERT_EQ(g.size(), 37u);
  EXPECT_EQ(check_mesh_of(g, slab_cell_surface(), Rule::manifold_links), "");
  const std::string why = check_mesh_of(g, slab_cell_surface(), Rule::links_faces);
  EXPECT_NE(why.find("share 3 nodes"), std::string::npos) << why;
  // the links_faces mesh of S (50 hexes, bench/hexsearch/data/links_faces_slab.hexes) is a polyhedral complex;
  // the links_faces apex cell mesh (48 hexes) is not (two of its hexes share two nodes that are no edge of both)
  const auto lf = read_hexes(std::string(HEXLOOM_SOURCE_DIR) + "/bench/hexsearch/data/links_faces_slab.hexes");
  ASSERT_EQ(lf.size(), 50u);
  EXPECT_EQ(check_mesh_of(lf, slab_cell_surface(), Rule::complex), "");
  EXPECT_EQ(check_mesh_of(lf, slab_cell_surface(), Rule::links_faces), "");
  const auto apex = read_hexes(std::string(HEXLOOM_SOURCE_DIR) + "/bench/hexsearch/data/links_faces_apex.hexes");
  ASSERT_EQ(apex.size(), 48u);
  EXPECT_EQ(check_mesh_of(apex, apex_cell_surface(), Rule::links_faces), "");
  EXPECT_NE(check_mesh_of(apex, apex_cell_surface(), Rule::complex).find("not an edge of both"), std::string::npos);
  // a links_faces search refuses a complex table
  SearchOptions o;
  o.rule = Rule::links_faces;
  const MeshTable complex_table = MeshTable::build(MeshTable::Options{});
  o.table = &complex_table;
  const auto r = search_hex_mesh(hex_surface(), 8, o);
  EXPECT_FALSE(r.closed);
  EXPECT_NE(r.reason.find("built with the complex rule"), std::string::npos) << r.reason;
}

TEST(HexSearchResults, GoesOnAfterTheFirstMeshWhenAsked) {
  MeshTable::Options to;
  to.max_quads = 16;
  const MeshTable table = MeshTable::build(to);
  const auto s = cube_2x2_surface();  // 24 quads: not in the table, found through it
  SearchOptions o;
  o.table = &table;
  const auto one = search_hex_mesh(s, next_free_node(s), o);
  ASSERT_TRUE(one.closed) << one.reason;
  EXPECT_TRUE(one.alternatives.empty());
  o.max_results = 4;
  const auto more = search_hex_mesh(s, next_free_node(s), o);
  ASSERT_TRUE(more.closed) << more.reason;
  EXPECT_GE(more.alternatives.size(), 1u);
  EXPECT_LE(more.alternatives.size(), 3u);
  for (const auto& m : more.alternatives) {
    EXPECT_EQ(check_mesh_of(m, s), "");
    EXPECT_NE(m, more.hexes);  // other meshes than the result
  }
  EXPECT_EQ(check_mesh_of(more.hexes, s), "");
}

}  // namespace
}  // namespace hexloom::hexsearch

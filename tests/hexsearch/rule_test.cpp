// The manifold-links gluing rule (search.hpp Rule::manifold_links): every node's link a sphere or a disc without a
// digon, after every move of the table build and the search, and in check_mesh_of.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <string>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch {
namespace {

constexpr std::array<std::array<int, 4>, 6> kFaces{{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

std::vector<SQuad> faces_of(const std::vector<SHex>& hexes) {
  std::vector<SQuad> out;
  for (const auto& h : hexes)
    for (const auto& f : kFaces) out.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  return out;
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

TEST(HexSearchManifoldLinks, StrictMeshesPass) {
  EXPECT_EQ(check_mesh_of({{0, 1, 3, 2, 4, 5, 7, 6}}, hex_surface(), Rule::manifold_links), "");
  for (const auto& s : {diced_tet_surface(), cube_2x2_surface()}) {
    const auto r = search_hex_mesh(s, next_free_node(s));
    ASSERT_TRUE(r.closed) << r.reason;
    EXPECT_EQ(check_mesh_of(r.hexes, s, Rule::complex), "");
    EXPECT_EQ(check_mesh_of(r.hexes, s, Rule::manifold_links), "") << s.size() << " quads";
  }
}

TEST(HexSearchManifoldLinks, TheWeakApexMeshFailsNamingTheNode) {
  const auto g = read_hexes(std::string(HEXLOOM_SOURCE_DIR) + "/bench/hexsearch/data/weak_apex.hexes");
  ASSERT_EQ(g.size(), 25u);
  const auto s = apex_cell_surface();
  ASSERT_EQ(check_mesh_of(g, s, Rule::weak), "");
  const std::string why = check_mesh_of(g, s, Rule::manifold_links);
  std::cout << "weak apex mesh, manifold-links check: " << why << "\n";
  ASSERT_EQ(why.rfind("node ", 0), 0u) << why;
  EXPECT_TRUE(why.find("digon") != std::string::npos || why.find("not manifold") != std::string::npos ||
              why.find("is not a disc") != std::string::npos || why.find("is not a sphere") != std::string::npos)
      << why;
}

TEST(HexSearchManifoldLinks, TheStoredManifoldMeshesOfTheCellsPassItButAreNoComplexes) {
  // found by `apex_template search 24 ml24 manifold_links 300` (docs/hexsearch.md); not positive when embedded
  const std::string dir = std::string(HEXLOOM_SOURCE_DIR) + "/bench/hexsearch/data/";
  const auto apex = read_hexes(dir + "manifold_apex.hexes");
  const auto pyr = read_hexes(dir + "manifold_schneiders.hexes");
  ASSERT_EQ(apex.size(), 31u);
  ASSERT_EQ(pyr.size(), 35u);
  EXPECT_EQ(check_mesh_of(apex, apex_cell_surface(), Rule::manifold_links), "");
  EXPECT_EQ(check_mesh_of(pyr, schneiders_surface(), Rule::manifold_links), "");
  EXPECT_EQ(check_mesh_of(apex, apex_cell_surface(), Rule::complex), "hexes 1 and 12 share 3 nodes");
  EXPECT_EQ(check_mesh_of(pyr, schneiders_surface(), Rule::complex), "hexes 0 and 20 share 3 nodes");
  // one hex of the apex mesh replaced by its mirror image is no longer bounded by the cell's surface
  auto bad = apex;
  bad[0] = {bad[0][4], bad[0][5], bad[0][6], bad[0][7], bad[0][0], bad[0][1], bad[0][2], bad[0][3]};
  EXPECT_NE(check_mesh_of(bad, apex_cell_surface(), Rule::manifold_links), "");
}

TEST(HexSearchManifoldLinks, DigonAndPinchAreNamed) {
  // hex 1 shares the edges 0-1 and 0-3 of hex 0 but not the face 0-1-2-3 they span: a digon at node 0
  const std::vector<SHex> digon{{0, 1, 2, 3, 4, 5, 6, 7}, {0, 3, 8, 1, 9, 10, 11, 12}};
  const auto b = faces_of(digon);
  EXPECT_EQ(check_mesh_of(digon, b, Rule::weak), "");
  EXPECT_NE(check_mesh_of(digon, b, Rule::complex), "");
  const std::string why = check_mesh_of(digon, b, Rule::manifold_links);
  EXPECT_NE(why.find("digon: hexes 0 and 1 share the edges"), std::string::npos) << why;
  EXPECT_EQ(why.rfind("node 0 (boundary)", 0), 0u) << why;
  // two hexes meeting at one edge only: the edge's two groups share no face, the link of its nodes is pinched
  const std::vector<SHex> pinch{{0, 1, 2, 3, 4, 5, 6, 7}, {0, 1, 8, 9, 10, 11, 12, 13}};
  const std::string p = check_mesh_of(pinch, faces_of(pinch), Rule::manifold_links);
  EXPECT_NE(p.find("not manifold"), std::string::npos) << p;
  EXPECT_EQ(check_mesh_of(pinch, faces_of(pinch), Rule::complex), "");  // a complex, but not a manifold
}

TEST(HexSearchManifoldLinks, SearchAndTableEnforceTheRule) {
  MeshTable::Options o;
  o.max_quads = 16;
  o.rule = Rule::manifold_links;
  const MeshTable t = MeshTable::build(o);
  ASSERT_TRUE(t.complete());
  EXPECT_EQ(t.rule(), Rule::manifold_links);
  std::cout << "manifold-links table up to 16 quads: " << t.size() << " surfaces, at most " << t.max_hexes()
            << " hexes\n";
  SearchOptions so;
  so.table = &t;
  const auto refused = search_hex_mesh(diced_tet_surface(), 100, so);  // a complex search
  EXPECT_FALSE(refused.closed);
  EXPECT_NE(refused.reason.find("built with the manifold_links rule, not the complex rule"), std::string::npos)
      << refused.reason;
  so.rule = Rule::manifold_links;
  for (const auto& s : {hex_surface(), diced_tet_surface(), cube_2x2_surface()}) {
    const auto r = search_hex_mesh(s, next_free_node(s), so);
    ASSERT_TRUE(r.closed) << s.size() << " quads: " << r.reason;
    EXPECT_EQ(check_mesh_of(r.hexes, s, Rule::manifold_links), "");
    std::cout << s.size() << " quads: " << r.hexes.size() << " hexes (manifold-links search)\n";
  }
}

}  // namespace
}  // namespace hexloom::hexsearch

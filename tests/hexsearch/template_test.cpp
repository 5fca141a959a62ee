// The weak gluing rule (SearchOptions/MeshTable::Options::rule = Rule::weak), the 2x2x2 refinement of hex
// connectivity and the .hxt template format (hexsearch/template.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>

#include "hexloom/hexsearch/search.hpp"
#include "hexloom/hexsearch/template.hpp"

namespace hexloom::hexsearch {
namespace {

constexpr std::array<std::array<int, 4>, 6> kFaces{{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

std::vector<SQuad> faces_of(const std::vector<SHex>& hexes) {
  std::vector<SQuad> out;
  for (const auto& h : hexes)
    for (const auto& f : kFaces) out.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  return out;
}

TEST(HexSearchWeakRule, CheckMeshOfAcceptsCubeGluingsOnlyWhenAsked) {
  // two hexes whose only common nodes, 0 and 2, are a face diagonal of both: a gluing of cubes, not a complex
  const std::vector<SHex> g{{0, 1, 2, 3, 4, 5, 6, 7}, {0, 8, 2, 9, 10, 11, 12, 13}};
  const auto boundary = faces_of(g);
  EXPECT_EQ(check_mesh_of(g, boundary, Rule::weak), "");
  const std::string why = check_mesh_of(g, boundary, Rule::complex);
  EXPECT_NE(why.find("hexes 0 and 1 share two nodes that are not an edge of both"), std::string::npos) << why;
}

TEST(HexSearchWeakRule, WeakTableHoldsMoreSurfacesAndIsRefusedByAStrictSearch) {
  MeshTable::Options o;
  o.max_quads = 18;
  const MeshTable strict = MeshTable::build(o);
  o.rule = Rule::weak;
  const MeshTable weak = MeshTable::build(o);
  ASSERT_TRUE(strict.complete());
  ASSERT_TRUE(weak.complete());
  EXPECT_EQ(strict.rule(), Rule::complex);
  EXPECT_EQ(weak.rule(), Rule::weak);
  EXPECT_GT(weak.size(), strict.size());  // 58 and 35 surfaces measured
  std::cout << "tables up to 18 quads: strict " << strict.size() << ", weak " << weak.size() << " surfaces\n";

  SearchOptions so;
  so.table = &weak;
  const auto refused = search_hex_mesh(diced_tet_surface(), 100, so);
  EXPECT_FALSE(refused.closed);
  EXPECT_NE(refused.reason.find("built with the weak rule, not the complex rule"), std::string::npos) << refused.reason;
  // the weak search with the weak table closes the diced tet; its result passes the weak check
  so.rule = Rule::weak;
  const auto tet = diced_tet_surface();
  const auto r = search_hex_mesh(tet, next_free_node(tet), so);
  ASSERT_TRUE(r.closed) << r.reason;
  EXPECT_EQ(check_mesh_of(r.hexes, tet, Rule::weak), "");
}

TEST(HexSearchRefine, OneHexBecomesTheTwoByTwoByTwoCube) {
  const std::vector<SHex> one{{0, 1, 3, 2, 4, 5, 7, 6}};
  const auto s = hex_surface();
  ASSERT_EQ(check_mesh_of(one, s), "");
  const Refinement r = refine_2x2x2(one, s);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.hexes.size(), 8u);
  EXPECT_EQ(r.node_count, 27u);
  EXPECT_EQ(r.quads.size(), 24u);
  EXPECT_EQ(check_mesh_of(r.hexes, r.quads), "");
  EXPECT_EQ(canonical_code(r.quads), canonical_code(cube_2x2_surface()));
  EXPECT_EQ(canonical_code(refine_surface_2x2(s)), canonical_code(cube_2x2_surface()));
  // parents: 12 edges, 6 faces, 1 hex centre
  std::map<std::size_t, int> by_size;
  for (const auto& p : r.parents) ++by_size[p.size()];
  EXPECT_EQ(by_size[2], 12);
  EXPECT_EQ(by_size[4], 6);
  EXPECT_EQ(by_size[8], 1);
}

TEST(HexSearchRefine, RefinedDicedTetIsAComplexBoundedByTheRefinedSurface) {
  const auto tet = diced_tet_surface();
  const auto r0 = search_hex_mesh(tet, next_free_node(tet));
  ASSERT_TRUE(r0.closed) << r0.reason;
  const Refinement r = refine_2x2x2(r0.hexes, tet);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.hexes.size(), 8 * r0.hexes.size());
  EXPECT_EQ(check_mesh_of(r.hexes, r.quads), "");
  EXPECT_EQ(canonical_code(r.quads), canonical_code(refine_surface_2x2(tet)));
  // a quad that is no face of the mesh is named
  auto wrong = tet;
  wrong[0] = {0, 1, 2, 3};
  EXPECT_EQ(refine_2x2x2(r0.hexes, wrong).error, "quad 0 is not a face of any hex");
}

TEST(HexSearchTemplate, FormatAndParseRoundTrip) {
  HexTemplate t;
  t.name = "one_hex";
  for (int k = 0; k < 8; ++k) t.nodes.push_back({double(k & 1), double(k >> 1 & 1), double(k >> 2) + 1e-17 * k});
  t.quads = hex_surface();
  t.hexes = {{0, 1, 3, 2, 4, 5, 7, 6}};
  const std::string text = format_template(t, "a comment\nover two lines");
  HexTemplate back;
  std::string why;
  ASSERT_TRUE(parse_template(text, back, &why)) << why;
  EXPECT_EQ(back.name, t.name);
  EXPECT_EQ(back.nodes, t.nodes);
  EXPECT_EQ(back.quads, t.quads);
  EXPECT_EQ(back.hexes, t.hexes);
}

TEST(HexSearchTemplate, ParseErrorsNameTheLine) {
  HexTemplate t;
  std::string why;
  EXPECT_FALSE(parse_template("hxt 2\n", t, &why));
  EXPECT_EQ(why, "line 1: expected 'hxt 1'");
  EXPECT_FALSE(parse_template("hxt 1\nnodes 1\n0 0 0\nquads 1\n0 0 0 7\n", t, &why));
  EXPECT_EQ(why, "line 5: node id 7 out of range (nodes must come first)");
  EXPECT_FALSE(parse_template("hxt 1\nnodes 1\n0 0 x\n", t, &why));
  EXPECT_EQ(why, "line 3: expected a coordinate");
  EXPECT_FALSE(parse_template("hxt 1\nnodes 1\n0 0 0\nquads 0\n", t, &why));
  EXPECT_EQ(why, "line 4: a template needs 'nodes', 'quads' and 'hexes'");
  EXPECT_FALSE(load_template("/nonexistent/dir/x.hxt", t, &why));
  EXPECT_EQ(why, "/nonexistent/dir/x.hxt: cannot be read");
}

}  // namespace
}  // namespace hexloom::hexsearch

// The small-surface hex search (hexsearch/search.hpp) on surfaces whose answer is known
// (closure-constructions.md §4), and on random quad spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch {
namespace {


std::vector<SQuad> relabel_rotate(const std::vector<SQuad>& q, std::uint32_t shift) {
  std::vector<SQuad> out;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& f = q[(i * 7 + 3) % q.size()];  // a permutation of the quads when gcd(7, n) = 1
    const std::size_t r = i % 4;
    out.push_back({f[r] * 3 + shift, f[(r + 1) & 3] * 3 + shift, f[(r + 2) & 3] * 3 + shift, f[(r + 3) & 3] * 3 + shift});
  }
  return out;
}

std::vector<SQuad> mirrored(const std::vector<SQuad>& q) {
  std::vector<SQuad> out;
  for (const auto& f : q) out.push_back({f[0], f[3], f[2], f[1]});
  return out;
}

TEST(HexSearchSurfaces, KnownSurfacesAreSpheres) {
  for (const auto& s : {hex_surface(), diced_tet_surface(), cube_2x2_surface(), apex_cell_surface(), schneiders_surface()})
    EXPECT_EQ(check_sphere(s), "");
  EXPECT_EQ(hex_surface().size(), 6u);
  EXPECT_EQ(diced_tet_surface().size(), 12u);
  EXPECT_EQ(cube_2x2_surface().size(), 24u);
  EXPECT_EQ(apex_cell_surface().size(), 8u);
  EXPECT_EQ(schneiders_surface().size(), 16u);
}

TEST(HexSearchSurfaces, CheckNamesWhatIsWrong) {
  auto open = hex_surface();
  open.pop_back();
  EXPECT_NE(check_sphere(open).find("is open"), std::string::npos) << check_sphere(open);
  auto flipped = hex_surface();
  flipped[2] = {flipped[2][0], flipped[2][3], flipped[2][2], flipped[2][1]};
  EXPECT_NE(check_sphere(flipped).find("same orientation"), std::string::npos) << check_sphere(flipped);
  // two hexes glued along one face leave a surface whose nodes of the shared face have valence 3 - fine; a
  // doubled quad pair (a pillow of two quads) has nodes of valence 2
  std::vector<SQuad> pillow{{0, 1, 2, 3}, {0, 3, 2, 1}};
  EXPECT_NE(check_sphere(pillow), "");
}

TEST(HexSearchSurfaces, CanonicalCodeIgnoresLabelsRotationAndMirror) {
  for (const auto& s : {diced_tet_surface(), cube_2x2_surface(), schneiders_surface(), random_sphere(18, 5)}) {
    ASSERT_EQ(check_sphere(s), "");
    const std::string c = canonical_code(s);
    const auto t = relabel_rotate(s, 11);
    ASSERT_EQ(check_sphere(t), "");
    EXPECT_EQ(canonical_code(t), c);
    EXPECT_EQ(canonical_code(mirrored(s)), c);
  }
  // different surfaces of the same size differ
  EXPECT_NE(canonical_code(diced_tet_surface()), canonical_code(random_sphere(12, 3)));
  EXPECT_NE(canonical_code(random_sphere(16, 1)), canonical_code(random_sphere(16, 2)));
}

TEST(HexSearchSurfaces, RandomSpheresAreValidAndOfTheAskedSize) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const std::size_t n = 6 + 2 * (seed % 8);
    const auto s = random_sphere(n, seed);
    EXPECT_EQ(s.size(), n) << seed;
    EXPECT_EQ(check_sphere(s), "") << seed;
  }
}

void expect_closes(const std::vector<SQuad>& s, std::size_t hexes, const char* what) {
  const auto r = search_hex_mesh(s, next_free_node(s));
  ASSERT_TRUE(r.closed) << what << ": " << r.reason;
  EXPECT_EQ(check_mesh_of(r.hexes, s), "") << what;
  EXPECT_EQ(r.hexes.size(), hexes) << what;
  std::cout << what << ": " << r.hexes.size() << " hexes, " << r.new_nodes << " interior nodes, " << r.expanded
            << " surfaces expanded, " << r.seconds << " s\n";
}

TEST(HexSearch, KnownAnswers) {
  expect_closes(hex_surface(), 1, "one hex");
  expect_closes(diced_tet_surface(), 4, "diced tet");
  expect_closes(cube_2x2_surface(), 8, "2x2x2 cube");
}

TEST(HexSearch, RefusesOddAndOpenSurfaces) {
  auto open = hex_surface();
  open.pop_back();
  auto r = search_hex_mesh(open, 100);
  EXPECT_FALSE(r.closed);
  EXPECT_NE(r.reason.find("not a closed quad sphere"), std::string::npos) << r.reason;
}

TEST(HexSearch, CheckMeshOfRejectsWrongBoundaries) {
  const auto s = hex_surface();
  const SHex h{0, 1, 3, 2, 4, 5, 7, 6};
  EXPECT_EQ(check_mesh_of({h}, s), "");
  const SHex inside_out{4, 5, 7, 6, 0, 1, 3, 2};
  EXPECT_NE(check_mesh_of({inside_out}, s), "");
  EXPECT_NE(check_mesh_of({h, h}, s), "");
}

}  // namespace
}  // namespace hexloom::hexsearch

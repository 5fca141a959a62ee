// apex_cell_search [cell=t4|lens|schneiders] [budget=200000] [self_crossing=1]: run the weave's cavity search
// (weave::fill_cavity) on the small closed quad surfaces the boundary-preserving fill needs (docs/fill.md): the 8-quad
// cell a pyramid's apex leaves in the cubical subdivision (t4), the geode lens (10 quads: a 2x2 quad glued at its rim
// to two diced triangles) and Schneiders' pyramid (16 quads). Prints whether it closed them and with how many hexes.
#include <array>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"
#include "hexloom/weave/closure.hpp"

using namespace hexloom::weave;

namespace {

/// Square a b c d (0..3) with edge midpoints m_ab 4, m_bc 5, m_cd 6, m_da 7; the 2x2 side has centre o = 8; the
/// diced side splits along a-c with its midpoint 9 and centroids g1 = 10 (abc), g2 = 11 (acd).
std::vector<CavityQuad> lens() {
  const std::uint32_t a = 0, b = 1, c = 2, d = 3, mab = 4, mbc = 5, mcd = 6, mda = 7, o = 8, mac = 9, g1 = 10, g2 = 11;
  return {
      // 2x2 side, counter-clockwise seen from outside (above)
      {a, mab, o, mda}, {mab, b, mbc, o}, {o, mbc, c, mcd}, {mda, o, mcd, d},
      // diced side, seen from outside (below): reversed orientation
      {a, mac, g1, mab}, {mab, g1, mbc, b}, {g1, mac, c, mbc}, {a, mda, g2, mac}, {mac, g2, mcd, c}, {g2, mda, d, mcd},
  };
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cell = argc > 1 ? argv[1] : "t4";
  CavityFillOptions o;
  o.budget = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 200000;
  o.self_crossing = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const std::vector<CavityQuad> q = cell == "lens"         ? lens()
                                    : cell == "schneiders" ? hexloom::hexsearch::schneiders_surface()
                                                           : hexloom::hexsearch::apex_cell_surface();
  if (const std::string why = check_cavity_surface(q); !why.empty()) {
    std::cerr << cell << ": not a closed quad sphere: " << why << "\n";
    return 2;
  }
  std::uint32_t nodes = 0;
  for (const auto& x : q)
    for (auto n : x) nodes = std::max(nodes, n + 1);
  std::cout << cell << ": " << q.size() << " quads, " << nodes << " nodes, loop self-crossings "
            << loop_self_crossings(q) << "; budget " << o.budget << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const CavityFill f = fill_cavity(q, nodes, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << cell << ": " << (f.closed ? "closed" : "not closed") << " with " << f.hexes.size() << " hexes, "
            << f.surfaces_examined << " surfaces examined, " << s << " s" << (f.closed ? "" : "; " + f.reason) << "\n";
  return f.closed ? 0 : 1;
}

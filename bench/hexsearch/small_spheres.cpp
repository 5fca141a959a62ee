// small_spheres [cases=1000] [max_quads=20] [max_expanded=20000] [seconds=10] [seed=1] [table_quads=0]
// small_spheres cell apex|schneiders|tet|cube [max_expanded] [seconds] [table_quads]
// small_spheres table [table_quads=14] [weak|manifold_links|complex]
// With table_quads > 0 a MeshTable of that size is built first and the search completes meshes from it.
// The hex search (hexsearch::search_hex_mesh) on random even quad spheres of 6 .. max_quads quads
// (hexsearch::random_sphere), one line per quad count (cases, closed, hex counts, time), or on one known cell.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "hexloom/hexsearch/search.hpp"

using namespace hexloom::hexsearch;

namespace {
std::unique_ptr<MeshTable> make_table(std::size_t quads, Rule rule = Rule::complex) {
  if (quads == 0) return nullptr;
  MeshTable::Options to;
  to.rule = rule;
  to.max_quads = quads;
  to.seconds = 600;
  const auto t0 = std::chrono::steady_clock::now();
  auto t = std::make_unique<MeshTable>(MeshTable::build(to));
  std::cout << rule_name(rule) << " table of surfaces up to " << quads << " quads: " << t->size() << " entries ("
            << (t->complete() ? "complete" : "budget reached") << "), at most " << t->max_hexes() << " hexes, "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s; by quads:";
  for (const auto& [n, c] : t->histogram()) std::cout << " " << n << ":" << c;
  std::cout << "\n";
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "table") {
    const std::string r = argc > 3 ? argv[3] : "complex";
    make_table(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 14,
               r == "weak" ? Rule::weak : r == "manifold_links" ? Rule::manifold_links : Rule::complex);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "cell") {
    const std::string which = argc > 2 ? argv[2] : "apex";
    if (which == "all") {
      auto table = make_table(argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 20);
      for (const char* c : {"apex", "schneiders", "tet", "cube"}) {
        const std::string w = c;
        const auto s = w == "schneiders" ? schneiders_surface() : w == "tet" ? diced_tet_surface()
                       : w == "cube" ? cube_2x2_surface() : apex_cell_surface();
        SearchOptions o;
        o.table = table.get();
        o.seconds = 60;
        const auto r = search_hex_mesh(s, next_free_node(s), o);
        std::cout << w << " (" << s.size() << " quads): "
                  << (r.closed ? "closed with " + std::to_string(r.hexes.size()) + " hexes, " +
                                     std::to_string(r.new_nodes) + " interior nodes"
                               : "open: " + r.reason)
                  << "; " << r.expanded << " expanded, " << r.seconds << " s\n";
        if (r.closed) {
          std::cout << "  hexes:";
          for (const auto& h : r.hexes) {
            std::cout << " [";
            for (int k = 0; k < 8; ++k) std::cout << h[k] << (k < 7 ? " " : "]");
          }
          std::cout << "\n";
        }
      }
      return 0;
    }
    SearchOptions o;
    o.max_expanded = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 200000;
    o.seconds = argc > 4 ? std::atof(argv[4]) : 60;
    auto table = make_table(argc > 5 ? std::strtoul(argv[5], nullptr, 10) : 0);
    o.table = table.get();
    const auto s = which == "schneiders" ? schneiders_surface()
                   : which == "tet"      ? diced_tet_surface()
                   : which == "cube"     ? cube_2x2_surface()
                                         : apex_cell_surface();
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    std::cout << which << " (" << s.size() << " quads): " << (r.closed ? "closed with " + std::to_string(r.hexes.size()) + " hexes" : "open: " + r.reason)
              << "; " << r.expanded << " expanded, " << r.visited << " seen, " << r.seconds << " s\n";
    return r.closed ? 0 : 1;
  }
  const int cases = argc > 1 ? std::atoi(argv[1]) : 1000;
  const std::size_t max_quads = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 20;
  SearchOptions o;
  o.max_expanded = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 20000;
  o.seconds = argc > 4 ? std::atof(argv[4]) : 10;
  const std::uint32_t seed0 = argc > 5 ? static_cast<std::uint32_t>(std::atoi(argv[5])) : 1;
  auto table = make_table(argc > 6 ? std::strtoul(argv[6], nullptr, 10) : 0);
  o.table = table.get();
  struct Row { int cases = 0, closed = 0; std::size_t min_hex = ~std::size_t{0}, max_hex = 0, sum_hex = 0; double secs = 0; };
  std::map<std::size_t, Row> rows;
  const std::size_t sizes = (max_quads - 6) / 2 + 1;
  for (int c = 0; c < cases; ++c) {
    const std::size_t n = 6 + 2 * (static_cast<std::size_t>(c) % sizes);
    const auto s = random_sphere(n, seed0 + static_cast<std::uint32_t>(c));
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    auto& row = rows[s.size()];
    ++row.cases;
    row.secs += r.seconds;
    if (r.closed) {
      ++row.closed;
      row.min_hex = std::min(row.min_hex, r.hexes.size());
      row.max_hex = std::max(row.max_hex, r.hexes.size());
      row.sum_hex += r.hexes.size();
    }
  }
  int total = 0, closed = 0;
  for (const auto& [n, r] : rows) {
    std::cout << n << " quads: " << r.cases << " cases, " << r.closed << " closed";
    if (r.closed) std::cout << ", hexes " << r.min_hex << ".." << r.max_hex << " (mean " << double(r.sum_hex) / r.closed << ")";
    std::cout << ", " << r.secs << " s\n";
    total += r.cases;
    closed += r.closed;
  }
  std::cout << "total: " << total << " cases, " << closed << " closed\n";
  return 0;
}

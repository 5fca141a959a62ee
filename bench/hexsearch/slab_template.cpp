// slab_template check
//   The slab cell S (hexsearch::slab_cell_surface): sphere check, node valences, mirror image's code.
// slab_template search <table_quads=20> [complex|manifold_links|weak] [seconds=300] [out.hexes]
//   Builds a MeshTable with the rule up to table_quads quads (seconds budget) and searches S with it (seconds).
// slab_template geo [complex|manifold_links|weak] [seconds=120] [min_corner=0.05] [max_quads=40] [out.hxt] [bfs|dfs]
//   The search with the rule from geometry (SearchOptions::positions = slab_cell_nodes()): every glued hex placed
//   with positive corners. A mesh found is then untangled and smoothed with the boundary fixed (primal), measured
//   (scaled Jacobians, Bernstein check, check_valid), and written as a template when every hex is positive.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"
#include "hexloom/hexsearch/template.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/validity.hpp"
#include "hexloom/quality/metrics.hpp"

using namespace hexloom::hexsearch;

namespace {

Rule parse_rule(const std::string& r) {
  return r == "weak" ? Rule::weak : r == "manifold_links" ? Rule::manifold_links : Rule::complex;
}

int check() {
  const auto s = slab_cell_surface();
  std::cout << "S: " << s.size() << " quads, sphere check: '" << check_sphere(s) << "'\n";
  std::map<std::uint32_t, int> val;
  for (const auto& q : s)
    for (auto n : q) ++val[n];
  std::cout << "valences:";
  for (auto [n, v] : val) std::cout << " " << n << ":" << v;
  std::cout << "\nmirror image: sphere check '" << check_sphere(slab_cell_surface(true)) << "', same code: "
            << (canonical_code(s) == canonical_code(slab_cell_surface(true)) ? "yes" : "no") << "\n";
  return check_sphere(s).empty() ? 0 : 1;
}

int search(int argc, char** argv) {
  const std::size_t tq = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 20;
  const Rule rule = parse_rule(argc > 3 ? argv[3] : "complex");
  const double seconds = argc > 4 ? std::atof(argv[4]) : 300;
  MeshTable::Options to;
  to.max_quads = tq;
  to.rule = rule;
  to.seconds = seconds;
  to.max_entries = 2000000;
  const auto t0 = std::chrono::steady_clock::now();
  const MeshTable table = MeshTable::build(to);
  std::cout << rule_name(rule) << " table up to " << tq << " quads: " << table.size() << " entries ("
            << (table.complete() ? "complete" : "budget reached") << "), at most " << table.max_hexes() << " hexes, "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  const auto s = slab_cell_surface();
  SearchOptions o;
  o.table = &table;
  o.rule = rule;
  o.seconds = seconds;
  o.max_expanded = 10000000;
  const auto res = search_hex_mesh(s, next_free_node(s), o);
  if (!res.closed) {
    std::cout << "S: open: " << res.reason << " (" << res.expanded << " expanded, " << res.seconds << " s)\n";
    return 1;
  }
  std::cout << "S: closed with " << res.hexes.size() << " hexes, " << res.new_nodes << " interior nodes, "
            << res.expanded << " expanded, " << res.seconds << " s; complex check '"
            << check_mesh_of(res.hexes, s, Rule::complex) << "'\n";
  if (argc > 5) {
    std::ofstream out(argv[5]);
    out << "# " << rule_name(rule) << "-rule hex mesh of hexsearch::slab_cell_surface()\n" << res.hexes.size() << "\n";
    for (const auto& h : res.hexes)
      for (int k = 0; k < 8; ++k) out << h[k] << (k < 7 ? ' ' : '\n');
  }
  return 0;
}

hexloom::HexMesh to_mesh(const std::vector<SHex>& hexes, const std::vector<std::array<double, 3>>& pos) {
  hexloom::HexMesh m;
  for (const auto& p : pos) m.add_node({p[0], p[1], p[2]});
  for (const auto& h : hexes) {
    hexloom::Hex hx;
    for (int k = 0; k < 8; ++k) hx[static_cast<std::size_t>(k)] = hexloom::NodeId(h[static_cast<std::size_t>(k)]);
    m.add_hex(hx);
  }
  return m;
}

struct Quality {
  std::size_t inverted = 0;
  double min_sj = 1, mean_sj = 0;
};

Quality measure(const hexloom::HexMesh& m) {
  Quality q;
  for (std::size_t h = 0; h < m.num_hexes(); ++h) {
    hexloom::quality::HexCoords c;
    for (int i = 0; i < 8; ++i) c[static_cast<std::size_t>(i)] = m.position(m.hexes().raw()[h][static_cast<std::size_t>(i)]);
    const double sj = hexloom::quality::hex_scaled_jacobian(c);
    q.min_sj = std::min(q.min_sj, sj);
    q.mean_sj += sj;
    if (sj <= 0) ++q.inverted;
  }
  q.mean_sj /= static_cast<double>(std::max<std::size_t>(1, m.num_hexes()));
  return q;
}

void print(const hexloom::HexMesh& m, const char* what) {
  const Quality q = measure(m);
  const auto v = hexloom::primal::check_jacobians(m);
  const auto bad = hexloom::check_valid(m);
  std::cout << what << ": " << m.num_hexes() << " hexes, " << q.inverted << " with scaled Jacobian <= 0, min SJ "
            << q.min_sj << ", mean " << q.mean_sj << "; Bernstein check " << v.valid << " valid, " << v.invalid
            << " invalid, " << v.undetermined << " undetermined; check_valid "
            << (bad.empty() ? std::string("ok") : bad.front()) << "\n";
}

/// Positions for hexsearch::cube_2x2_surface(): corners from their id bits, every other node the mean of its
/// neighbours along quad edges (edge midpoints, then face centres), by a few averaging sweeps.
std::vector<std::array<double, 3>> cube_2x2_positions(const std::vector<SQuad>& s) {
  const std::uint32_t n = next_free_node(s);
  std::vector<std::array<double, 3>> p(n, {0.5, 0.5, 0.5});
  for (std::uint32_t c = 0; c < 8; ++c) p[c] = {double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)};
  std::vector<std::vector<std::uint32_t>> nb(n);
  for (const auto& q : s)
    for (int k = 0; k < 4; ++k) nb[q[k]].push_back(q[(k + 1) & 3]);
  for (int it = 0; it < 200; ++it)
    for (std::uint32_t v = 8; v < n; ++v) {
      std::array<double, 3> m{0, 0, 0};
      for (auto w : nb[v])
        for (int d = 0; d < 3; ++d) m[d] += p[w][d] / double(nb[v].size());
      p[v] = m;
    }
  return p;
}

int geo_known() {
  for (int run = 0; run < 4; ++run) {
    const int which = run & 1;
    const auto s = which == 0 ? hex_surface() : cube_2x2_surface();
    SearchOptions o;
    o.depth_first = run >= 2;
    o.seconds = 30;
    o.positions = which == 0 ? std::vector<std::array<double, 3>>{} : cube_2x2_positions(s);
    if (which == 0)
      for (std::uint32_t c = 0; c < 8; ++c) o.positions.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    std::cout << (which == 0 ? "one hex" : "2x2x2 cube") << (o.depth_first ? " (depth first)" : " (best first)") << ": " << (r.closed ? "closed with " + std::to_string(r.hexes.size()) + " hexes" : "open: " + r.reason)
              << "; " << r.expanded << " expanded, " << r.rejected_by_geometry << " refused by geometry\n";
    if (r.closed) print(to_mesh(r.hexes, r.positions), "  as placed");
  }
  return 0;
}

int geo(int argc, char** argv) {
  const Rule rule = parse_rule(argc > 2 ? argv[2] : "complex");
  SearchOptions o;
  o.rule = rule;
  o.seconds = argc > 3 ? std::atof(argv[3]) : 120;
  o.min_corner = argc > 4 ? std::atof(argv[4]) : 0.05;
  o.max_quads = argc > 5 ? std::strtoul(argv[5], nullptr, 10) : 40;
  o.max_expanded = 100000000;
  const std::string out_path = argc > 6 ? argv[6] : "";
  o.depth_first = argc > 7 && std::string(argv[7]) == "dfs";
  o.trace_depth = std::getenv("SLAB_TRACE") ? std::atoi(std::getenv("SLAB_TRACE")) : 0;
  const auto s = slab_cell_surface();
  o.positions = slab_cell_nodes();
  const auto res = search_hex_mesh(s, next_free_node(s), o);
  std::cout << "S with the rule from geometry (" << rule_name(rule) << ", min corner " << o.min_corner
            << ", max quads " << o.max_quads << "): " << (res.closed ? "closed" : "open: " + res.reason) << "; "
            << res.expanded << " expanded, " << res.visited << " surfaces seen, " << res.rejected_by_geometry
            << " moves refused by geometry, " << res.seconds << " s\n";
  if (!res.closed) return 1;
  std::cout << "mesh: " << res.hexes.size() << " hexes, " << res.new_nodes << " interior nodes; complex check '"
            << check_mesh_of(res.hexes, s, Rule::complex) << "', manifold-links check '"
            << check_mesh_of(res.hexes, s, Rule::manifold_links) << "'\n";
  hexloom::HexMesh m = to_mesh(res.hexes, res.positions);
  print(m, "as placed");
  namespace primal = hexloom::primal;
  primal::UntangleOptions uo;
  uo.max_passes = 400;
  uo.stall_passes = 20;
  uo.laplacian_resets = 4;
  uo.global_rings = 6;
  const auto ur = primal::untangle(m, uo);
  std::cout << "untangle: inverted " << ur.inverted_before << " -> " << ur.inverted_after << "\n";
  if (ur.inverted_after == 0) {
    primal::SmoothOptions so;
    so.max_sweeps = 200;
    const auto sr = primal::smooth_shape(m, so);
    std::cout << "smooth: min SJ " << sr.min_sj_before << " -> " << sr.min_sj_after << "\n";
  }
  print(m, "after untangling and smoothing");
  const Quality q = measure(m);
  if (!out_path.empty() && q.inverted == 0) {
    HexTemplate t;
    t.name = "slab_triangular";
    t.quads = s;
    t.hexes = res.hexes;
    for (std::size_t n = 0; n < m.num_nodes(); ++n) {
      const auto& p = m.position(hexloom::NodeId(static_cast<std::uint32_t>(n)));
      t.nodes.push_back({p.x, p.y, p.z});
    }
    std::ofstream out(out_path);
    out << format_template(t, "hex mesh of the slab cell S (hexsearch::slab_cell_surface), found by bench/hexsearch/"
                              "slab_template geo; the unit cube, bottom diagonal (0,0,0)-(1,1,0)");
    std::cout << "written " << out_path << "\n";
  }
  return q.inverted == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "check") return check();
  if (cmd == "search") return search(argc, argv);
  if (cmd == "geo") return geo(argc, argv);
  if (cmd == "geo-known") return geo_known();
  std::cerr << "usage: slab_template check | search <table_quads> [rule] [seconds] [out.hexes]\n";
  return 2;
}

// slab_template check
//   The slab cell S (hexsearch::slab_cell_surface): sphere check, node valences, mirror image's code.
// slab_template search <table_quads=20> [complex|manifold_links|weak] [seconds=300] [out.hexes]
//   Builds a MeshTable with the rule up to table_quads quads (seconds budget) and searches S with it (seconds).
// slab_template embed <mesh.hexes> [fold=0] [out.hxt]
//   Embeds a hex mesh of S given as connectivity (one count line, then 8 node ids per hex; ids 0..19 are S's)
//   in S's canonical cell with the bottom fold: interior nodes Laplacian-averaged from the centre, then untangled and
//   smoothed with the boundary fixed; prints the checks and the hexes left inverted, writes the template when none is.
// slab_template complete <partial.hexes> [table_quads=20] [complex|manifold_links] [seconds=120] [fold=0] [out.hexes]
//   Hexes fixed by hand (node ids 0..19 are S's, new interior nodes after them): the surface of the region they leave
//   in S, then the combinatorial search with a table on it; a mesh found is joined to the fixed hexes, checked, and
//   embedded as in embed.
// slab_template geo [complex|manifold_links|weak] [seconds=120] [min_corner=0.05] [max_quads=40] [out.hxt] [bfs|dfs]
//   The search with the rule from geometry (SearchOptions::positions = slab_cell_nodes()): every glued hex placed
//   with positive corners. A mesh found is then untangled and smoothed with the boundary fixed (primal), measured
//   (scaled Jacobians, Bernstein check, check_valid), and written as a template when every hex is positive.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"
#include "hexes_file.hpp"
#include "hexloom/hexsearch/template.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/validity.hpp"
#include "hexloom/quality/metrics.hpp"

using namespace hexloom::hexsearch;
using hexloom::bench::read_hexes;

namespace {

Rule parse_rule(const std::string& r) {
  return r == "weak" ? Rule::weak : r == "manifold_links" ? Rule::manifold_links : r == "links_faces" ? Rule::links_faces : Rule::complex;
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
  o.max_results = std::getenv("SLAB_RESULTS") ? std::strtoul(std::getenv("SLAB_RESULTS"), nullptr, 10) : 1;
  const auto res = search_hex_mesh(s, next_free_node(s), o);
  for (std::size_t k = 0; k < res.alternatives.size() && argc > 5; ++k) {
    std::ofstream out(std::string(argv[5]) + "." + std::to_string(k));
    out << "# " << rule_name(rule) << "-rule hex mesh of hexsearch::slab_cell_surface() (alternative " << k << ")\n"
        << res.alternatives[k].size() << "\n";
    for (const auto& h : res.alternatives[k])
      for (int i = 0; i < 8; ++i) out << h[i] << (i < 7 ? ' ' : '\n');
  }
  if (!res.alternatives.empty()) std::cout << res.alternatives.size() << " more meshes written\n";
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


/// Untangle and smooth with the boundary fixed (the settings of apex_template embed); prints what happened.
void untangle_and_smooth(hexloom::HexMesh& m) {
  namespace primal = hexloom::primal;
  primal::UntangleOptions uo;
  uo.max_passes = 400;
  uo.stall_passes = 20;
  uo.laplacian_resets = 4;
  uo.global_rings = 6;
  const auto ur = primal::untangle(m, uo);
  std::cout << "untangle: inverted " << ur.inverted_before << " -> " << ur.inverted_after << ", min SJ "
            << ur.min_sj_before << " -> " << ur.min_sj_after << "\n";
  if (ur.inverted_after == 0) {
    primal::SmoothOptions so;
    so.max_sweeps = 200;
    const auto sr = primal::smooth_shape(m, so);
    std::cout << "smooth: min SJ " << sr.min_sj_before << " -> " << sr.min_sj_after << "\n";
  }
}

void write_template(const hexloom::HexMesh& m, const std::vector<SHex>& hexes, const std::string& path,
                    const std::string& comment) {
  HexTemplate t;
  t.name = "slab_triangular";
  t.quads = slab_cell_surface();
  t.hexes = hexes;
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    const auto& p = m.position(hexloom::NodeId(static_cast<std::uint32_t>(n)));
    t.nodes.push_back({p.x, p.y, p.z});
  }
  std::ofstream out(path);
  out << format_template(t, comment);
  std::cout << "written " << path << "\n";
}

/// A second untangler for small meshes: every node not on the boundary moved one coordinate at a time (pattern
/// search, steps halving from 0.1 to 0.0005) to lower sum over hex corners of exp(-beta (sj - 0.2)), sj the corner
/// scaled Jacobian, and the same of the centre's principal axes (a smooth stand-in for raising the smallest; only the moved node's hexes are re-evaluated).
/// Returns the smallest corner scaled Jacobian reached.
double corner_descent(const std::vector<SHex>& hexes, std::vector<std::array<double, 3>>& x, std::uint32_t first_free,
                      double beta) {
  constexpr int kCorner[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  auto hex_energy = [&](const SHex& h, double* min_sj) {
    double e = 0;
    for (int k = 0; k < 8; ++k) {
      std::array<double, 3> v[3];
      double len = 1;
      for (int j = 0; j < 3; ++j) {
        for (int d = 0; d < 3; ++d) v[j][d] = x[h[kCorner[k][j]]][d] - x[h[k]][d];
        len *= std::sqrt(v[j][0] * v[j][0] + v[j][1] * v[j][1] + v[j][2] * v[j][2]);
      }
      const double det = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) - v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                         v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
      const double sj = len > 1e-300 ? det / len : -1;
      if (min_sj) *min_sj = std::min(*min_sj, sj);
      e += std::exp(-beta * (sj - 0.2));
    }
    // the centre's principal axes (Verdict's ninth Jacobian of the hex scaled Jacobian)
    std::array<double, 3> a[3];
    for (int d = 0; d < 3; ++d) {
      auto X = [&](int i) { return x[h[static_cast<std::size_t>(i)]][static_cast<std::size_t>(d)]; };
      a[0][d] = (X(1) - X(0)) + (X(2) - X(3)) + (X(5) - X(4)) + (X(6) - X(7));
      a[1][d] = (X(3) - X(0)) + (X(2) - X(1)) + (X(7) - X(4)) + (X(6) - X(5));
      a[2][d] = (X(4) - X(0)) + (X(5) - X(1)) + (X(6) - X(2)) + (X(7) - X(3));
    }
    double len = 1;
    for (const auto& v : a) len *= std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    const double sj = len > 1e-300 ? det / len : -1;
    if (min_sj) *min_sj = std::min(*min_sj, sj);
    e += std::exp(-beta * (sj - 0.2));
    return e;
  };
  std::vector<std::vector<std::size_t>> at(x.size());
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (auto n : hexes[h]) at[n].push_back(h);
  auto local = [&](std::uint32_t n) {
    double e = 0;
    for (auto h : at[n]) e += hex_energy(hexes[h], nullptr);
    return e;
  };
  for (double step = 0.1; step > 0.0005; step *= 0.5) {
    bool improved = true;
    for (int sweep = 0; improved && sweep < 400; ++sweep) {
      improved = false;
      for (std::uint32_t n = first_free; n < x.size(); ++n) {
        if (at[n].empty()) continue;
        double e0 = local(n);
        for (int d = 0; d < 3; ++d)
          for (double sgn : {1.0, -1.0}) {
            x[n][d] += sgn * step;
            const double e1 = local(n);
            if (e1 < e0 - 1e-12) {
              e0 = e1;
              improved = true;
            } else {
              x[n][d] -= sgn * step;
            }
          }
      }
    }
  }
  double m = 1;
  for (const auto& h : hexes) hex_energy(h, &m);
  return m;
}

int embed(int argc, char** argv) {
  std::vector<SHex> g;
  if (argc < 3 || !read_hexes(argv[2], g)) {
    std::cerr << "cannot read the hexes\n";
    return 2;
  }
  const double fold = argc > 3 ? std::atof(argv[3]) : 0.0;
  const auto s = slab_cell_surface();
  std::cout << g.size() << " hexes; complex check '" << check_mesh_of(g, s, Rule::complex) << "', manifold-links check '"
            << check_mesh_of(g, s, Rule::manifold_links) << "'\n";
  std::uint32_t nn = 0;
  for (const auto& h : g)
    for (auto n : h) nn = std::max(nn, n + 1);
  auto pos = slab_cell_nodes(false, fold);
  pos.resize(nn, {0.5, 0.5, 0.5});
  for (std::uint32_t n = 20; n < nn; ++n)
    pos[n] = {0.5 + 0.01 * std::sin(1.3 * n), 0.5 + 0.01 * std::cos(0.7 * n), 0.5 + 0.01 * std::sin(2.1 * n)};
  constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::vector<std::vector<std::uint32_t>> nb(nn);
  for (const auto& h : g)
    for (const auto& e : kEdges) {
      nb[h[e[0]]].push_back(h[e[1]]);
      nb[h[e[1]]].push_back(h[e[0]]);
    }
  for (int it = 0; it < 300; ++it)
    for (std::uint32_t n = 20; n < nn; ++n) {
      std::array<double, 3> m{0, 0, 0};
      for (auto k : nb[n])
        for (int d = 0; d < 3; ++d) m[d] += pos[k][d] / double(nb[n].size());
      pos[n] = m;
    }
  hexloom::HexMesh m = to_mesh(g, pos);
  print(m, "at the start");
  untangle_and_smooth(m);
  print(m, "after untangling and smoothing");
  if (measure(m).inverted > 0) {
    // the corner descent, from the untangler's positions, with a sharper and sharper soft minimum
    std::vector<std::array<double, 3>> y(m.num_nodes());
    for (std::size_t n = 0; n < y.size(); ++n) {
      const auto& p = m.position(hexloom::NodeId(static_cast<std::uint32_t>(n)));
      y[n] = {p.x, p.y, p.z};
    }
    for (double beta : {5.0, 10.0, 20.0, 40.0, 80.0}) {
      const double ms = corner_descent(g, y, 20, beta);
      std::cout << "corner descent (beta " << beta << "): smallest corner scaled Jacobian " << ms << "\n";
    }
    m = to_mesh(g, y);
    print(m, "after the corner descent");
    if (measure(m).inverted == 0) {
      untangle_and_smooth(m);
      print(m, "after smoothing");
    }
  }
  const Quality q = measure(m);
  if (argc > 4 && q.inverted == 0)
    write_template(m, g, argv[4], "hex mesh of the slab cell S, bottom fold " + std::to_string(fold) +
                                      "; embedded by bench/hexsearch/slab_template embed");
  return q.inverted == 0 ? 0 : 1;
}

/// The surface of what `hexes` leave of the region bounded by `quads` (outward): every quad that is no hex face,
/// and every hex face that is no quad and no face of another hex, turned to face out of what is left.
std::vector<SQuad> remaining_surface(const std::vector<SQuad>& quads, const std::vector<SHex>& hexes) {
  constexpr int kF[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  auto key = [](SQuad q) {
    std::sort(q.begin(), q.end());
    return q;
  };
  std::map<SQuad, std::vector<SQuad>> faces;  // by sorted nodes: the oriented copies
  for (const auto& q : quads) faces[key(q)].push_back(q);
  for (const auto& h : hexes)
    for (const auto& f : kF) {
      const SQuad q{h[f[0]], h[f[3]], h[f[2]], h[f[1]]};  // reversed: facing out of what is left
      faces[key(q)].push_back(q);
    }
  std::vector<SQuad> out;
  for (const auto& [k, v] : faces)
    if (v.size() == 1) out.push_back(v[0]);
  return out;
}

int complete(int argc, char** argv) {
  std::vector<SHex> fixed;
  if (argc < 3 || !read_hexes(argv[2], fixed)) {
    std::cerr << "cannot read the hexes\n";
    return 2;
  }
  const std::size_t tq = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 20;
  const Rule rule = parse_rule(argc > 4 ? argv[4] : "complex");
  const double seconds = argc > 5 ? std::atof(argv[5]) : 120;
  const double fold = argc > 6 ? std::atof(argv[6]) : 0.0;
  const auto s = slab_cell_surface();
  const auto rest = remaining_surface(s, fixed);
  std::cout << fixed.size() << " fixed hexes leave a surface of " << rest.size() << " quads: sphere check '"
            << check_sphere(rest) << "'\n";
  MeshTable::Options to;
  to.max_quads = tq;
  to.rule = rule;
  to.seconds = seconds;
  const MeshTable table = MeshTable::build(to);
  std::cout << rule_name(rule) << " table up to " << tq << " quads: " << table.size() << " entries ("
            << (table.complete() ? "complete" : "budget reached") << ")\n";
  SearchOptions o;
  o.table = &table;
  o.rule = rule;
  o.seconds = seconds;
  o.max_expanded = 100000000;
  std::uint32_t first = std::max<std::uint32_t>(20, next_free_node(rest));
  for (const auto& h : fixed)
    for (auto n : h) first = std::max(first, n + 1);
  const auto r = search_hex_mesh(rest, first, o);
  if (!r.closed) {
    std::cout << "rest: open: " << r.reason << " (" << r.expanded << " expanded)\n";
    return 1;
  }
  std::vector<SHex> all = fixed;
  all.insert(all.end(), r.hexes.begin(), r.hexes.end());
  std::cout << "rest closed with " << r.hexes.size() << " hexes (" << r.expanded << " expanded, " << r.seconds
            << " s): " << all.size() << " hexes in all\n";
  const std::string path = argc > 7 ? argv[7] : "slab_complete.hexes";
  {
    std::ofstream out(path);
    out << "# hex mesh of hexsearch::slab_cell_surface(): " << fixed.size() << " fixed hexes from " << argv[2]
        << ", the rest by the " << rule_name(rule) << " search\n"
        << all.size() << "\n";
    for (const auto& h : all)
      for (int k = 0; k < 8; ++k) out << h[k] << (k < 7 ? ' ' : '\n');
  }
  char fold_arg[32];
  std::snprintf(fold_arg, sizeof fold_arg, "%g", fold);
  std::string a0 = "slab_template", a1 = "embed", a2 = path, a3 = fold_arg;
  char* args[] = {a0.data(), a1.data(), a2.data(), a3.data()};
  return embed(4, args);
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
  const double fold = std::getenv("SLAB_FOLD") ? std::atof(std::getenv("SLAB_FOLD")) : 0.0;
  o.positions = slab_cell_nodes(false, fold);
  std::cout << "bottom fold " << fold << "\n";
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
  untangle_and_smooth(m);
  print(m, "after untangling and smoothing");
  const Quality q = measure(m);
  if (!out_path.empty() && q.inverted == 0)
    write_template(m, res.hexes, out_path,
                   "hex mesh of the slab cell S (hexsearch::slab_cell_surface), bottom fold " + std::to_string(fold) +
                       ", found by bench/hexsearch/slab_template geo");
  return q.inverted == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "check") return check();
  if (cmd == "search") return search(argc, argv);
  if (cmd == "geo") return geo(argc, argv);
  if (cmd == "geo-known") return geo_known();
  if (cmd == "embed") return embed(argc, argv);
  if (cmd == "complete") return complete(argc, argv);
  std::cerr << "usage: slab_template check | search <table_quads> [rule] [seconds] [out.hexes]\n";
  return 2;
}

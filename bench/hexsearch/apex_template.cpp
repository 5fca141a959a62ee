// apex_template search <table_quads=20> <out_prefix> [weak|manifold_links|links_faces|complex] [seconds=1200]
//   Builds the MeshTable with the rule (default weak) up to table_quads quads, searches the apex cell and
//   Schneiders' pyramid with the same rule, and writes each mesh found to <out_prefix>_apex.hexes and
//   <out_prefix>_schneiders.hexes (one hex per line, the surfaces' node ids, interior nodes after them).
//   Prints, for each, the hex count and the number of hex pairs that are not glued as in a polyhedral complex.
// apex_template diagnose <mesh.hexes> [apex|schneiders]
//   Vertex links of the mesh and of its 2x2x2 refinement: nodes with a digon (no placement can make every corner
//   Jacobian there positive) and nodes whose link is not a sphere or a disc.
// apex_template embed <mesh.hexes> <refine 0|1> [apex_height=0.6] [out.hxt]
//   Embeds the mesh (of the apex cell) in the canonical cell of a unit square pyramid with its apex at the given
//   height (refine 1: its 2x2x2 refinement, in the cell with its boundary refined 2x2), interior nodes started by
//   Laplacian averaging, then primal::untangle and primal::smooth_shape with the boundary fixed. Prints the hexes
//   left inverted and the minimum scaled Jacobian; writes the template when every hex is positive.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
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

constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// Pairs of hexes whose common nodes are not one node, one common edge or one common face.
std::size_t bad_pairs(const std::vector<SHex>& hexes) {
  auto is_edge = [](const SHex& h, std::uint32_t a, std::uint32_t b) {
    for (const auto& e : kEdges)
      if ((h[e[0]] == a && h[e[1]] == b) || (h[e[0]] == b && h[e[1]] == a)) return true;
    return false;
  };
  auto is_face = [](const SHex& h, std::vector<std::uint32_t> k) {
    for (const auto& f : kFaces) {
      std::vector<std::uint32_t> g{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::sort(g.begin(), g.end());
      if (g == k) return true;
    }
    return false;
  };
  std::size_t bad = 0;
  for (std::size_t i = 0; i < hexes.size(); ++i)
    for (std::size_t j = i + 1; j < hexes.size(); ++j) {
      auto a = hexes[i], b = hexes[j];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      std::vector<std::uint32_t> c;
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(c));
      bool ok = c.size() <= 1 || (c.size() == 2 && is_edge(hexes[i], c[0], c[1]) && is_edge(hexes[j], c[0], c[1])) ||
                (c.size() == 4 && is_face(hexes[i], c) && is_face(hexes[j], c));
      if (!ok) ++bad;
    }
  return bad;
}

/// Vertex links of a hex mesh given as connectivity. The link of node p has one vertex per edge at p (its other
/// node), one edge per face at p (the face's two edges at p) and one triangle per hex at p. A "digon" is two distinct
/// faces at p through the same two edges at p (two hexes that share two edges at p but not the face they span).
/// With straight edges, both faces leave p tangent to the same plane, so the link's digon has zero area in the sphere
/// of directions at p while the hex corners inside it must have positive area: no placement makes every corner
/// Jacobian at p positive. Uniform refinement keeps the link of every old node. Prints the nodes with a digon and
/// those whose link is not a sphere (interior) or a disc (boundary).
void diagnose_links(const std::vector<SHex>& hexes, const std::vector<SQuad>& boundary, const char* what) {
  std::set<std::uint32_t> on_boundary;
  for (const auto& q : boundary) on_boundary.insert(q.begin(), q.end());
  // per node: edge-neighbours (link vertices), faces at the node as (sorted pair of link vertices, face key)
  std::map<std::uint32_t, std::set<std::uint32_t>> lv;
  std::map<std::uint32_t, std::map<std::pair<std::uint32_t, std::uint32_t>, std::set<std::vector<std::uint32_t>>>> le;
  std::map<std::uint32_t, int> lf;
  for (const auto& h : hexes)
    for (int c = 0; c < 8; ++c) {
      const std::uint32_t p = h[static_cast<std::size_t>(c)];
      ++lf[p];
      std::vector<std::uint32_t> nb;
      for (const auto& e : kEdges) {
        if (e[0] == c) nb.push_back(h[static_cast<std::size_t>(e[1])]);
        if (e[1] == c) nb.push_back(h[static_cast<std::size_t>(e[0])]);
      }
      for (auto n : nb) lv[p].insert(n);
      for (const auto& f : kFaces) {
        int at = -1;
        for (int k = 0; k < 4; ++k)
          if (f[k] == c) at = k;
        if (at < 0) continue;
        const std::uint32_t a = h[static_cast<std::size_t>(f[(at + 1) & 3])], b = h[static_cast<std::size_t>(f[(at + 3) & 3])];
        std::vector<std::uint32_t> key{h[static_cast<std::size_t>(f[0])], h[static_cast<std::size_t>(f[1])],
                                       h[static_cast<std::size_t>(f[2])], h[static_cast<std::size_t>(f[3])]};
        std::sort(key.begin(), key.end());
        le[p][std::minmax(a, b)].insert(key);
      }
    }
  std::size_t digon_nodes = 0, digon_interior = 0, bad_topology = 0;
  std::string first, bad_list;
  for (const auto& [p, edges] : le) {
    std::size_t e = 0, digons = 0;
    for (const auto& [pair, faces] : edges) {
      e += faces.size();
      if (faces.size() > 1) ++digons;
    }
    const long chi = static_cast<long>(lv[p].size()) - static_cast<long>(e) + lf[p];
    const bool bnd = on_boundary.count(p) != 0;
    if (chi != (bnd ? 1 : 2)) {
      ++bad_topology;
      bad_list += " " + std::to_string(p) + (bnd ? "b" : "i") + ":" + std::to_string(chi);
    }
    if (digons) {
      ++digon_nodes;
      if (!bnd) ++digon_interior;
      if (first.empty())
        first = "node " + std::to_string(p) + (bnd ? " (boundary)" : " (interior)") + ": " + std::to_string(digons) +
                " digon(s), link V-E+F = " + std::to_string(chi);
    }
  }
  std::cout << what << ": " << le.size() << " nodes, " << digon_nodes << " with a digon in their link ("
            << digon_interior << " interior), " << bad_topology
            << " whose link Euler characteristic is not that of a sphere/disc (node, b/i, V-E+F:" << bad_list
            << "); first digon: " << first << "\n";
}


using hexloom::Vec3;

/// The canonical apex cell of the unit square pyramid with its apex at height h: apex, the 4 apex-edge midpoints,
/// the 4 triangle centroids, the pyramid's centroid (node ids of hexsearch::apex_cell_surface()).
std::vector<Vec3> apex_cell_nodes(double h) {
  const Vec3 b[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Vec3 a{0.5, 0.5, h};
  std::vector<Vec3> p(10);
  p[0] = a;
  p[1] = (b[0] + b[1] + b[2] + b[3] + a) / 5.0;  // the centroid of the 5 vertices (the cubical subdivision's centre)
  for (int i = 0; i < 4; ++i) {
    p[static_cast<std::size_t>(2 + i)] = (a + b[i]) * 0.5;
    p[static_cast<std::size_t>(6 + i)] = (a + b[i] + b[(i + 1) % 4]) / 3.0;
  }
  return p;
}

struct Embedded {
  std::size_t inverted = 0;
  double min_sj = 0;
  std::vector<double> sj;
};

Embedded measure(const hexloom::HexMesh& m) {
  Embedded e;
  e.min_sj = 1;
  for (std::size_t h = 0; h < m.num_hexes(); ++h) {
    hexloom::quality::HexCoords c;
    for (int i = 0; i < 8; ++i) c[static_cast<std::size_t>(i)] = m.position(m.hexes().raw()[h][static_cast<std::size_t>(i)]);
    const double sj = hexloom::quality::hex_scaled_jacobian(c);
    e.sj.push_back(sj);
    e.min_sj = std::min(e.min_sj, sj);
    if (sj <= 0) ++e.inverted;
  }
  return e;
}

/// Untangle and smooth with the boundary fixed; prints what happened.
Embedded untangle_and_smooth(hexloom::HexMesh& m, const char* what) {
  namespace primal = hexloom::primal;
  primal::UntangleOptions uo;
  uo.max_passes = 400;
  uo.stall_passes = 20;
  uo.laplacian_resets = 4;
  uo.global_rings = 6;
  const auto ur = primal::untangle(m, uo);
  std::cout << what << ": untangle: inverted " << ur.inverted_before << " -> " << ur.inverted_after << ", min SJ "
            << ur.min_sj_before << " -> " << ur.min_sj_after << ", " << ur.passes << " passes, " << ur.seconds << " s\n";
  if (ur.inverted_after == 0) {
    primal::SmoothOptions so;
    so.max_sweeps = 200;
    const auto sr = primal::smooth_shape(m, so);
    std::cout << what << ": smooth: min SJ " << sr.min_sj_before << " -> " << sr.min_sj_after << "\n";
  }
  return measure(m);
}

void report(const hexloom::HexMesh& m, const Embedded& e, const char* what) {
  std::cout << what << ": " << m.num_hexes() << " hexes, " << e.inverted << " with scaled Jacobian <= 0, min SJ "
            << e.min_sj;
  double mean = 0;
  for (double v : e.sj) mean += v;
  std::cout << ", mean " << mean / static_cast<double>(e.sj.size()) << "\n";
  if (e.inverted) {
    std::cout << "  worst:";
    std::vector<std::size_t> order(e.sj.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return e.sj[a] < e.sj[b]; });
    for (std::size_t k = 0; k < std::min<std::size_t>(8, order.size()) && e.sj[order[k]] <= 0; ++k)
      std::cout << " hex " << order[k] << " (" << e.sj[order[k]] << ")";
    std::cout << "\n";
  }
  const auto v = hexloom::primal::check_jacobians(m);
  std::cout << "  Bernstein check of det J: " << v.valid << " valid, " << v.invalid << " invalid, " << v.undetermined
            << " undetermined\n";
}

int embed(const std::string& path, bool refine, double height, const std::string& out_path) {
  std::vector<SHex> g;
  if (!read_hexes(path, g)) {
    std::cerr << path << ": cannot read the hexes\n";
    return 2;
  }
  const auto surface = apex_cell_surface();
  std::cout << "G: " << g.size() << " hexes; weak check '" << check_mesh_of(g, surface, Rule::weak)
            << "', manifold-links check '" << check_mesh_of(g, surface, Rule::manifold_links) << "', strict check '"
            << check_mesh_of(g, surface, Rule::complex) << "'\n";
  std::uint32_t nn = 0;
  for (const auto& h : g)
    for (auto n : h) nn = std::max(nn, n + 1);
  const auto canon = apex_cell_nodes(height);
  std::vector<Vec3> pos(nn);
  for (std::size_t i = 0; i < canon.size(); ++i) pos[i] = canon[i];
  // interior nodes: near the cell's centre (a small deterministic spread), then Laplacian averaging on hex edges
  {
    Vec3 c{};
    for (const auto& p : canon) c += p;
    c = c / static_cast<double>(canon.size());
    for (std::uint32_t n = 10; n < nn; ++n)
      pos[n] = c + Vec3{0.01 * std::sin(1.3 * n), 0.01 * std::cos(0.7 * n), 0.01 * std::sin(2.1 * n)};
    std::vector<std::vector<std::uint32_t>> nb(nn);
    for (const auto& h : g)
      for (const auto& e : kEdges) {
        nb[h[e[0]]].push_back(h[e[1]]);
        nb[h[e[1]]].push_back(h[e[0]]);
      }
    for (int it = 0; it < 300; ++it)
      for (std::uint32_t n = 10; n < nn; ++n) {
        Vec3 s{};
        for (auto k : nb[n]) s += pos[k];
        pos[n] = s / static_cast<double>(nb[n].size());
      }
  }
  hexloom::HexMesh m;
  for (const auto& p : pos) m.add_node(p);
  for (const auto& h : g) {
    hexloom::Hex hx;
    for (int k = 0; k < 8; ++k) hx[static_cast<std::size_t>(k)] = hexloom::NodeId(h[static_cast<std::size_t>(k)]);
    m.add_hex(hx);
  }
  {
    const auto bad = hexloom::check_valid(m);
    std::cout << "G check_valid: " << (bad.empty() ? "ok" : bad.front()) << " (" << bad.size() << " issues)\n";
  }
  diagnose_links(g, surface, "G links");
  report(m, measure(m), "G at the start");
  Embedded e = untangle_and_smooth(m, "G");
  report(m, e, "G after untangling");
  HexTemplate t;
  if (!refine) {
    if (e.inverted) return 1;
    t.name = "apex_cell";
    t.quads = surface;
    t.hexes = g;
  } else {
    const Refinement r = refine_2x2x2(g, surface);
    if (!r.error.empty()) {
      std::cerr << "refinement: " << r.error << "\n";
      return 2;
    }
    const auto want = refine_surface_2x2(surface);
    std::cout << "G refined: " << r.hexes.size() << " hexes, " << r.node_count << " nodes; boundary "
              << r.quads.size() << " quads, the 2x2 refinement of the cell's surface: "
              << (canonical_code(r.quads) == canonical_code(want) ? "yes" : "NO") << "; strict check_mesh_of: '"
              << check_mesh_of(r.hexes, r.quads, Rule::complex) << "'\n";
    hexloom::HexMesh mr;
    for (std::uint32_t n = 0; n < r.node_count; ++n) {
      if (n < r.first_new_node) {
        mr.add_node(m.position(hexloom::NodeId(n)));
        continue;
      }
      Vec3 s{};
      for (auto p : r.parents[n - r.first_new_node]) s += m.position(hexloom::NodeId(p));
      mr.add_node(s / static_cast<double>(r.parents[n - r.first_new_node].size()));
    }
    for (const auto& h : r.hexes) {
      hexloom::Hex hx;
      for (int k = 0; k < 8; ++k) hx[static_cast<std::size_t>(k)] = hexloom::NodeId(h[static_cast<std::size_t>(k)]);
      mr.add_hex(hx);
    }
    diagnose_links(r.hexes, r.quads, "refined links");
    const auto bad = hexloom::check_valid(mr);
    std::cout << "refined check_valid: " << (bad.empty() ? "ok" : bad.front()) << " (" << bad.size() << " issues)\n";
    report(mr, measure(mr), "refined at the start");
    e = untangle_and_smooth(mr, "refined");
    report(mr, e, "refined after untangling");
    if (e.inverted) return 1;
    m = std::move(mr);
    t.name = "apex_cell_2x2";
    t.quads = r.quads;
    t.hexes = r.hexes;
  }
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    const Vec3& p = m.position(hexloom::NodeId(static_cast<std::uint32_t>(n)));
    t.nodes.push_back({p.x, p.y, p.z});
  }
  if (!out_path.empty()) {
    std::ofstream out(out_path);
    out << format_template(t, "hex mesh of the apex cell, apex height " + std::to_string(height) +
                                  "; written by bench/hexsearch/apex_template embed");
    std::cout << "written " << out_path << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "diagnose-known") {
    // the link check on meshes that are complexes: it must find nothing
    for (const auto& s : {diced_tet_surface(), cube_2x2_surface()}) {
      const auto r = search_hex_mesh(s, next_free_node(s));
      if (!r.closed) return 1;
      diagnose_links(r.hexes, s, s.size() == 12 ? "diced tet (4 hexes)" : "2x2x2 cube (8 hexes)");
      const Refinement rr = refine_2x2x2(r.hexes, s);
      diagnose_links(rr.hexes, rr.quads, "  refined");
    }
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "diagnose") {
    std::vector<SHex> g;
    if (!read_hexes(argv[2], g)) return 2;
    const auto s = argc > 3 && std::string(argv[3]) == "schneiders" ? schneiders_surface() : apex_cell_surface();
    diagnose_links(g, s, "links");
    const Refinement r = refine_2x2x2(g, s);
    diagnose_links(r.hexes, r.quads, "links after 2x2x2 refinement");
    std::cout << "refined strict check_mesh_of: '" << check_mesh_of(r.hexes, r.quads, Rule::complex) << "'\n";
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "embed")
    return embed(argv[2], argc > 3 && std::string(argv[3]) == "1", argc > 4 ? std::atof(argv[4]) : 0.6,
                 argc > 5 ? argv[5] : "");
  if (argc < 2 || std::string(argv[1]) != "search") {
    std::cerr << "usage: apex_template search <table_quads> <out_prefix> | embed <mesh.hexes> <0|1> [h] [out.hxt]\n";
    return 2;
  }
  const std::size_t tq = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 20;
  const std::string prefix = argc > 3 ? argv[3] : "weak";
  const std::string rule_arg = argc > 4 ? argv[4] : "weak";
  const Rule rule = rule_arg == "complex"          ? Rule::complex
                    : rule_arg == "manifold_links" ? Rule::manifold_links
                    : rule_arg == "links_faces"    ? Rule::links_faces
                                                   : Rule::weak;
  MeshTable::Options to;
  to.max_quads = tq;
  to.seconds = argc > 5 ? std::atof(argv[5]) : 1200;
  to.max_entries = 2000000;
  to.rule = rule;
  const auto t0 = std::chrono::steady_clock::now();
  const MeshTable table = MeshTable::build(to);
  std::cout << rule_name(rule) << " table up to " << tq << " quads: " << table.size() << " entries ("
            << (table.complete() ? "complete" : "budget reached") << "), at most " << table.max_hexes() << " hexes, "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  int rc = 0;
  for (const std::string which : {"apex", "schneiders"}) {
    const auto s = which == "apex" ? apex_cell_surface() : schneiders_surface();
    SearchOptions o;
    o.table = &table;
    o.rule = rule;
    o.seconds = 120;
    const auto r = search_hex_mesh(s, next_free_node(s), o);
    if (!r.closed) {
      std::cout << which << ": open: " << r.reason << "\n";
      rc = 1;
      continue;
    }
    std::cout << which << " (" << s.size() << " quads): " << r.hexes.size() << " hexes, " << r.new_nodes
              << " interior nodes, " << r.expanded << " expanded, " << r.seconds << " s; weak check: '"
              << check_mesh_of(r.hexes, s, Rule::weak) << "'; manifold-links check: '"
              << check_mesh_of(r.hexes, s, Rule::manifold_links) << "'; strict check: '" << check_mesh_of(r.hexes, s, Rule::complex)
              << "'; pairs not glued as a complex: " << bad_pairs(r.hexes) << "\n";
    std::ofstream out(prefix + "_" + which + ".hexes");
    out << "# " << rule_name(rule) << "-rule hex mesh of hexsearch::" << (which == "apex" ? "apex_cell_surface" : "schneiders_surface")
        << "(), table up to " << tq << " quads\n"
        << r.hexes.size() << "\n";
    for (const auto& h : r.hexes) {
      for (int k = 0; k < 8; ++k) out << h[k] << (k < 7 ? ' ' : '\n');
    }
  }
  return rc;
}

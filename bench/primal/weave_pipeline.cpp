// The primal pipeline of `mesh volume` (place_interior_nodes -> auto_pillow) on a weave dump
// (primal_weave_dump), with a diagnosis of the hexes that stay inverted: boundary faces, boundary
// edges of valence 1 (two faces of one hex on one surface), interior edges of bad valence. Run:
//   build/untangle/bench/primal/primal_weave_pipeline DUMP.txt [out.vtu]
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <tuple>
#include <algorithm>
#include <string>
#include <map>
#include <set>

#include "hexloom/core/log.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/link_repair.hpp"
#include "hexloom/primal/map_volume.hpp"
#include "hexloom/primal/pillow.hpp"
#include "hexloom/primal/placement.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/primal/validity.hpp"
#include "hexloom/primal/vtk_export.hpp"
#include "weave_case.hpp"
#include <fmt/format.h>

using namespace hexloom;

namespace {

void diagnose(const HexMesh& m, const char* stage) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> valence;
  for (const Hex& h : m.hexes())
    for (const auto& e : hexdesc::edge_nodes) {
      auto a = h[e[0]].v, b = h[e[1]].v;
      valence[{std::min(a, b), std::max(a, b)}]++;
    }
  std::set<std::uint32_t> bnode;
  std::set<std::pair<std::uint32_t, std::uint32_t>> bedge;
  std::map<std::uint32_t, int> bfaces_of_hex;
  for (const HexFace& f : m.boundary_faces()) {
    Quad q = m.face_nodes(f.hex, f.face);
    bfaces_of_hex[f.hex.v]++;
    for (int i = 0; i < 4; ++i) {
      bnode.insert(q[i].v);
      auto a = q[i].v, b = q[(i + 1) % 4].v;
      bedge.insert({std::min(a, b), std::max(a, b)});
    }
  }
  std::map<int, int> hist_int, hist_bnd;
  for (auto& [e, v] : valence) (bedge.count(e) ? hist_bnd : hist_int)[v]++;
  std::printf("[%s] interior edge valences:", stage);
  for (auto [v, c] : hist_int) std::printf(" %d:%d", v, c);
  std::printf("   boundary edge valences:");
  for (auto [v, c] : hist_bnd) std::printf(" %d:%d", v, c);
  std::printf("\n");
  auto sj = primal::hex_metric_values(m, quality::Metric::ScaledJacobian);
  for (std::size_t h = 0; h < m.num_hexes(); ++h) {
    if (sj[h] > 0.05) continue;
    const Hex& x = m.hexes().raw()[h];
    std::printf("  hex %zu sj %.3f bfaces %d edges:", h, sj[h], bfaces_of_hex.count(h) ? bfaces_of_hex[h] : 0);
    for (const auto& e : hexdesc::edge_nodes) {
      auto a = x[e[0]].v, b = x[e[1]].v;
      std::pair<std::uint32_t, std::uint32_t> k{std::min(a, b), std::max(a, b)};
      int v = valence[k];
      bool b_ = bedge.count(k) > 0;
      bool bad = b_ ? v == 1 || v >= 4 : v <= 2 || v >= 6;
      std::printf(" %s%d%s", b_ ? "b" : "", v, bad ? "!" : "");
    }
    std::printf("  nodes:");
    for (NodeId n : x) std::printf(" %u%s", n.v, bnode.count(n.v) ? "b" : "");
    std::printf("\n");
    // the corners that are bad: node at the corner and its three edge neighbours
    static const int cols[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    for (int c = 0; c < 8; ++c) {
      Vec3 p0 = m.position(x[c]);
      Vec3 a0 = m.position(x[cols[c][0]]) - p0, a1 = m.position(x[cols[c][1]]) - p0, a2 = m.position(x[cols[c][2]]) - p0;
      double l = norm(a0) * norm(a1) * norm(a2);
      double sjc = l > 0 ? dot(a0, cross(a1, a2)) / l : -1;
      if (sjc < 0.02)
        std::printf("      corner %d node %u%s sj %.4f\n", c, x[c].v, bnode.count(x[c].v) ? "b" : "", sjc);
    }
  }
}

/// Topology: faces sharing two edges, node links that are not spheres/disks.
void topology(const HexMesh& m, const char* stage) {
  using E = std::pair<std::uint32_t, std::uint32_t>;
  auto ek = [](std::uint32_t a, std::uint32_t b) { return E{std::min(a, b), std::max(a, b)}; };
  // distinct faces by sorted node set
  std::map<std::array<std::uint32_t, 4>, Quad> faces;
  for (const Hex& h : m.hexes())
    for (const auto& f : hexdesc::face_nodes) {
      Quad q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v};
      std::sort(k.begin(), k.end());
      faces.emplace(k, q);
    }
  std::map<E, std::vector<std::array<std::uint32_t, 4>>> edge_faces;
  for (auto& [k, q] : faces)
    for (int i = 0; i < 4; ++i) edge_faces[ek(q[i].v, q[(i + 1) % 4].v)].push_back(k);
  std::map<std::pair<std::array<std::uint32_t, 4>, std::array<std::uint32_t, 4>>, int> shared;
  for (auto& [e, fs] : edge_faces)
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) shared[{std::min(fs[i], fs[j]), std::max(fs[i], fs[j])}]++;
  int doublets = 0;
  for (auto& [pr, c] : shared)
    if (c >= 2) {
      ++doublets;
      std::printf("  [%s] faces {%u %u %u %u} and {%u %u %u %u} share %d edges\n", stage, pr.first[0], pr.first[1],
                  pr.first[2], pr.first[3], pr.second[0], pr.second[1], pr.second[2], pr.second[3], c);
    }
  // node links: corner triangles (3 edge-neighbours of the corner); each link edge in 2 triangles (interior)
  static const int cols[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  std::map<std::uint32_t, std::map<E, int>> link;
  std::map<std::uint32_t, std::set<std::uint32_t>> lv;
  std::map<std::uint32_t, int> lf;
  for (const Hex& h : m.hexes())
    for (int c = 0; c < 8; ++c) {
      auto n = h[c].v;
      for (int k = 0; k < 3; ++k) {
        link[n][ek(h[cols[c][k]].v, h[cols[c][(k + 1) % 3]].v)]++;
        lv[n].insert(h[cols[c][k]].v);
      }
      lf[n]++;
    }
  int bad = 0;
  for (auto& [n, es] : link) {
    int open = 0, over = 0;
    for (auto& [e, c] : es) {
      if (c == 1) ++open;
      if (c > 2) ++over;
    }
    long chi = static_cast<long>(lv[n].size()) - static_cast<long>(es.size()) + lf[n];
    if (over > 0 || (open == 0 && chi != 2) || (open > 0 && chi != 1)) {
      ++bad;
      std::printf("  [%s] node %u: link V %zu E %zu F %d chi %ld, open edges %d, over-shared %d\n", stage, n,
                  lv[n].size(), es.size(), lf[n], chi, open, over);
    }
  }
  {
    // corner tets on the same four nodes with opposite orientations: det A = -det B for any positions
    std::map<std::array<std::uint32_t, 4>, std::vector<std::pair<int, std::uint32_t>>> tets;
    for (std::size_t h = 0; h < m.num_hexes(); ++h) {
      const Hex& x = m.hexes().raw()[h];
      for (int c = 0; c < 8; ++c) {
        std::array<std::uint32_t, 4> t{x[c].v, x[cols[c][0]].v, x[cols[c][1]].v, x[cols[c][2]].v};
        int parity = 0;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j) parity ^= t[i] > t[j];
        std::sort(t.begin(), t.end());
        tets[t].push_back({parity, static_cast<std::uint32_t>(h)});
      }
    }
    int conflicts = 0;
    for (auto& [t, v] : tets) {
      bool p0 = false, p1 = false;
      for (auto& e : v) (e.first ? p1 : p0) = true;
      if (p0 && p1) {
        ++conflicts;
        std::printf("  [%s] tet {%u %u %u %u} in opposite orientations (hexes", stage, t[0], t[1], t[2], t[3]);
        for (auto& e : v) std::printf(" %u", e.second);
        std::printf(")\n");
      }
    }
    std::printf("[%s] %d corner tets with opposite orientations\n", stage, conflicts);
    // interior faces must be traversed in opposite cyclic orders by their two hexes
    std::map<std::array<std::uint32_t, 4>, std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 4>>>> fo;
    for (std::size_t h = 0; h < m.num_hexes(); ++h) {
      const Hex& x = m.hexes().raw()[h];
      for (const auto& f : hexdesc::face_nodes) {
        std::array<std::uint32_t, 4> q{x[f[0]].v, x[f[1]].v, x[f[2]].v, x[f[3]].v}, k = q;
        std::sort(k.begin(), k.end());
        fo[k].push_back({static_cast<std::uint32_t>(h), q});
      }
    }
    int same = 0;
    for (auto& [k, v] : fo) {
      if (v.size() != 2) continue;
      auto a = v[0].second, b = v[1].second;
      int i = 0;
      while (b[i] != a[0]) ++i;
      // opposite orientation: b = a reversed starting at a[0]
      bool opposite = b[(i + 1) % 4] == a[3];
      if (!opposite) {
        ++same;
        std::printf("  [%s] face {%u %u %u %u} has the same orientation in hexes %u and %u\n", stage, k[0], k[1], k[2],
                    k[3], v[0].first, v[1].first);
      }
    }
    std::printf("[%s] %d interior faces with inconsistent orientation\n", stage, same);
    // two hexes must meet in nothing, a node, an edge of both or a face of both
    std::vector<std::vector<std::uint32_t>> nh(m.num_nodes());
    for (std::size_t h = 0; h < m.num_hexes(); ++h)
      for (NodeId n : m.hexes().raw()[h]) nh[n.idx()].push_back(static_cast<std::uint32_t>(h));
    auto local_set = [&](std::uint32_t h, const std::vector<std::uint32_t>& nodes) {
      int mask = 0;
      const Hex& x = m.hexes().raw()[h];
      for (int i = 0; i < 8; ++i)
        if (std::find(nodes.begin(), nodes.end(), x[i].v) != nodes.end()) mask |= 1 << i;
      return mask;
    };
    auto is_cell = [&](int mask) {
      int c = __builtin_popcount(mask);
      if (c <= 1) return true;
      if (c == 2) {
        for (const auto& e : hexdesc::edge_nodes) if (mask == ((1 << e[0]) | (1 << e[1]))) return true;
        return false;
      }
      if (c == 4) {
        for (const auto& f : hexdesc::face_nodes) if (mask == ((1 << f[0]) | (1 << f[1]) | (1 << f[2]) | (1 << f[3]))) return true;
        return false;
      }
      return false;
    };
    int improper = 0;
    for (std::size_t h = 0; h < m.num_hexes(); ++h) {
      std::map<std::uint32_t, std::vector<std::uint32_t>> shared;
      for (NodeId n : m.hexes().raw()[h])
        for (std::uint32_t g : nh[n.idx()])
          if (g > h) shared[g].push_back(n.v);
      for (auto& [g, nodes] : shared) {
        if (nodes.size() < 2) continue;
        if (!is_cell(local_set(static_cast<std::uint32_t>(h), nodes)) || !is_cell(local_set(g, nodes))) {
          ++improper;
          std::printf("  [%s] hexes %zu and %u share nodes", stage, h, g);
          for (auto n : nodes) std::printf(" %u", n);
          std::printf(" that are not a common edge or face\n");
        }
      }
    }
    std::printf("[%s] %d hex pairs meeting improperly\n", stage, improper);
  }
  std::printf("[%s] topology: %d face pairs sharing two edges, %d nodes with a non-sphere/disk link\n", stage,
              doublets, bad);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: primal_weave_pipeline DUMP.txt [out.vtu]\n");
    return 2;
  }
  if (std::getenv("PRIMAL_DEBUG")) log::set_level(log::Level::Debug);
  auto c = weave_case::read(argv[1]);
  HexMesh& m = c.mesh;
  std::printf("%zu hexes, %zu nodes, %zu on the surface, check_valid %zu errors\n", m.num_hexes(), m.num_nodes(), c.k,
              check_valid(m).size());
  topology(m, "weave");
  if (std::getenv("PRIMAL_CAVITY")) {
    // experiment: is the cavity left by removing the defect hexes (plus rings) a mapped box?
    for (int stage = 0; stage < 2; ++stage) {
      HexMesh w = m;
      if (stage == 1) primal::repair_link_defects(w);
      auto rep = primal::find_link_defects(w);
      std::vector<HexId> seeds;
      for (auto& d : rep.defects) seeds.insert(seeds.end(), d.hexes.begin(), d.hexes.end());
      for (auto& [a, b] : rep.improper_pairs) {
        seeds.push_back(a);
        seeds.push_back(b);
      }
      for (int r = 0; r < 4; ++r) {
        auto C = primal::grow_hex_set(w, seeds, r);
        std::vector<std::uint8_t> in(w.num_hexes(), 0);
        for (HexId h : C) in[h.idx()] = 1;
        // faces of C not shared with another C hex
        std::map<std::array<std::uint32_t, 4>, std::vector<Quad>> fk;
        for (HexId h : C)
          for (int f = 0; f < 6; ++f) {
            Quad q = w.face_nodes(h, f);
            std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v};
            std::sort(k.begin(), k.end());
            fk[k].push_back(q);
          }
        QuadMesh qm;
        std::map<std::uint32_t, NodeId> loc;
        for (auto& [k, qs] : fk) {
          if (qs.size() != 1) continue;
          Quad l;
          for (int i = 0; i < 4; ++i) {
            auto [it, ins] = loc.try_emplace(qs[0][i].v, NodeId());
            if (ins) it->second = qm.add_node(w.position(qs[0][i]));
            l[i] = it->second;
          }
          qm.add_quad(l);
        }
        std::string what = "ok";
        try {
          primal::MapOptions mo;
          mo.pillow_doublets = false;
          auto mr = primal::map_volume(qm, mo);
          what = fmt::format("mapped {}x{}x{}", mr.a, mr.b, mr.c);
        } catch (const std::exception& e) {
          what = e.what();
        }
        std::printf("cavity stage %d rings %d: %zu hexes, %zu quads: %s\n", stage, r, C.size(), qm.num_quads(),
                    what.c_str());
      }
    }
  }
  Timer t;
  auto pr = primal::place_interior_nodes(m, c.k);
  std::printf("placement: %zu inverted, min sj %.4f\n", pr.smoothing.inverted_after, pr.smoothing.min_sj_after);
  diagnose(m, "placed");
  auto d = primal::find_doublets(m);
  std::printf("doublets: %s\n", d.to_string().c_str());
  auto pl = primal::auto_pillow(m);
  auto q = primal::hex_quality(m, quality::Metric::ScaledJacobian);
  auto cert = primal::check_jacobians(m);
  std::printf("after pillow: %zu hexes (+%zu), min sj %.4f mean %.4f, inverted %zu, certified %zu/%zu, %.2f s\n",
              m.num_hexes(), pl.new_hexes, q.min, q.average, primal::count_inverted(m).inverted, cert.valid,
              m.num_hexes(), t.seconds());
  diagnose(m, "pillowed");
  topology(m, "pillowed");
  if (argc > 2 && argv[2][0]) primal::write_vtk(m, argv[2]);
  if (const char* rings = std::getenv("PRIMAL_LOCAL")) {
    // experiment: pillow the tangle (inverted hexes + rings) and smooth again
    for (int round = 0; round < 3; ++round) {
      std::vector<HexId> bad;
      auto v = primal::hex_metric_values(m, quality::Metric::ScaledJacobian);
      for (std::size_t h = 0; h < v.size(); ++h)
        if (v[h] <= 0) bad.push_back(HexId(static_cast<std::uint32_t>(h)));
      if (bad.empty()) break;
      auto S = primal::grow_hex_set(m, bad, std::atoi(rings));
      auto r = primal::pillow(m, S);
      auto q = primal::hex_quality(m, quality::Metric::ScaledJacobian);
      std::printf("local pillow round %d of %zu hexes: %s, inverted %zu, min sj %.4f\n", round, S.size(),
                  r.status.failed() ? "FAILED" : "ok", primal::count_inverted(m).inverted, q.min);
    }
  }
  if (std::getenv("PRIMAL_WORST")) {
    // global phase only, then the worst corners (det / mean-edge^3) and whether their nodes are on the boundary
    HexMesh g = m;
    primal::UntangleOptions uo;
    uo.max_passes = 0;
    uo.global_rings = 30;
    if (std::getenv("PRIMAL_FREE")) {
      uo.boundary.mode = primal::BoundaryMode::Slide;
      uo.boundary.projector = [](NodeId, const Vec3& p) { return std::optional<Vec3>(p); };
    }
    primal::untangle(g, uo);
    std::set<std::uint32_t> bn;
    for (const HexFace& f : g.boundary_faces())
      for (NodeId n : g.face_nodes(f.hex, f.face)) bn.insert(n.v);
    static const int cols[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    std::vector<std::tuple<double, std::size_t, int>> worst;
    for (std::size_t h = 0; h < g.num_hexes(); ++h) {
      const Hex& x = g.hexes().raw()[h];
      for (int c = 0; c < 8; ++c) {
        Vec3 p0 = g.position(x[c]);
        Vec3 a0 = g.position(x[cols[c][0]]) - p0, a1 = g.position(x[cols[c][1]]) - p0, a2 = g.position(x[cols[c][2]]) - p0;
        double l = norm(a0) * norm(a1) * norm(a2);
        worst.emplace_back(l > 0 ? dot(a0, cross(a1, a2)) / l : -1, h, c);
      }
    }
    std::sort(worst.begin(), worst.end());
    for (int i = 0; i < 12; ++i) {
      auto [sjc, h, c] = worst[i];
      const Hex& x = g.hexes().raw()[h];
      std::printf("  worst corner sj %.5f hex %zu corner %d: node %u%s, edges to", sjc, h, c, x[c].v, bn.count(x[c].v) ? "b" : "");
      for (int k = 0; k < 3; ++k) std::printf(" %u%s", x[cols[c][k]].v, bn.count(x[cols[c][k]].v) ? "b" : "");
      std::printf("\n");
    }
    if (argc > 2 && argv[2][0]) primal::write_vtk(g, argv[2]);
  }
  if (std::getenv("PRIMAL_FREE")) {
    // experiment: boundary nodes slide without projection in the node-by-node passes (the global phase keeps
    // non-free nodes fixed): does freeing the boundary make the connectivity realizable?
    HexMesh f = m;
    primal::UntangleOptions uo;
    uo.boundary.mode = primal::BoundaryMode::Slide;
    uo.boundary.projector = [](NodeId, const Vec3& p) { return std::optional<Vec3>(p); };
    auto r = primal::untangle(f, uo);
    std::printf("free-boundary untangle: %zu -> %zu inverted, min sj %.4f\n", r.inverted_before, r.inverted_after,
                r.min_sj_after);
  }
  {
    // variant: pillow the raw connectivity first, then place
    auto c2 = weave_case::read(argv[1]);
    HexMesh& m2 = c2.mesh;
    std::vector<HexId> all;
    for (HexId h : id_range<HexId>(m2.num_hexes())) all.push_back(h);
    primal::PillowOptions po;
    po.smooth = false;
    primal::pillow(m2, all, po);
    auto pr2 = primal::place_interior_nodes(m2, c2.k);
    auto q2 = primal::hex_quality(m2, quality::Metric::ScaledJacobian);
    std::printf("pillow first then place: %zu hexes, inverted %zu, min sj %.4f mean %.4f\n", m2.num_hexes(),
                pr2.smoothing.inverted_after, q2.min, q2.average);
    diagnose(m2, "pillow-first");
  }
  if (argc > 3) {
    // variant: pillow the given hexes first (comma list), then the journal pipeline
    auto c3 = weave_case::read(argv[1]);
    HexMesh& m3 = c3.mesh;
    for (int a = 3; a < argc; ++a) {
      std::vector<HexId> set;
      std::string l = argv[a];
      for (std::size_t p = 0; p < l.size();) {
        std::size_t e = l.find(',', p);
        if (e == std::string::npos) e = l.size();
        set.push_back(HexId(static_cast<std::uint32_t>(std::stoul(l.substr(p, e - p)))));
        p = e + 1;
      }
      primal::PillowOptions po;
      po.smooth = false;
      auto r = primal::pillow(m3, set, po);
      std::printf("local pillow of %zu hexes: %s, +%zu hexes\n", set.size(), r.status.failed() ? "FAILED" : "ok",
                  r.new_hexes);
      topology(m3, "local-pillowed");
    }
    auto pr3 = primal::place_interior_nodes(m3, c3.k);
    std::printf("placed: inverted %zu min sj %.4f\n", pr3.smoothing.inverted_after, pr3.smoothing.min_sj_after);
    primal::auto_pillow(m3);
    auto q3 = primal::hex_quality(m3, quality::Metric::ScaledJacobian);
    std::printf("local pillow + pipeline: %zu hexes, inverted %zu, min sj %.4f mean %.4f\n", m3.num_hexes(),
                primal::count_inverted(m3).inverted, q3.min, q3.average);
    topology(m3, "final");
  }
  return 0;
}

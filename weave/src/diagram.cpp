/// @file diagram.cpp
/// Sheet diagrams as in Tautges, Blacker & Mitchell 1996 (Figures 2, 7-10): the loop as a polygon with face
/// ids outside and other-sheet ids inside, STC vertices labelled with hex ids. Layout: loop points on circles,
/// vertices by a barycentric (Tutte) embedding; drawing with cairo (SVG surface).
#include "hexloom/weave/diagram.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::weave {

namespace {
int local_index(const StcVertex& v, NodeId n) {
  for (int k = 0; k < 8; ++k)
    if (v.nodes[k] == n) return k;
  return -1;
}
int axis_of(int a, int b) {
  if (a < 0 || b < 0) return -1;
  for (int k = 0; k < 3; ++k)
    if (hexdesc::node_param[a][k] != hexdesc::node_param[b][k]) return k;
  return -1;
}
/// Which face direction d (0: edges n0n1/n2n3, 1: n1n2/n3n0) is parallel to local axis a of vertex v.
int face_dir(const StcVertex& v, const StcEdge& e, int a) {
  return axis_of(local_index(v, e.nodes[0]), local_index(v, e.nodes[1])) == a ? 0 : 1;
}
}  // namespace

SheetLayout sheet_layout(const Stc& stc, SheetId s) {
  SheetLayout L;
  const Sheet& sh = stc.sheets[s.idx()];
  std::unordered_map<std::uint64_t, int> loop_point;  // (quad, dir) -> loop point index
  for (std::size_t li = 0; li < sh.loops.size(); ++li) {
    const Loop& lp = stc.loops[sh.loops[li].idx()];
    const std::size_t n = lp.steps.size();
    double radius = li == 0 ? 1.0 : 0.25;
    double cx = 0, cy = 0;
    if (li > 0) {
      double a = 2 * std::numbers::pi * static_cast<double>(li - 1) / static_cast<double>(sh.loops.size() - 1);
      cx = sh.loops.size() > 2 ? 0.45 * std::cos(a) : 0.0;
      cy = sh.loops.size() > 2 ? 0.45 * std::sin(a) : 0.0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
      loop_point[(static_cast<std::uint64_t>(lp.steps[i].quad.v) << 1) | (lp.steps[i].entry % 2)] =
          static_cast<int>(L.loop_points.size());
      L.loop_points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
      L.loop_point_step.push_back(static_cast<std::uint32_t>(i));
      L.loop_point_loop.push_back(sh.loops[li]);
    }
  }
  std::unordered_map<std::uint64_t, int> vid;
  for (std::size_t i = 0; i < sh.vertices.size(); ++i)
    vid[static_cast<std::uint64_t>(sh.vertices[i].first.v) * 3 + static_cast<std::uint64_t>(sh.vertices[i].second)] =
        static_cast<int>(i);
  L.vertex_points.assign(sh.vertices.size(), {0, 0});
  std::vector<std::vector<int>> adj(sh.vertices.size());
  for (std::size_t i = 0; i < sh.vertices.size(); ++i) {
    auto [h, a] = sh.vertices[i];
    const StcVertex& V = stc.vertices[h.idx()];
    for (std::uint32_t f : V.cyclic[a]) {
      const StcEdge& e = stc.edges[f];
      int d = face_dir(V, e, a);
      if (!e.hexes[1].valid()) {
        auto it = loop_point.find((static_cast<std::uint64_t>(e.quad.v) << 1) | static_cast<std::uint64_t>(d));
        if (it == loop_point.end()) continue;
        L.segments.push_back({-1 - it->second, static_cast<int>(i), f});
        adj[i].push_back(-1 - it->second);
        continue;
      }
      HexId o = e.hexes[0] == h ? e.hexes[1] : e.hexes[0];
      const StcVertex& W = stc.vertices[o.idx()];
      NodeId n0 = e.nodes[d], n1 = e.nodes[(d + 1) % 4];
      int a2 = axis_of(local_index(W, n0), local_index(W, n1));
      auto it = vid.find(static_cast<std::uint64_t>(o.v) * 3 + static_cast<std::uint64_t>(a2));
      if (it == vid.end()) continue;
      adj[i].push_back(it->second);
      if (static_cast<int>(i) < it->second) L.segments.push_back({static_cast<int>(i), it->second, f});
    }
  }
  for (int it = 0; it < 500; ++it)
    for (std::size_t i = 0; i < adj.size(); ++i) {
      if (adj[i].empty()) continue;
      double x = 0, y = 0;
      for (int j : adj[i]) {
        const auto& p = j < 0 ? L.loop_points[static_cast<std::size_t>(-1 - j)] : L.vertex_points[static_cast<std::size_t>(j)];
        x += p.x;
        y += p.y;
      }
      L.vertex_points[i] = {x / static_cast<double>(adj[i].size()), y / static_cast<double>(adj[i].size())};
    }
  return L;
}

std::vector<std::string> write_sheet_diagrams(const Stc& stc, const std::string& prefix, DiagramFormat format) {
  std::vector<std::string> files;
  const char* ext = format == DiagramFormat::Svg ? "svg" : format == DiagramFormat::Png ? "png" : "pdf";
  for (std::size_t s = 0; s < stc.sheets.size(); ++s) {
    SheetLayout L = sheet_layout(stc, SheetId(s));
    const Sheet& sh = stc.sheets[s];
    std::string name = fmt::format("{}{}.{}", prefix, s, ext);
    const double W = 800, C = 400, R = 330;
    cairo_surface_t* surf = format == DiagramFormat::Svg   ? cairo_svg_surface_create(name.c_str(), W, W)
                            : format == DiagramFormat::Pdf ? cairo_pdf_surface_create(name.c_str(), W, W)
                                                           : cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 800);
    if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(surf);
      throw Error(fmt::format("draw sheet {}: cannot write file '{}'", s, name));
    }
    cairo_t* cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    auto X = [&](const SheetLayout::Point& p) { return C + R * p.x; };
    auto Y = [&](const SheetLayout::Point& p) { return C - R * p.y; };
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 14);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 10, 20);
    cairo_show_text(cr, fmt::format("sheet {}{}{}", s, sh.merged() ? " (merged)" : "",
                                    sh.self_intersecting ? " (self-intersecting)" : "").c_str());
    // loops as polygons
    cairo_set_line_width(cr, 1.5);
    for (std::size_t i = 0; i < L.loop_points.size();) {
      std::size_t j = i;
      while (j < L.loop_points.size() && L.loop_point_loop[j] == L.loop_point_loop[i]) ++j;
      cairo_move_to(cr, X(L.loop_points[i]), Y(L.loop_points[i]));
      for (std::size_t k = i + 1; k < j; ++k) cairo_line_to(cr, X(L.loop_points[k]), Y(L.loop_points[k]));
      cairo_close_path(cr);
      cairo_stroke(cr);
      i = j;
    }
    // sheetchord segments
    cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
    cairo_set_line_width(cr, 1.0);
    for (const auto& sg : L.segments) {
      const auto& a = sg.a < 0 ? L.loop_points[static_cast<std::size_t>(-1 - sg.a)] : L.vertex_points[static_cast<std::size_t>(sg.a)];
      const auto& b = sg.b < 0 ? L.loop_points[static_cast<std::size_t>(-1 - sg.b)] : L.vertex_points[static_cast<std::size_t>(sg.b)];
      cairo_move_to(cr, X(a), Y(a));
      cairo_line_to(cr, X(b), Y(b));
      cairo_stroke(cr);
    }
    // loop labels: face id outside, other sheet inside
    cairo_set_font_size(cr, 9);
    for (std::size_t i = 0; i < L.loop_points.size(); ++i) {
      const Loop& lp = stc.loops[L.loop_point_loop[i].idx()];
      const LoopStep& st = lp.steps[L.loop_point_step[i]];
      int d = st.entry % 2;
      LoopId other_loop = stc.loop_of[st.quad.idx()][1 - d];
      SheetId other = stc.loops[other_loop.idx()].sheet;
      const auto& p = L.loop_points[i];
      double r = std::hypot(p.x, p.y) + 1e-12;
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, X(p) + 14 * p.x / r - 6, Y(p) - 14 * p.y / r + 3);
      cairo_show_text(cr, fmt::format("{}", st.quad.v).c_str());
      cairo_set_source_rgb(cr, 0.7, 0.1, 0.1);
      cairo_move_to(cr, X(p) - 14 * p.x / r - 4, Y(p) + 14 * p.y / r + 3);
      cairo_show_text(cr, fmt::format("{}", other.v).c_str());
    }
    // STC vertices labelled with hex ids
    cairo_set_source_rgb(cr, 0, 0.5, 0);
    for (std::size_t i = 0; i < L.vertex_points.size(); ++i) {
      const auto& p = L.vertex_points[i];
      cairo_arc(cr, X(p), Y(p), 2.5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
      cairo_move_to(cr, X(p) + 3, Y(p) - 3);
      cairo_show_text(cr, fmt::format("{}", sh.vertices[i].first.v).c_str());
    }
    cairo_destroy(cr);
    if (format == DiagramFormat::Png && cairo_surface_write_to_png(surf, name.c_str()) != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(surf);
      throw Error(fmt::format("draw sheet {}: cannot write file '{}'", s, name));
    }
    cairo_surface_finish(surf);
    auto status = cairo_surface_status(surf);
    cairo_surface_destroy(surf);
    if (status != CAIRO_STATUS_SUCCESS) throw Error(fmt::format("draw sheet {}: cannot write file '{}'", s, name));
    files.push_back(name);
  }
  return files;
}

std::string dump_stc(const Stc& stc) {
  std::string out = fmt::format("STC: {} loops, {} sheets ({} merged, {} self-intersecting), {} chords ({} blind, "
                                "{} self-intersecting), {} STC vertices, {} STC edges, {} 2-cells, {} whiskers\n",
                                stc.loops.size(), stc.sheets.size(), stc.num_merged_sheets(),
                                stc.num_self_intersecting_sheets(), stc.chords.size(), stc.num_blind_chords(),
                                stc.num_self_intersecting_chords(), stc.vertices.size(), stc.edges.size(),
                                stc.cells.size(), stc.whiskers.size());
  for (std::size_t l = 0; l < stc.loops.size(); ++l) {
    const Loop& lp = stc.loops[l];
    out += fmt::format("loop l{} on sheet s{}{}:", l, lp.sheet.v,
                       lp.self_intersections ? fmt::format(" ({} self-intersections)", lp.self_intersections) : "");
    for (const LoopStep& st : lp.steps) out += fmt::format(" q{}", st.quad.v);
    out += "\n";
  }
  for (std::size_t s = 0; s < stc.sheets.size(); ++s) {
    const Sheet& sh = stc.sheets[s];
    out += fmt::format("sheet s{}: loops", s);
    for (LoopId l : sh.loops) out += fmt::format(" l{}", l.v);
    out += fmt::format(", {} sheetchords, {} vertices{}\n", sh.sheetchords.size(), sh.vertices.size(),
                       sh.self_intersecting ? ", self-intersecting" : "");
  }
  for (std::size_t c = 0; c < stc.chords.size(); ++c) {
    const Chord& ch = stc.chords[c];
    out += fmt::format("chord c{} = s{} x s{}{}{}:", c, ch.sheets[0].v, ch.sheets[1].v, ch.blind ? " blind" : "",
                       ch.self_intersecting ? " self-intersecting" : "");
    for (std::size_t i = 0; i < ch.edges.size(); ++i) {
      const StcEdge& e = stc.edges[ch.edges[i]];
      if (e.quad.valid()) out += fmt::format(" [q{}]", e.quad.v);
      else out += fmt::format(" e{}", ch.edges[i]);
      if (i < ch.vertices.size()) out += fmt::format(" h{}", ch.vertices[i].v);
    }
    out += "\n";
  }
  for (const StcVertex& v : stc.vertices)
    out += fmt::format("vertex h{}: sheets s{} s{} s{}, chords c{} c{} c{}\n", v.hex.v, v.sheets[0].v, v.sheets[1].v,
                       v.sheets[2].v, v.chords[0].v, v.chords[1].v, v.chords[2].v);
  if (!stc.whiskers.empty()) {
    out += "whiskers:";
    for (auto w : stc.whiskers) out += fmt::format(" e{}", w);
    out += "\n";
  }
  return out;
}

}  // namespace hexloom::weave

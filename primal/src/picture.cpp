// Mesh pictures with cairo (painter's algorithm over boundary faces, flat shading).
#include "hexloom/primal/picture.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "detail/face_key.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/vtk_export.hpp"

namespace hexloom::primal {

Rgb quality_colour(double sj) {
  // Hue from 0 (red) at sj <= 0 to 240 degrees (blue) at sj = 1, as CUBIT's quality colours.
  double t = std::clamp(sj, 0.0, 1.0);
  double h = 240.0 * t / 60.0;
  int i = std::min(static_cast<int>(h), 3);
  double f = h - i;
  switch (i) {
    case 0: return {1, f, 0};          // red -> yellow
    case 1: return {1 - f, 1, 0};      // yellow -> green
    case 2: return {0, 1, f};          // green -> cyan
    default: return {0, 1 - f, 1};     // cyan -> blue
  }
}

CutPlane centre_cut(const HexMesh& m, int axis) {
  CutPlane c;
  c.point = m.bbox().center();
  c.normal = Vec3{axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
  return c;
}

namespace {
bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
struct DrawFace {
  std::array<Vec3, 4> p;  // world positions
  double sj = 1;
  double depth = 0;
  double shade = 1;
};
}  // namespace

void write_picture(const HexMesh& m, const std::string& path, const PictureOptions& opt) {
  enum class Fmt { Png, Svg, Pdf } fmt_kind;
  if (ends_with(path, ".png")) fmt_kind = Fmt::Png;
  else if (ends_with(path, ".svg")) fmt_kind = Fmt::Svg;
  else if (ends_with(path, ".pdf")) fmt_kind = Fmt::Pdf;
  else throw ExportError(fmt::format("hardcopy \"{}\": unknown picture format (use .png, .svg or .pdf)", path));
  if (opt.width <= 0 || opt.height <= 0) throw ExportError(fmt::format("hardcopy \"{}\": bad picture size", path));

  // Camera frame: v points from the eye into the scene.
  const double az = opt.azimuth_deg * M_PI / 180, el = opt.elevation_deg * M_PI / 180;
  const Vec3 v = -Vec3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  Vec3 up{0, 0, 1};
  if (std::abs(dot(up, v)) > 0.99) up = {0, 1, 0};
  const Vec3 right = normalized(cross(v, up)), screen_up = cross(right, v);

  auto sj = hex_metric_values(m, quality::Metric::ScaledJacobian);
  std::vector<std::uint8_t> keep(m.num_hexes(), 1);
  std::vector<Vec3> centroid(m.num_hexes());
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    Vec3 c{};
    for (NodeId n : m.hex(h)) c += m.position(n) * 0.125;
    centroid[h.idx()] = c;
    if (opt.cut && dot(c - opt.cut->point, opt.cut->normal) > 0) keep[h.idx()] = 0;
  }
  const Vec3 centre = m.bbox().center();
  std::vector<DrawFace> faces;
  auto add_face = [&](HexId h, int f, const Vec3& shift, double shrink) {
    Quad q = m.face_nodes(h, f);
    DrawFace d;
    const Vec3& c = centroid[h.idx()];
    for (int i = 0; i < 4; ++i) d.p[i] = c + (m.position(q[i]) - c) * shrink + shift;
    Vec3 n = normalized(cross(d.p[2] - d.p[0], d.p[3] - d.p[1]));
    if (dot(n, v) >= 0) return;  // facing away
    d.sj = sj[h.idx()];
    d.depth = dot((d.p[0] + d.p[1] + d.p[2] + d.p[3]) * 0.25, v);
    d.shade = 0.35 + 0.65 * std::abs(dot(n, v));
    faces.push_back(d);
  };
  if (opt.explode > 0) {
    for (HexId h : id_range<HexId>(m.num_hexes())) {
      if (!keep[h.idx()]) continue;
      Vec3 shift = (centroid[h.idx()] - centre) * opt.explode;
      for (int f = 0; f < 6; ++f) add_face(h, f, shift, 0.85);
    }
  } else {
    detail::FaceUses uses;
    for (HexId h : id_range<HexId>(m.num_hexes()))
      if (keep[h.idx()])
        for (int f = 0; f < 6; ++f) uses[detail::face_key(m.face_nodes(h, f))].push_back({h, f});
    for (auto& [k, u] : uses)
      if (u.size() == 1) add_face(u[0].hex, u[0].face, {}, 1.0);
  }
  std::sort(faces.begin(), faces.end(), [](const DrawFace& a, const DrawFace& b) {
    if (a.depth != b.depth) return a.depth > b.depth;  // far first
    return a.sj < b.sj;
  });
  // Fit the projected faces into the picture (legend strip on the right).
  const double legend_w = opt.legend ? 90 : 0, margin = 20, top = opt.legend ? 36 : 0;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& d : faces)
    for (const Vec3& p : d.p) {
      double x = dot(p, right), y = dot(p, screen_up);
      xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    }
  const double aw = opt.width - legend_w - 2 * margin, ah = opt.height - top - 2 * margin;
  double scale = 1, ox = 0, oy = 0;
  if (!faces.empty()) {
    double sx = xmax > xmin ? aw / (xmax - xmin) : 1, sy = ymax > ymin ? ah / (ymax - ymin) : 1;
    scale = std::min(sx, sy);
    ox = margin + 0.5 * (aw - scale * (xmax - xmin)) - scale * xmin;
    oy = top + margin + 0.5 * (ah - scale * (ymax - ymin)) + scale * ymax;
  }
  auto to_screen = [&](const Vec3& p) { return std::pair{ox + scale * dot(p, right), oy - scale * dot(p, screen_up)}; };

  cairo_surface_t* surf = nullptr;
  if (fmt_kind == Fmt::Png) surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, opt.width, opt.height);
  else if (fmt_kind == Fmt::Svg) surf = cairo_svg_surface_create(path.c_str(), opt.width, opt.height);
  else surf = cairo_pdf_surface_create(path.c_str(), opt.width, opt.height);
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surf);
    throw ExportError(fmt::format("hardcopy \"{}\": cannot create the picture", path));
  }
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double lw = std::clamp(0.6 * std::sqrt(1000.0 / std::max<std::size_t>(faces.size(), 1)), 0.3, 1.5);
  for (const auto& d : faces) {
    for (int i = 0; i < 4; ++i) {
      auto [x, y] = to_screen(d.p[i]);
      if (i == 0) cairo_move_to(cr, x, y);
      else cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
    Rgb c = opt.colour_by_quality ? quality_colour(d.sj) : Rgb{0.75, 0.75, 0.78};
    if (opt.colour_by_quality && d.sj <= 0) c = {0.45, 0, 0};
    cairo_set_source_rgb(cr, c.r * d.shade, c.g * d.shade, c.b * d.shade);
    if (opt.edges) {
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (opt.legend) {
    const double bx = opt.width - legend_w + 20, by = top + margin, bh = opt.height - top - 2 * margin - 20;
    const int steps = 64;
    for (int i = 0; i < steps; ++i) {
      double t = 1.0 - (i + 0.5) / steps;
      Rgb c = opt.colour_by_quality ? quality_colour(t) : Rgb{0.75, 0.75, 0.78};
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      cairo_rectangle(cr, bx, by + bh * i / steps, 18, bh / steps + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    for (double t : {0.0, 0.5, 1.0}) {
      cairo_move_to(cr, bx + 24, by + bh * (1 - t) + 4);
      cairo_show_text(cr, fmt::format("{:.1f}", t).c_str());
    }
    cairo_move_to(cr, bx - 10, by + bh + 16);
    cairo_show_text(cr, "scaled Jac.");
    std::string title = opt.title;
    if (title.empty()) {
      double mn = sj.empty() ? 0 : *std::min_element(sj.begin(), sj.end());
      title = fmt::format("{} hexes, {} nodes, min scaled Jacobian {:.3f}{}{}", m.num_hexes(), m.num_nodes(), mn,
                          opt.cut ? ", cut away" : "", opt.explode > 0 ? ", exploded" : "");
    }
    cairo_set_font_size(cr, 15);
    cairo_move_to(cr, margin, 24);
    cairo_show_text(cr, title.c_str());
  }
  cairo_destroy(cr);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (fmt_kind == Fmt::Png) st = cairo_surface_write_to_png(surf, path.c_str());
  cairo_surface_finish(surf);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS)
    throw ExportError(fmt::format("hardcopy \"{}\": {}", path, cairo_status_to_string(st)));
}

}  // namespace hexloom::primal

#include "hexloom/primal/picture.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures/read_text.hpp"
#include "fixtures/structured.hpp"
#include "hexloom/quality/metrics.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
std::string tmp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }
struct Pixels {
  int w = 0, h = 0;
  std::size_t drawn = 0, reddish = 0, bluish = 0;
  std::vector<std::uint32_t> data;
};
Pixels read_png(const std::string& path) {
  Pixels p;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  p.w = cairo_image_surface_get_width(s);
  p.h = cairo_image_surface_get_height(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < p.h; ++y)
    for (int x = 0; x < p.w; ++x) {
      std::uint32_t px = *reinterpret_cast<const std::uint32_t*>(d + y * stride + 4 * x);
      p.data.push_back(px);
      int r = (px >> 16) & 255, g = (px >> 8) & 255, b = px & 255;
      if (r < 250 || g < 250 || b < 250) ++p.drawn;
      if (r > 150 && b < 80 && r > g + 20) ++p.reddish;  // red to orange
      if (b > 120 && r < 60) ++p.bluish;
    }
  cairo_surface_destroy(s);
  return p;
}
}  // namespace

TEST(Picture, PngOfMappedGridIsBlueShaded) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  PictureOptions o;
  o.width = 400;
  o.height = 300;
  o.legend = false;  // the colour bar itself is red at the bottom
  std::string path = tmp("hexloom_primal_grid.png");
  write_picture(m, path, o);
  Pixels p = read_png(path);
  EXPECT_EQ(p.w, 400);
  EXPECT_EQ(p.h, 300);
  EXPECT_GT(p.drawn, 400u * 300u / 10);
  EXPECT_GT(p.bluish, 1000u) << "perfect hexes are blue";
  EXPECT_EQ(p.reddish, 0u);
  std::filesystem::remove(path);
}

TEST(Picture, PoorHexShowsRedAndCutAwayDiffers) {
  HexMesh m = fixtures::structured_grid(3, 3, 3);
  // Push a corner node inward: the corner hex gets a low (positive) scaled Jacobian.
  m.set_position(NodeId(0), {0.1, 0.1, 0.1});
  quality::HexCoords c0;
  for (int i = 0; i < 8; ++i) c0[i] = m.position(m.hex(HexId(0))[i]);
  const double sj0 = quality::hex_scaled_jacobian(c0);
  ASSERT_GT(sj0, 0.0);
  ASSERT_LT(sj0, 0.25);
  PictureOptions o;
  o.width = 400;
  o.height = 300;
  o.azimuth_deg = 225;  // look at the (0,0,0) corner from below
  o.elevation_deg = -25;
  o.legend = false;
  std::string full = tmp("hexloom_primal_full.png"), cut = tmp("hexloom_primal_cut.png");
  write_picture(m, full, o);
  Pixels a = read_png(full);
  EXPECT_GT(a.reddish, 50u);
  o.cut = centre_cut(m, 0);
  write_picture(m, cut, o);
  Pixels b = read_png(cut);
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) diff += a.data[i] != b.data[i];
  EXPECT_GT(diff, 1000u);
  std::filesystem::remove(full);
  std::filesystem::remove(cut);
}

TEST(Picture, SvgPdfAndExplodedView) {
  HexMesh m = fixtures::structured_grid(2, 2, 2);
  PictureOptions o;
  o.explode = 0.3;
  std::string svg = tmp("hexloom_primal_exploded.svg"), pdf = tmp("hexloom_primal.pdf");
  write_picture(m, svg, o);
  const std::string text = test::read_text(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  // 8 hexes x 3 visible faces each are drawn as closed paths
  EXPECT_GE(static_cast<int>(std::count(text.begin(), text.end(), 'Z')), 24);
  write_picture(m, pdf);
  EXPECT_GT(std::filesystem::file_size(pdf), 500u);
  EXPECT_THROW(write_picture(m, tmp("x.bmp")), Error);
  std::filesystem::remove(svg);
  std::filesystem::remove(pdf);
}

TEST(Picture, ColourScaleRunsRedToBlue) {
  Rgb lo = quality_colour(0), mid = quality_colour(0.5), hi = quality_colour(1);
  EXPECT_EQ(lo.r, 1);
  EXPECT_EQ(lo.b, 0);
  EXPECT_EQ(mid.g, 1);
  EXPECT_EQ(hi.b, 1);
  EXPECT_EQ(hi.r, 0);
}

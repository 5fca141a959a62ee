#include "hexloom/primal/vtk_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/smooth.hpp"
#include "fixtures/read_text.hpp"
#include "fixtures/structured.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
using test::read_text;

/// What a reader sees in an exported file, parsed here without the writer's code.
struct ReadBack {
  std::vector<double> points, sj;
  std::vector<long> connectivity, offsets, types;
};

template <class T>
std::vector<T> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<T> v;
  T x;
  while (in >> x) v.push_back(x);
  return v;
}

/// The text between the '>' closing the DataArray tag that contains `attr` (e.g. Name="offsets") and
/// the next </DataArray>.
std::string data_array(const std::string& xml, const std::string& attr) {
  std::size_t a = xml.find(attr);
  if (a == std::string::npos) return {};
  std::size_t tag = xml.rfind("<DataArray", a), open = xml.find('>', a), close = xml.find("</DataArray>", open);
  if (tag == std::string::npos || open == std::string::npos || close == std::string::npos) return {};
  return xml.substr(open + 1, close - open - 1);
}

ReadBack read_vtu(const std::string& path) {
  std::string xml = read_text(path);
  ReadBack r;
  std::size_t pts = xml.find("<Points>");
  std::string after_points = pts == std::string::npos ? std::string{} : xml.substr(pts);
  r.points = numbers<double>(data_array(after_points, "NumberOfComponents=\"3\""));
  r.connectivity = numbers<long>(data_array(xml, "Name=\"connectivity\""));
  r.offsets = numbers<long>(data_array(xml, "Name=\"offsets\""));
  r.types = numbers<long>(data_array(xml, "Name=\"types\""));
  r.sj = numbers<double>(data_array(xml, "Name=\"scaled_jacobian\""));
  return r;
}

ReadBack read_legacy(const std::string& path) {
  std::istringstream in(read_text(path));
  ReadBack r;
  std::string w;
  while (in >> w) {
    if (w == "POINTS") {
      std::size_t n;
      in >> n >> w;
      r.points.resize(3 * n);
      for (double& x : r.points) in >> x;
    } else if (w == "CELLS") {
      std::size_t n, size;
      in >> n >> size;
      long off = 0;
      for (std::size_t c = 0; c < n; ++c) {
        long k;
        in >> k;
        for (long i = 0; i < k; ++i) {
          long v;
          in >> v;
          r.connectivity.push_back(v);
        }
        r.offsets.push_back(off += k);
      }
    } else if (w == "CELL_TYPES") {
      std::size_t n;
      in >> n;
      r.types.resize(n);
      for (long& t : r.types) in >> t;
    } else if (w == "scaled_jacobian") {
      in >> w >> w >> w >> w;  // double 1 LOOKUP_TABLE default
      r.sj.resize(r.types.size());
      for (double& x : r.sj) in >> x;
    }
  }
  return r;
}

/// The file describes `m` exactly: same points, HEX8 cells in the same node order, and a scaled Jacobian
/// array equal to the metric of the mesh rebuilt from the file.
void expect_describes(const ReadBack& r, const HexMesh& m) {
  ASSERT_EQ(r.points.size(), 3 * m.num_nodes());
  ASSERT_EQ(r.connectivity.size(), 8 * m.num_hexes());
  ASSERT_EQ(r.offsets.size(), m.num_hexes());
  ASSERT_EQ(r.types.size(), m.num_hexes());
  ASSERT_EQ(r.sj.size(), m.num_hexes());
  HexMesh back;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    Vec3 p{r.points[3 * i], r.points[3 * i + 1], r.points[3 * i + 2]};
    EXPECT_EQ(p, m.position(NodeId(i))) << "point " << i << " (printed with 17 digits: exact)";
    back.add_node(p);
  }
  for (std::size_t c = 0; c < m.num_hexes(); ++c) {
    EXPECT_EQ(r.types[c], 12) << "VTK_HEXAHEDRON";
    EXPECT_EQ(r.offsets[c], static_cast<long>(8 * (c + 1)));
    Hex h;
    for (int k = 0; k < 8; ++k) h[k] = NodeId(static_cast<std::uint32_t>(r.connectivity[8 * c + k]));
    EXPECT_EQ(h, m.hex(HexId(c))) << "cell " << c;
    back.add_hex(h);
  }
  EXPECT_TRUE(check_valid(back).empty());
  auto sj = hex_metric_values(back, quality::Metric::ScaledJacobian);
  for (std::size_t c = 0; c < sj.size(); ++c) EXPECT_NEAR(r.sj[c], sj[c], 1e-12) << "cell " << c;
  EXPECT_GT(count_inverted(back).min_sj, 0.0);
}

HexMesh sample() {
  HexMesh m = fixtures::structured_grid(3, 2, 2);
  fixtures::perturb_interior(m, 0.4 * 0.3, 9);
  return m;
}
}  // namespace

TEST(VtkExport, VtuDescribesTheMesh) {
  HexMesh m = sample();
  std::string path = (std::filesystem::temp_directory_path() / "hexloom_primal_test.vtu").string();
  write_vtk(m, path);
  std::string s = read_text(path);
  EXPECT_NE(s.find("NumberOfPoints=\"36\" NumberOfCells=\"12\""), std::string::npos);
  expect_describes(read_vtu(path), m);
  std::filesystem::remove(path);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(VtkExport, LegacyVtkDescribesTheMesh) {
  HexMesh m = sample();
  std::string path = (std::filesystem::temp_directory_path() / "hexloom_primal_test.vtk").string();
  write_vtk(m, path);
  EXPECT_EQ(read_text(path).rfind("# vtk DataFile Version 3.0", 0), 0u);
  expect_describes(read_legacy(path), m);
  std::filesystem::remove(path);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(VtkExport, BadPathAndExtensionThrow) {
  HexMesh m = fixtures::structured_grid(1, 1, 1);
  EXPECT_THROW(write_vtk(m, "/nonexistent-dir/x.vtu"), ExportError);
  EXPECT_THROW(write_vtk(m, "mesh.obj"), ExportError);
}

// VTK writers (file formats: "VTK File Formats", Kitware, VTK User's Guide; VTK_HEXAHEDRON = 12 with the
// Exodus/hexloom node order).
#include "hexloom/primal/vtk_export.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "hexloom/primal/quality_report.hpp"

namespace hexloom::primal {

namespace {
struct File {
  std::FILE* f = nullptr;
  std::string path;
  explicit File(const std::string& p) : f(std::fopen(p.c_str(), "w")), path(p) {
    if (!f) throw ExportError(fmt::format("export mesh \"{}\": cannot open the file for writing", p));
  }
  ~File() {
    if (f) std::fclose(f);
  }
  template <class... A>
  void print(fmt::format_string<A...> s, A&&... a) {
    fmt::print(f, s, std::forward<A>(a)...);
  }
  void close() {
    bool bad = std::ferror(f) != 0;
    bad = std::fclose(f) != 0 || bad;
    f = nullptr;
    if (bad) throw ExportError(fmt::format("export mesh \"{}\": write failed", path));
  }
};
bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
}  // namespace

void write_vtk(const HexMesh& m, const std::string& path, const VtkOptions& opt) {
  if (ends_with(path, ".vtu")) return write_vtu(m, path, opt);
  if (ends_with(path, ".vtk")) return write_vtk_legacy(m, path, opt);
  throw ExportError(fmt::format("export mesh \"{}\": unknown extension (use .vtu or .vtk)", path));
}

void write_vtu(const HexMesh& m, const std::string& path, const VtkOptions& opt) {
  File f(path);
  f.print("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  f.print("  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", m.num_nodes(), m.num_hexes());
  f.print("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Vec3& p : m.positions()) f.print("          {:.17g} {:.17g} {:.17g}\n", p.x, p.y, p.z);
  f.print("        </DataArray>\n      </Points>\n      <Cells>\n");
  f.print("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const Hex& h : m.hexes())
    f.print("          {} {} {} {} {} {} {} {}\n", h[0].v, h[1].v, h[2].v, h[3].v, h[4].v, h[5].v, h[6].v, h[7].v);
  f.print("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 1; i <= m.num_hexes(); ++i) f.print("          {}\n", 8 * i);
  f.print("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < m.num_hexes(); ++i) f.print("          12\n");
  f.print("        </DataArray>\n      </Cells>\n");
  if (opt.scaled_jacobian || opt.owners) {
    f.print("      <CellData{}>\n", opt.scaled_jacobian ? " Scalars=\"scaled_jacobian\"" : "");
    if (opt.scaled_jacobian) {
      f.print("        <DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">\n");
      for (double v : hex_metric_values(m, quality::Metric::ScaledJacobian)) f.print("          {:.17g}\n", v);
      f.print("        </DataArray>\n");
    }
    if (opt.owners) {
      f.print("        <DataArray type=\"Int32\" Name=\"volume_id\" format=\"ascii\">\n");
      for (HexId h : id_range<HexId>(m.num_hexes())) f.print("          {}\n", m.hex_owner(h).valid() ? m.hex_owner(h).id : 0);
      f.print("        </DataArray>\n");
    }
    f.print("      </CellData>\n");
  }
  if (opt.owners) {
    f.print("      <PointData>\n        <DataArray type=\"Int32\" Name=\"owner_dim\" format=\"ascii\">\n");
    for (NodeId n : id_range<NodeId>(m.num_nodes())) f.print("          {}\n", int(m.node_owner(n).dim));
    f.print("        </DataArray>\n        <DataArray type=\"Int32\" Name=\"owner_id\" format=\"ascii\">\n");
    for (NodeId n : id_range<NodeId>(m.num_nodes())) f.print("          {}\n", m.node_owner(n).id);
    f.print("        </DataArray>\n      </PointData>\n");
  }
  f.print("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  f.close();
}

void write_vtk_legacy(const HexMesh& m, const std::string& path, const VtkOptions& opt) {
  File f(path);
  f.print("# vtk DataFile Version 3.0\nhexloom hex mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  f.print("POINTS {} double\n", m.num_nodes());
  for (const Vec3& p : m.positions()) f.print("{:.17g} {:.17g} {:.17g}\n", p.x, p.y, p.z);
  f.print("CELLS {} {}\n", m.num_hexes(), 9 * m.num_hexes());
  for (const Hex& h : m.hexes())
    f.print("8 {} {} {} {} {} {} {} {}\n", h[0].v, h[1].v, h[2].v, h[3].v, h[4].v, h[5].v, h[6].v, h[7].v);
  f.print("CELL_TYPES {}\n", m.num_hexes());
  for (std::size_t i = 0; i < m.num_hexes(); ++i) f.print("12\n");
  if (opt.scaled_jacobian || opt.owners) {
    f.print("CELL_DATA {}\n", m.num_hexes());
    if (opt.scaled_jacobian) {
      f.print("SCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n");
      for (double v : hex_metric_values(m, quality::Metric::ScaledJacobian)) f.print("{:.17g}\n", v);
    }
    if (opt.owners) {
      f.print("SCALARS volume_id int 1\nLOOKUP_TABLE default\n");
      for (HexId h : id_range<HexId>(m.num_hexes())) f.print("{}\n", m.hex_owner(h).valid() ? m.hex_owner(h).id : 0);
    }
  }
  if (opt.owners) {
    f.print("POINT_DATA {}\nSCALARS owner_dim int 1\nLOOKUP_TABLE default\n", m.num_nodes());
    for (NodeId n : id_range<NodeId>(m.num_nodes())) f.print("{}\n", int(m.node_owner(n).dim));
    f.print("SCALARS owner_id int 1\nLOOKUP_TABLE default\n");
    for (NodeId n : id_range<NodeId>(m.num_nodes())) f.print("{}\n", m.node_owner(n).id);
  }
  f.close();
}

}  // namespace hexloom::primal

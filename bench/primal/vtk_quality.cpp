// Scaled Jacobian of the hexahedra (VTK cell type 12) of a legacy ASCII .vtk file, e.g. Gmsh's all-hex
// reference meshes (bench/primal/gmsh_reference.sh). Other cells (boundary quads, lines) are skipped.
// Prints "hexes H min_sj X mean_sj M". Run: build/primal2/bench/primal/primal_vtk_quality FILE.vtk
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "hexloom/quality/metrics.hpp"

using namespace hexloom;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.vtk\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  std::vector<Vec3> pts;
  std::vector<std::vector<long>> cells;
  std::vector<int> types;
  std::string w;
  while (in >> w) {
    if (w == "POINTS") {
      std::size_t n;
      in >> n >> w;
      pts.resize(n);
      for (Vec3& p : pts) in >> p.x >> p.y >> p.z;
    } else if (w == "CELLS") {
      std::size_t n, size;
      in >> n >> size;
      cells.resize(n);
      for (auto& c : cells) {
        std::size_t k;
        in >> k;
        c.resize(k);
        for (long& v : c) in >> v;
      }
    } else if (w == "CELL_TYPES") {
      std::size_t n;
      in >> n;
      types.resize(n);
      for (int& t : types) in >> t;
    }
  }
  if (!in.eof() || types.size() != cells.size()) {
    std::fprintf(stderr, "%s: not a legacy ASCII unstructured grid\n", argv[1]);
    return 1;
  }
  std::size_t hexes = 0;
  double mn = 1e300, sum = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (types[c] != 12 || cells[c].size() != 8) continue;
    quality::HexCoords x;
    for (int k = 0; k < 8; ++k) {
      const long v = cells[c][k];
      if (v < 0 || static_cast<std::size_t>(v) >= pts.size()) {
        std::fprintf(stderr, "%s: cell %zu refers to point %ld\n", argv[1], c, v);
        return 1;
      }
      x[k] = pts[v];
    }
    const double sj = quality::hex_scaled_jacobian(x);
    mn = std::min(mn, sj);
    sum += sj;
    ++hexes;
  }
  if (hexes == 0) mn = 0;
  std::printf("hexes %zu min_sj %.6g mean_sj %.6g\n", hexes, mn, hexes ? sum / hexes : 0.0);
  return 0;
}

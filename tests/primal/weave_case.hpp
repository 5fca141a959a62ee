#pragma once
// Reader of the weave dumps written by bench/primal/weave_dump.cpp (primal_weave_dump): surface nodes 0..k-1
// at their final positions, interior nodes wherever the weave left them, HEX8 connectivity. Frozen dumps in
// tests/primal/data let the primal tests run on real weave output without depending on the weave's code.
#include <fstream>
#include <stdexcept>
#include <string>

#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::weave_case {

struct Case {
  HexMesh mesh;
  std::size_t k = 0;  ///< surface nodes are 0..k-1
};

inline Case read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Case c;
  std::size_t n = 0, h = 0;
  in >> c.k >> n >> h;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p;
    int dim = -1, id = 0;
    in >> p.x >> p.y >> p.z >> dim >> id;
    c.mesh.add_node(p, GeomRef{static_cast<std::int8_t>(dim), id});
  }
  for (std::size_t i = 0; i < h; ++i) {
    Hex x;
    for (int j = 0; j < 8; ++j) {
      std::uint32_t v = 0;
      in >> v;
      x[j] = NodeId(v);
    }
    c.mesh.add_hex(x, GeomRef::volume(1));
  }
  if (!in) throw std::runtime_error("truncated weave dump " + path);
  return c;
}

}  // namespace hexloom::weave_case

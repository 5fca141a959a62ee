// Dump the whisker weave's raw result (connectivity + surface node positions, before any primal step) of
// a journal's volume, so the primal pipeline can be studied and tested on it without re-running the weave.
// Usage: primal_weave_dump JOURNAL VOLUME OUT.txt
// The journal's `mesh volume` / `export` lines are skipped; the volume's surfaces are meshed as
// `mesh volume` would, then woven with the default options. Output format (text):
//   k n h            (k surface nodes first, n nodes, h hexes)
//   n lines: x y z owner_dim owner_id
//   h lines: 8 node ids (HEX8 order)
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "journal_surface.hpp"
#include "hexloom/weave/weave.hpp"

using namespace hexloom;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: primal_weave_dump JOURNAL VOLUME OUT.txt\n";
    return 2;
  }
  const int v = std::stoi(argv[2]);
  QuadMesh qm = bench::journal_volume_surface(argv[1], v);
  weave::WeaveResult wr = weave::weave(qm, weave::WeaveOptions{});
  if (!wr.complete) {
    std::cerr << "weave stalled\n";
    return 1;
  }
  const HexMesh& m = wr.hexes;
  std::ofstream out(argv[3]);
  out.precision(17);
  out << qm.num_nodes() << ' ' << m.num_nodes() << ' ' << m.num_hexes() << '\n';
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    GeomRef g = m.node_owner(n);
    out << p.x << ' ' << p.y << ' ' << p.z << ' ' << int(g.dim) << ' ' << g.id << '\n';
  }
  for (const Hex& h : m.hexes()) {
    for (int i = 0; i < 8; ++i) out << h[i].v << (i < 7 ? ' ' : '\n');
  }
  std::cout << "wrote " << m.num_hexes() << " hexes, " << m.num_nodes() << " nodes (" << qm.num_nodes()
            << " on the surface) to " << argv[3] << '\n';
  return 0;
}

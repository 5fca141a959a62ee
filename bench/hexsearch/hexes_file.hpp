#pragma once
// The meshes of bench/hexsearch/data/*.hexes, read by the bench tools: comment lines ('#') and empty lines, then the
// hex count, then eight node ids per hex (Exodus HEX8 order).
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::bench {

/// Appends the file's hexes to `hexes`; false when it cannot be read or holds no hex.
inline bool read_hexes(const std::string& path, std::vector<hexsearch::SHex>& hexes) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    n = std::stoul(line);
    break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    hexsearch::SHex h{};
    for (auto& v : h) in >> v;
    hexes.push_back(h);
  }
  return !in.fail() && n > 0;
}

}  // namespace hexloom::bench

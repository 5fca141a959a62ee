#pragma once
/// @file exodus.hpp
/// Exodus II files through the SEACAS library (libexoIIv2c): a plain in-memory model, a writer that
/// never leaves a half-written file, and a reader for round-trip tests.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::io {

struct ExodusBlock {
  int id = 0;
  std::string name;
  std::string elem_type;          ///< "HEX8" or "QUAD4" (or "SHELL4")
  int nodes_per_elem = 8;
  std::vector<std::int64_t> conn; ///< 1-based node indices, nodes_per_elem per element
  [[nodiscard]] std::size_t num_elems() const { return nodes_per_elem ? conn.size() / nodes_per_elem : 0; }
};

struct ExodusNodeSet {
  int id = 0;
  std::string name;
  std::vector<std::int64_t> nodes;  ///< 1-based
};

struct ExodusSideSet {
  int id = 0;
  std::string name;
  std::vector<std::int64_t> elems;  ///< 1-based element numbers in file order (across blocks)
  std::vector<std::int64_t> sides;  ///< Exodus side numbers 1..6 (HEX8) / 1..4 (QUAD4 edges)
};

struct ExodusModel {
  std::string title = "hexloom";
  int dimension = 3;
  std::vector<Vec3> coords;
  std::vector<ExodusBlock> blocks;
  std::vector<ExodusNodeSet> node_sets;
  std::vector<ExodusSideSet> side_sets;
  std::vector<std::int64_t> node_map, elem_map;  ///< global ids (empty = 1..n)
  std::vector<std::array<std::string, 4>> qa;    ///< code, version, date, time
  std::vector<std::string> info;
  [[nodiscard]] std::size_t num_elems() const;
};

/// Write `m` to `path`. Refuses an existing file unless `overwrite`; writes `path.tmp.<pid>` and
/// renames it, so a failure never leaves a partial file. Throws ExodusError naming the file.
void write_exodus(const ExodusModel& m, const std::string& path, bool overwrite);

/// Read an Exodus II file (coordinates, blocks, sets, names, maps, QA, info). Throws ExodusError.
ExodusModel read_exodus(const std::string& path);

}  // namespace hexloom::io

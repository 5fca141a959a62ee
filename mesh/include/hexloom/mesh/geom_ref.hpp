#pragma once
/// @file geom_ref.hpp
/// Ownership of a mesh entity by a geometry entity, as plain (dimension, id): mesh/ does not depend on geom/.
#include <compare>
#include <cstdint>
#include <ostream>

namespace hexloom {

struct GeomRef {
  std::int8_t dim = -1;  ///< 0 vertex, 1 curve, 2 surface, 3 volume; -1 none
  int id = 0;
  [[nodiscard]] bool valid() const { return dim >= 0; }
  friend auto operator<=>(const GeomRef&, const GeomRef&) = default;
  static GeomRef vertex(int i) { return {0, i}; }
  static GeomRef curve(int i) { return {1, i}; }
  static GeomRef surface(int i) { return {2, i}; }
  static GeomRef volume(int i) { return {3, i}; }
  friend std::ostream& operator<<(std::ostream& os, const GeomRef& g) {
    static const char* names[] = {"vertex", "curve", "surface", "volume"};
    if (!g.valid()) return os << "(none)";
    return os << names[g.dim] << " " << g.id;
  }
};

}  // namespace hexloom

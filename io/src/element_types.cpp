#include "hexloom/io/element_types.hpp"

#include <array>
#include <cctype>

namespace hexloom::io {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

const std::array<ElementType, 21>& table() {
  using F = ElementFamily;
  static const std::array<ElementType, 21> t{{
      {"HEX8", F::Hex, 3, 8, false, false, false},
      {"HEX20", F::Hex, 3, 20, true, false, false},
      {"HEX27", F::Hex, 3, 27, true, true, true},
      {"QUAD4", F::Quad, 2, 4, false, false, false},
      {"QUAD8", F::Quad, 2, 8, true, false, false},
      {"QUAD9", F::Quad, 2, 9, true, true, false},
      {"SHELL4", F::Shell, 2, 4, false, false, false},
      {"SHELL8", F::Shell, 2, 8, true, false, false},
      {"SHELL9", F::Shell, 2, 9, true, true, false},
      {"BAR2", F::Bar, 1, 2, false, false, false},
      {"BAR3", F::Bar, 1, 3, true, false, false},
      {"BEAM2", F::Bar, 1, 2, false, false, false},
      {"BEAM3", F::Bar, 1, 3, true, false, false},
      {"TRUSS2", F::Bar, 1, 2, false, false, false},
      {"TETRA4", F::Tet, 3, 4, false, false, false},
      {"TETRA10", F::Tet, 3, 10, true, false, false},
      {"TRI3", F::Tri, 2, 3, false, false, false},
      {"TRI6", F::Tri, 2, 6, true, false, false},
      {"TRISHELL3", F::TriShell, 2, 3, false, false, false},
      {"TRISHELL6", F::TriShell, 2, 6, true, false, false},
      {"SPHERE", F::Sphere, 0, 1, false, false, false},
  }};
  return t;
}

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

std::optional<ElementType> element_type(const std::string& name) {
  std::string n = upper(name);
  if (n == "HEX") n = "HEX8";
  else if (n == "QUAD") n = "QUAD4";
  else if (n == "SHELL") n = "SHELL4";
  else if (n == "BAR" || n == "BEAM" || n == "TRUSS") n += "2";
  else if (n == "TETRA" || n == "TET" || n == "TET4") n = "TETRA4";
  else if (n == "TET10") n = "TETRA10";
  else if (n == "TRI") n = "TRI3";
  else if (n == "TRISHELL") n = "TRISHELL3";
  else if (n == "TRUSS3") {
    ElementType t = table()[10];
    t.name = "TRUSS3";
    return t;
  }
  for (const ElementType& t : table())
    if (t.name == n) return t;
  return std::nullopt;
}

ElementType default_element_type(int dim) {
  return *element_type(dim == 3 ? "HEX8" : dim == 2 ? "QUAD4" : dim == 1 ? "BAR2" : "SPHERE");
}

ElementType default_simplex_type(int dim) { return *element_type(dim == 3 ? "TETRA4" : "TRI3"); }

bool is_simplex(const ElementType& t) {
  return t.family == ElementFamily::Tet || t.family == ElementFamily::Tri || t.family == ElementFamily::TriShell;
}

std::string element_type_names(int dim) {
  std::string s;
  for (const ElementType& t : table())
    if (t.dim == dim) s += (s.empty() ? "" : ", ") + t.name;
  if (dim == 1) s += ", TRUSS3";
  return s;
}

std::string element_type_names(int dim, bool simplex) {
  if (dim < 2) return element_type_names(dim);
  std::string s;
  for (const ElementType& t : table())
    if (t.dim == dim && is_simplex(t) == simplex) s += (s.empty() ? "" : ", ") + t.name;
  return s;
}

int side_node_count(const std::string& elem_type, int nodes_per_elem, int side) {
  const std::string t = upper(elem_type);
  const int n = nodes_per_elem;
  if (starts(t, "HEX")) return n >= 27 ? 9 : n >= 20 ? 8 : 4;
  if (starts(t, "SHELL")) {
    if (side <= 2) return n >= 9 ? 9 : n >= 8 ? 8 : 4;
    return n >= 8 ? 3 : 2;
  }
  if (starts(t, "QUAD")) return n >= 8 ? 3 : 2;
  if (starts(t, "TET")) return n >= 10 ? 6 : 3;
  if (starts(t, "TRISHELL")) {
    if (side <= 2) return n >= 6 ? 6 : 3;
    return n >= 6 ? 3 : 2;
  }
  if (starts(t, "TRI")) return n >= 6 ? 3 : 2;
  if (starts(t, "WEDGE") && n == 6) return side <= 3 ? 4 : 3;
  if (starts(t, "PYRAMID") && n == 5) return side <= 4 ? 3 : 4;
  if (starts(t, "BAR") || starts(t, "BEAM") || starts(t, "TRUSS")) return 1;
  return 0;  // SPHERE: a point has no sides
}

}  // namespace hexloom::io

#include "hexloom/surfmesh/specs.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <string>

namespace hexloom::surfmesh {

std::string_view to_string(Scheme s) {
  switch (s) {
    case Scheme::Auto: return "auto";
    case Scheme::Map: return "map";
    case Scheme::Submap: return "submap";
    case Scheme::Pave: return "pave";
    case Scheme::Circle: return "circle";
    case Scheme::Hole: return "hole";
  }
  return "?";
}

std::optional<Scheme> parse_scheme(std::string_view word) {
  std::string w(word);
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
  for (Scheme s : {Scheme::Auto, Scheme::Map, Scheme::Submap, Scheme::Pave, Scheme::Circle, Scheme::Hole})
    if (w == to_string(s)) return s;
  if (w == "mapping") return Scheme::Map;
  return std::nullopt;
}

std::string_view to_string(VertexType t) {
  switch (t) {
    case VertexType::End: return "end";
    case VertexType::Side: return "side";
    case VertexType::Corner: return "corner";
    case VertexType::Reversal: return "reversal";
  }
  return "?";
}

std::string to_string(const SurfaceMeshReport& r) {
  return fmt::format("surface {}: {}{}, {} quads, min scaled jacobian {:.3f}, mean {:.3f}, {} irregular nodes, {:.3f} s",
                     r.surface, to_string(r.scheme_used), r.method.empty() ? "" : " (" + r.method + ")", r.quads, r.min_scaled_jacobian, r.mean_scaled_jacobian,
                     r.irregular_nodes, r.seconds);
}

}  // namespace hexloom::surfmesh

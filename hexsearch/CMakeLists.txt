# Hex meshes of small closed quad surfaces by search (guaranteed-fill issue, item 1): moves that glue one hex
# onto k faces of the surface, canonical codes of surfaces, best-first search; combinatorial, with an optional rule
# from geometry (node positions kept with positive corners, docs/hexsearch.md).
hexloom_add_layer(hexsearch
  SOURCES src/surface.cpp src/search.cpp src/template.cpp src/links.cpp src/geometry.cpp
  DEPENDS hexloom::core)

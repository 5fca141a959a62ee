# The meshing strategy of `mesh volume`: schemes, weave, stall retries, sweep, map (docs/architecture.md).
hexloom_add_layer(volmesh
  SOURCES src/mesh_volumes.cpp src/model_hexes.cpp src/fill_volume.cpp src/weave_record.cpp src/named_schemes.cpp
          src/scheme_tetprimitive.cpp src/scheme_sphere.cpp src/scheme_torus.cpp src/scheme_submap.cpp src/scheme_tetmesh.cpp src/refine.cpp
  DEPENDS hexloom::fill hexloom::surfmesh hexloom::sweep hexloom::weave hexloom::primal hexloom::mesh hexloom::geom)

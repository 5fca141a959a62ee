hexloom_add_layer(surfmesh
  SOURCES src/specs.cpp src/curve_mesher.cpp src/surface_domain.cpp src/boundary.cpp src/map_mesher.cpp
          src/submap_mesher.cpp src/cubed_sphere.cpp src/delaunay.cpp src/paver.cpp src/interval_matching.cpp src/surface_quality.cpp
          src/surface_mesher.cpp
  DEPENDS hexloom::geom hexloom::mesh hexloom::quality
  PRIVATE_DEPENDS GLPK::glpk Eigen3::Eigen)

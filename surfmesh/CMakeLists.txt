hexloom_add_layer(surfmesh
  SOURCES src/specs.cpp src/curve_mesher.cpp src/surface_domain.cpp src/boundary.cpp src/map_mesher.cpp src/circle_mesher.cpp src/hole_mesher.cpp
          src/submap_mesher.cpp src/cubed_sphere.cpp src/sphere_pave.cpp src/delaunay.cpp src/paver.cpp
          src/pave_front.cpp src/pave_front_mesh.cpp src/pave_front_classify.cpp src/pave_front_row.cpp
          src/pave_front_seam.cpp src/pave_front_join.cpp src/pave_front_close.cpp src/pave_front_cleanup.cpp
          src/pave_front_smooth.cpp src/quad_collapse.cpp src/interval_matching.cpp src/surface_quality.cpp
          src/surface_mesher.cpp src/surface_crossings.cpp src/composite_auto.cpp src/composite_domain.cpp
  DEPENDS hexloom::geom hexloom::mesh hexloom::quality
  PRIVATE_DEPENDS GLPK::glpk Eigen3::Eigen)

# Primal construction: quality reporting, untangling/smoothing, placement, pillowing, knives, mesh views.
set(HEXLOOM_PRIMAL_SOURCES
  src/adjacency.cpp
  src/quality_report.cpp
  src/smooth.cpp
  src/untangle_global.cpp
  src/laplacian.cpp
  src/worst.cpp
  src/projector.cpp
  src/placement.cpp
  src/laplace_solve.cpp
  src/pillow.cpp
  src/link_repair.cpp
  src/knife.cpp
  src/vtk_export.cpp
  src/picture.cpp
  src/validity.cpp
  src/map_volume.cpp  # the lead's volume mapper
)
hexloom_add_layer(primal SOURCES ${HEXLOOM_PRIMAL_SOURCES}
  DEPENDS hexloom::mesh hexloom::quality hexloom::geom
  PRIVATE_DEPENDS Eigen3::Eigen PkgConfig::CAIRO)

set(_sources brick_test.cpp interval_test.cpp)
# geometry_test.cpp needs the curved primitives and booleans of geom::Model
get_target_property(_geom_inc hexloom_geom INCLUDE_DIRECTORIES)
list(GET _geom_inc 0 _geom_inc0)
file(READ "${_geom_inc0}/hexloom/geom/model.hpp" _model_hpp)
string(FIND "${_model_hpp}" "int cylinder(" _has_cylinder)
set(_pave_sources pave_test.cpp)
if(NOT _has_cylinder EQUAL -1)
  list(APPEND _sources geometry_test.cpp circle_test.cpp hole_test.cpp cad_faces_test.cpp)
  list(APPEND _pave_sources pave_front_test.cpp)
  set(_parity_sources parity_test.cpp)
endif()
hexloom_add_test(surfmesh_tests
  SOURCES ${_sources}
  DEPENDS hexloom::surfmesh
  LABELS surfmesh)
# the paver tests exercise the internal paver (detail/) directly on synthetic domains
hexloom_add_test(surfmesh_pave_tests
  SOURCES ${_pave_sources}
  DEPENDS hexloom::surfmesh
  LABELS surfmesh)
target_include_directories(surfmesh_pave_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../surfmesh/src ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(surfmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../surfmesh/src ${PROJECT_SOURCE_DIR}/tests)
# a volume's odd surface mesh made even by one diagonal collapse (detail/quad_collapse.hpp)
if(_parity_sources)
  hexloom_add_test(surfmesh_parity_tests
    SOURCES ${_parity_sources}
    DEPENDS hexloom::surfmesh
    LABELS surfmesh)
  target_include_directories(surfmesh_parity_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../surfmesh/src ${PROJECT_SOURCE_DIR}/tests)
endif()

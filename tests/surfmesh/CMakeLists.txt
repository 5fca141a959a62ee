hexloom_add_test(surfmesh_tests
  SOURCES brick_test.cpp interval_test.cpp pave_test.cpp
  DEPENDS hexloom::surfmesh
  LABELS surfmesh)
# pave_test.cpp exercises the internal paver directly on synthetic domains
target_include_directories(surfmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../surfmesh/src)

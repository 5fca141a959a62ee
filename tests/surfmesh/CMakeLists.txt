hexloom_add_test(surfmesh_tests
  SOURCES brick_test.cpp interval_test.cpp
  DEPENDS hexloom::surfmesh
  LABELS surfmesh)

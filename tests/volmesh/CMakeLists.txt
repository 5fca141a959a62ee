hexloom_add_test(volmesh_tests
  SOURCES mesh_volumes_test.cpp named_schemes_test.cpp mesh_edit_test.cpp threads_test.cpp budgets_test.cpp
  DEPENDS hexloom::volmesh
  LABELS volmesh)

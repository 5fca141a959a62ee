hexloom_add_test(mesh_tests SOURCES mesh_test.cpp DEPENDS hexloom::mesh LABELS mesh)
target_include_directories(mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

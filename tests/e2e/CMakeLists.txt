# End-to-end: journals run through the hexloom CLI, Exodus files checked by our reader and by the
# independent checkers in ../shared/tools (python3-netcdf4, python3-vtk9) when they are there.
hexloom_add_test(e2e_tests SOURCES e2e_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(e2e_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(e2e_tests hexloom)
target_include_directories(e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/cli_run.hpp, exodus_checks.hpp, outside_checkers.hpp
# the quarter torus with circle caps, woven (examples/shapes/quarter_torus_circle.jou)
hexloom_add_test(circle_weave_tests SOURCES circle_weave_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(circle_weave_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(circle_weave_tests hexloom)
target_include_directories(circle_weave_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/cli_run.hpp, exodus_checks.hpp, outside_checkers.hpp
# shapes the weave does not close, meshed by the guaranteed fill (docs/fill.md)
hexloom_add_test(fill_cli_tests SOURCES fill_cli_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(fill_cli_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(fill_cli_tests hexloom)
target_include_directories(fill_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# issue 14's user-style journals of the FE model (tests/journal/fe/*.jou): curves, higher-order elements, 2-D
hexloom_add_test(fe_journal_tests SOURCES fe_journals_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(fe_journal_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(fe_journal_tests hexloom)
target_include_directories(fe_journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# the user-style journals of tests/journal/ that name CUBIT's schemes (tetprimitive, sphere, tetmesh)
hexloom_add_test(named_schemes_cli_tests SOURCES named_schemes_cli_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(named_schemes_cli_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>"
                           HEXLOOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(named_schemes_cli_tests hexloom)
target_include_directories(named_schemes_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# shapes scheme auto meshes its own way: ellipsoids (cubed on their box), hollow spheres, tori, tet-like and rectilinear volumes
hexloom_add_test(auto_shapes_cli_tests SOURCES auto_shapes_cli_test.cpp DEPENDS hexloom::io hexloom::quality LABELS e2e)
target_compile_definitions(auto_shapes_cli_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(auto_shapes_cli_tests hexloom)
target_include_directories(auto_shapes_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

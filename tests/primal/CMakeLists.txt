hexloom_add_test(primal_tests
  SOURCES quality_report_test.cpp smooth_test.cpp link_repair_test.cpp placement_test.cpp pillow_test.cpp knife_test.cpp vtk_export_test.cpp picture_test.cpp projector_test.cpp pipeline_test.cpp validity_test.cpp map_volume_test.cpp
  DEPENDS hexloom::primal
  LABELS primal)
# White-box tests of the corner energies use the layer's internal header.
target_include_directories(primal_tests PRIVATE ${PROJECT_SOURCE_DIR}/primal/src)
# The picture test reads the PNG back with cairo.
target_link_libraries(primal_tests PRIVATE PkgConfig::CAIRO)
# Shared fixtures (tests/fixtures/structured.hpp).
target_include_directories(primal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The weave -> primal pipeline through the CLI (runs the hexloom executable), checked in the project
# (fixtures/exodus_checks.hpp) and by ../shared/tools when they are there.
hexloom_add_test(primal_cli_tests SOURCES weave_cli_test.cpp DEPENDS hexloom::io hexloom::quality LABELS primal)
target_compile_definitions(primal_cli_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(primal_cli_tests hexloom)
target_include_directories(primal_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/
# A woven cube with valence-3/5 surface nodes through placement and pillowing, exported and checked.
hexloom_add_test(primal_weave_tests SOURCES woven_patch_cube_test.cpp woven_knives_test.cpp
  DEPENDS hexloom::primal hexloom::weave hexloom::io LABELS primal)
target_include_directories(primal_weave_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/

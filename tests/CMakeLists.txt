# One GoogleTest executable per layer, in tests/<layer>/ (each folder has its own CMakeLists.txt).
foreach(layer core hexsearch mesh quality geom surfmesh weave primal sweep fill volmesh io journal e2e)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# Architecture: downward-only layer dependencies, OCCT and Exodus confined to their layers.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh)
set_tests_properties(layering PROPERTIES LABELS "unit;architecture")

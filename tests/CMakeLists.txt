# One GoogleTest executable per layer, in tests/<layer>/ (each folder has its own CMakeLists.txt).
foreach(layer core mesh quality geom surfmesh weave primal io journal e2e)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

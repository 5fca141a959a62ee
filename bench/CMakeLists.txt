# Benchmarks (Google Benchmark or CLI timing harnesses), one folder per layer. Not part of ctest.
foreach(layer hexsearch surfmesh weave primal fill io e2e)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

add_executable(weave_bench weave_bench.cpp)
target_link_libraries(weave_bench PRIVATE hexloom::weave benchmark::benchmark)
hexloom_warnings(weave_bench)

# Weave statistics of a journal's volume under chosen options (knives, geometric sheet merges, closure).
add_executable(weave_probe weave_probe.cpp)
target_link_libraries(weave_probe PRIVATE hexloom::journal hexloom::weave hexloom::surfmesh)
hexloom_warnings(weave_probe)
target_include_directories(weave_probe PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The weave's cavity search on the small cells of the boundary-preserving fill (docs/fill.md).
add_executable(apex_cell_search apex_cell_search.cpp)
target_link_libraries(apex_cell_search PRIVATE hexloom::weave hexloom::hexsearch)
hexloom_warnings(apex_cell_search)


# The weave's cost per hex on paved spheres and cylinders against woven bricks (issue 16, docs/profile.md).
add_executable(unstructured_weave unstructured_weave.cpp)
target_link_libraries(unstructured_weave PRIVATE hexloom::journal hexloom::weave hexloom::surfmesh)
hexloom_warnings(unstructured_weave)
target_include_directories(unstructured_weave PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The small-surface hex search on random quad spheres and on the known cells (guaranteed-fill issue, item 1).
add_executable(small_spheres small_spheres.cpp)
target_link_libraries(small_spheres PRIVATE hexloom::hexsearch)
hexloom_warnings(small_spheres)

# The weak-rule apex cell mesh, its embedding and its 2x2x2 refinement (docs/hexsearch.md).
add_executable(apex_template apex_template.cpp)
target_link_libraries(apex_template PRIVATE hexloom::hexsearch hexloom::primal)
hexloom_warnings(apex_template)

# The slab cell S (18 quads) of the boundary-preserving fill: checks and searches (docs/hexsearch.md).
add_executable(slab_template slab_template.cpp)
target_link_libraries(slab_template PRIVATE hexloom::hexsearch hexloom::primal)
hexloom_warnings(slab_template)

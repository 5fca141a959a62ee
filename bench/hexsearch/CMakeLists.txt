# The small-surface hex search on random quad spheres and on the known cells (guaranteed-fill issue, item 1).
add_executable(small_spheres small_spheres.cpp)
target_link_libraries(small_spheres PRIVATE hexloom::hexsearch)
hexloom_warnings(small_spheres)

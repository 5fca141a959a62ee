add_executable(surfmesh_bench pave_bench.cpp)
target_link_libraries(surfmesh_bench PRIVATE hexloom::surfmesh benchmark::benchmark)
hexloom_warnings(surfmesh_bench)

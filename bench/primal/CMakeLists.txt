add_executable(primal_bench smooth_bench.cpp)
target_link_libraries(primal_bench PRIVATE hexloom::primal benchmark::benchmark)
hexloom_warnings(primal_bench)

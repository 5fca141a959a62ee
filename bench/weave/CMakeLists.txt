add_executable(weave_bench weave_bench.cpp)
target_link_libraries(weave_bench PRIVATE hexloom::weave benchmark::benchmark)
hexloom_warnings(weave_bench)

add_executable(primal_bench smooth_bench.cpp)
target_link_libraries(primal_bench PRIVATE hexloom::primal benchmark::benchmark)
target_include_directories(primal_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
hexloom_warnings(primal_bench)

add_executable(primal_curved curved_pipeline.cpp)
target_link_libraries(primal_curved PRIVATE hexloom::primal)
hexloom_warnings(primal_curved)
target_include_directories(primal_curved PRIVATE ${PROJECT_SOURCE_DIR}/tests/primal ${PROJECT_SOURCE_DIR}/tests)

add_executable(primal_vtk_quality vtk_quality.cpp)
target_link_libraries(primal_vtk_quality PRIVATE hexloom::quality)
hexloom_warnings(primal_vtk_quality)

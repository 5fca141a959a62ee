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

# Raw weave output of a journal's volume, for studying/testing the primal pipeline on it.
add_executable(primal_weave_dump weave_dump.cpp)
target_link_libraries(primal_weave_dump PRIVATE hexloom::journal hexloom::weave hexloom::surfmesh)
hexloom_warnings(primal_weave_dump)
target_include_directories(primal_weave_dump PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The primal pipeline of `mesh volume` on a weave dump, with a diagnosis of the hexes that stay inverted.
add_executable(primal_weave_pipeline weave_pipeline.cpp)
target_link_libraries(primal_weave_pipeline PRIVATE hexloom::primal fmt::fmt)
target_include_directories(primal_weave_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/primal)
hexloom_warnings(primal_weave_pipeline)

# The untangler alone on a weave dump (placement without smoothing, then primal::untangle), timed.
add_executable(primal_untangle_bench untangle_bench.cpp)
target_link_libraries(primal_untangle_bench PRIVATE hexloom::primal)
target_include_directories(primal_untangle_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/primal)
hexloom_warnings(primal_untangle_bench)

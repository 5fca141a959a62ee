# The fill of a journal's volume surface under chosen options, and the 10,000-case random-sphere property run.
add_executable(fill_probe fill_probe.cpp)
target_link_libraries(fill_probe PRIVATE hexloom::journal hexloom::fill hexloom::surfmesh)
hexloom_warnings(fill_probe)
target_include_directories(fill_probe PRIVATE ${PROJECT_SOURCE_DIR}/bench)

add_executable(fill_property fill_property.cpp)
target_link_libraries(fill_property PRIVATE hexloom::fill)
hexloom_warnings(fill_property)

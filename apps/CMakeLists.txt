add_executable(hexloom main.cpp large_pages.cpp)
target_link_libraries(hexloom PRIVATE hexloom::journal)
hexloom_warnings(hexloom)

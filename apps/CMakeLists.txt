add_executable(hexloom main.cpp)
target_link_libraries(hexloom PRIVATE hexloom::journal)
hexloom_warnings(hexloom)

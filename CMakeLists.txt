cmake_minimum_required(VERSION 3.20)
project(hexloom VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(HEXLOOM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEXLOOM_BUILD_BENCH "Build benchmarks in bench/" ON)
option(HEXLOOM_WERROR "Treat warnings as errors" OFF)
option(HEXLOOM_SANITIZE "Build with ASan+UBSan" OFF)

include(cmake/hexloom.cmake)
include(cmake/dependencies.cmake)

# Layers, bottom-up. Each depends only on the layers listed before it (see <layer>/DEPENDENCIES).
foreach(layer core hexsearch mesh quality geom surfmesh weave primal sweep fill volmesh io journal apps)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

if(HEXLOOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXLOOM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Third-party dependencies, all Debian packages (scripts/setup.sh installs them).

# OpenCASCADE 7.6: no version in find_package (exact-version config), no COMPONENTS.
find_package(OpenCASCADE REQUIRED)
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "hexloom needs OCCT >= 7.6, found ${OpenCASCADE_VERSION}")
endif()
if(NOT EXISTS "${OpenCASCADE_LIBRARY_DIR}/libtbb.so")
  foreach(_t IN LISTS OpenCASCADE_LIBRARIES)
    if(TARGET ${_t})
      get_target_property(_l ${_t} INTERFACE_LINK_LIBRARIES)
      if(_l)
        list(FILTER _l EXCLUDE REGEX "libtbb")
        set_property(TARGET ${_t} PROPERTY INTERFACE_LINK_LIBRARIES "${_l}")
      endif()
    endif()
  endforeach()
endif()
add_library(hexloom_occt INTERFACE)
target_include_directories(hexloom_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
set(_occt_tk TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo TKPrim TKBO TKBool
    TKShHealing TKMesh TKXSBase TKOffset TKFillet)
if(TARGET TKDESTEP)
  list(APPEND _occt_tk TKDESTEP TKDEIGES)
else()
  list(APPEND _occt_tk TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES)
endif()
target_link_libraries(hexloom_occt INTERFACE ${_occt_tk})

# SEACAS Exodus II (no CMake config or pkg-config in Debian).
find_path(EXODUS_INCLUDE_DIR exodusII.h)
find_library(EXODUS_LIBRARY NAMES exoIIv2c exodus)
if(NOT EXODUS_INCLUDE_DIR OR NOT EXODUS_LIBRARY)
  message(FATAL_ERROR "Exodus II not found: run scripts/setup.sh (libexodusii-dev)")
endif()
add_library(Exodus::exodus UNKNOWN IMPORTED)
set_target_properties(Exodus::exodus PROPERTIES IMPORTED_LOCATION "${EXODUS_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${EXODUS_INCLUDE_DIR}")

find_package(fmt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# oneTBB (libtbb-dev, also OCCT's): hexloom's parallel loops (core/parallel.hpp).
find_package(TBB REQUIRED)

# GLPK for interval matching (no CMake config in Debian).
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(NOT GLPK_INCLUDE_DIR OR NOT GLPK_LIBRARY)
  message(FATAL_ERROR "GLPK not found: run scripts/setup.sh (libglpk-dev)")
endif()
add_library(GLPK::glpk UNKNOWN IMPORTED)
set_target_properties(GLPK::glpk PROPERTIES IMPORTED_LOCATION "${GLPK_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")

# cairo for sheet diagrams and mesh pictures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

if(HEXLOOM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(HEXLOOM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The independent checkers (outside the project, next to the source tree in ../shared/tools; set
# HEXLOOM_SHARED_TOOLS to use another directory). Without them the tests that also run them make their in-project
# checks and are reported skipped (tests/fixtures/outside_checkers.hpp).
set(HEXLOOM_SHARED_TOOLS "${PROJECT_SOURCE_DIR}/../shared/tools" CACHE PATH "Directory of the independent checkers")
if(EXISTS "${HEXLOOM_SHARED_TOOLS}")
  message(STATUS "independent checkers: ${HEXLOOM_SHARED_TOOLS}")
else()
  message(STATUS "independent checkers: not found at ${HEXLOOM_SHARED_TOOLS} (the tests that use them will be skipped)")
endif()
find_program(HEXLOOM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)

# Gmsh (Debian package gmsh): only for bench/primal/gmsh_reference.sh, the all-hex reference meshes.
find_program(HEXLOOM_GMSH gmsh)

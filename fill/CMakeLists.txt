# Guaranteed volume fill: tetrahedra inside a closed surface (Netgen's nglib, LGPL-2.1, types kept in src/),
# every tet diced into four hexes.
# Netgen's nglib (Debian libnglib-dev): no CMake config; its libraries live in a private folder.
find_path(NGLIB_INCLUDE_DIR netgen/nglib.h)
find_library(NGLIB_LIBRARY nglib PATHS /usr/lib/x86_64-linux-gnu/netgen /usr/lib/netgen PATH_SUFFIXES netgen)
if(NOT NGLIB_INCLUDE_DIR OR NOT NGLIB_LIBRARY)
  message(FATAL_ERROR "Netgen's nglib not found: run scripts/setup.sh (libnglib-dev)")
endif()
get_filename_component(NGLIB_DIR "${NGLIB_LIBRARY}" DIRECTORY)
add_library(Netgen::nglib UNKNOWN IMPORTED)
set_target_properties(Netgen::nglib PROPERTIES IMPORTED_LOCATION "${NGLIB_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${NGLIB_INCLUDE_DIR}"
                      INTERFACE_LINK_OPTIONS "-Wl,-rpath,${NGLIB_DIR}")

hexloom_add_layer(fill
  SOURCES src/tets.cpp src/sharp.cpp src/dice.cpp src/fill.cpp src/random_surfaces.cpp
  DEPENDS hexloom::mesh hexloom::quality hexloom::primal
  PRIVATE_DEPENDS Netgen::nglib)

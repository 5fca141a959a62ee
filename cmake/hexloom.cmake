# Project helpers: one library target per layer with a namespaced alias.
function(hexloom_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(HEXLOOM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(HEXLOOM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# hexloom_add_layer(<name> SOURCES ... DEPENDS ... [PRIVATE_DEPENDS ...])
function(hexloom_add_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(hexloom_${name} STATIC ${L_SOURCES})
  add_library(hexloom::${name} ALIAS hexloom_${name})
  target_include_directories(hexloom_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(hexloom_${name} PUBLIC ${L_DEPENDS} PRIVATE ${L_PRIVATE_DEPENDS})
  hexloom_warnings(hexloom_${name})
endfunction()

# hexloom_add_test(<name> SOURCES ... DEPENDS ... [LABELS ...])
function(hexloom_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HEXLOOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEXLOOM_SHARED_TOOLS="${HEXLOOM_SHARED_TOOLS}")
  hexloom_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS};unit")
endfunction()

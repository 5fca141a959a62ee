hexloom_add_test(weave_test
  SOURCES stc_test.cpp brick_weave_test.cpp constructs_test.cpp closure_test.cpp
  DEPENDS hexloom::weave
  LABELS weave)
hexloom_add_test(weave_slow_test
  SOURCES slow_test.cpp
  DEPENDS hexloom::weave
  LABELS weave slow)
if(TARGET hexloom::surfmesh)
  hexloom_add_test(weave_surfmesh_test
    SOURCES surfmesh_weave_test.cpp
    DEPENDS hexloom::weave hexloom::surfmesh hexloom::geom
    LABELS weave)
endif()

hexloom_add_test(geom_tests
  SOURCES primitives_test.cpp
  DEPENDS hexloom::geom
  LABELS geom)

hexloom_add_test(geom_tests
  SOURCES primitives_test.cpp transforms_test.cpp booleans_test.cpp webcut_merge_test.cpp exchange_test.cpp queries_test.cpp evaluation_test.cpp located_test.cpp sequence_test.cpp construct_test.cpp sweeps_test.cpp blends_test.cpp composite_test.cpp
  DEPENDS hexloom::geom
  LABELS geom)

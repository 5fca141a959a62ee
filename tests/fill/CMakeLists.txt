hexloom_add_test(fill_test
  SOURCES fill_test.cpp
  DEPENDS hexloom::fill
  LABELS fill)

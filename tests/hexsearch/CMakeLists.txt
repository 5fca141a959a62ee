hexloom_add_test(hexsearch_test
  SOURCES search_test.cpp template_test.cpp rule_test.cpp geometry_test.cpp
  DEPENDS hexloom::hexsearch
  LABELS hexsearch)

hexloom_add_test(core_tests SOURCES core_test.cpp DEPENDS hexloom::core LABELS core)

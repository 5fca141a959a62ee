hexloom_add_test(quality_tests SOURCES quality_test.cpp DEPENDS hexloom::quality LABELS quality)

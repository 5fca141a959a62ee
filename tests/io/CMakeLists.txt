# exodus_checks_test.cpp: the checks of the e2e tests' fixture (tests/fixtures/exodus_checks.hpp) catch what they should.
hexloom_add_test(io_tests SOURCES exodus_test.cpp exodus_checks_test.cpp simplex_blocks_test.cpp DEPENDS hexloom::io hexloom::quality LABELS io)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

hexloom_add_test(journal_tests SOURCES aprepro_test.cpp parser_test.cpp geometry_commands_test.cpp conformance_test.cpp fe_test.cpp schemes_commands_test.cpp groups_test.cpp DEPENDS hexloom::journal LABELS journal)
target_include_directories(journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/exodus_checks.hpp, outside_checkers.hpp

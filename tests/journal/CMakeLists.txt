hexloom_add_test(journal_tests SOURCES aprepro_test.cpp parser_test.cpp geometry_commands_test.cpp conformance_test.cpp fe_test.cpp schemes_commands_test.cpp DEPENDS hexloom::journal LABELS journal)

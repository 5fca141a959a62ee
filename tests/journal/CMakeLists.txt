hexloom_add_test(journal_tests SOURCES aprepro_test.cpp parser_test.cpp DEPENDS hexloom::journal LABELS journal)

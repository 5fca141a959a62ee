hexloom_add_test(journal_tests SOURCES aprepro_test.cpp parser_test.cpp geometry_commands_test.cpp conformance_test.cpp fe_test.cpp schemes_commands_test.cpp construct_commands_test.cpp groups_test.cpp tweak_test.cpp chord_sizing_test.cpp sheets_commands_test.cpp composite_test.cpp cubit_ids_test.cpp DEPENDS hexloom::journal LABELS journal)
target_include_directories(journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # fixtures/exodus_checks.hpp, outside_checkers.hpp
# user-style journals of bottom-up geometry and sweeps (tests/journal/journals), run through the CLI
hexloom_add_test(construct_journal_tests SOURCES construct_journals_test.cpp DEPENDS hexloom::io hexloom::quality LABELS journal e2e)
target_compile_definitions(construct_journal_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(construct_journal_tests hexloom)
target_include_directories(construct_journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# journals in the style of real users' (tests/journal/real), each stating what its Exodus file must hold
hexloom_add_test(real_journal_tests SOURCES real_journals_test.cpp DEPENDS hexloom::io hexloom::quality LABELS journal e2e)
target_compile_definitions(real_journal_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(real_journal_tests hexloom)
target_include_directories(real_journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# user-style journals of 2-D models and cuts (tests/journal/cuts), run through the CLI
hexloom_add_test(cuts_journal_tests SOURCES cuts_journals_test.cpp DEPENDS hexloom::io hexloom::quality LABELS journal e2e)
target_compile_definitions(cuts_journal_tests PRIVATE HEXLOOM_EXE="$<TARGET_FILE:hexloom>")
add_dependencies(cuts_journal_tests hexloom)
target_include_directories(cuts_journal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

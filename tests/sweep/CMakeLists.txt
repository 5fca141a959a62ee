hexloom_add_test(sweep_test
  SOURCES sweep_test.cpp
  DEPENDS hexloom::sweep hexloom::surfmesh hexloom::quality
  LABELS sweep)
hexloom_add_test(sweep_journal_test
  SOURCES sweep_journal_test.cpp
  DEPENDS hexloom::journal
  LABELS sweep journal)

hexloom_add_test(io_tests SOURCES exodus_test.cpp DEPENDS hexloom::io LABELS io)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

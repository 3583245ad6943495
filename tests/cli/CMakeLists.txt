skein_add_test(test_cli SOURCES test_cli.cpp LABELS cli EXE)

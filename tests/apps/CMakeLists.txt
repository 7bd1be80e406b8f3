csef_add_test(cli_tests SOURCES test_parse.cpp test_config.cpp test_commands.cpp test_assessor.cpp LIBS csef_cli)

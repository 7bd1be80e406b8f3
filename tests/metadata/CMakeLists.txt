csef_add_test(metadata_tests SOURCES test_metadata.cpp LIBS csef::metadata csef::verify)

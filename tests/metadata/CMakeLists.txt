csef_add_test(metadata_tests SOURCES test_metadata.cpp test_write_job.cpp LIBS csef::metadata csef::verify)

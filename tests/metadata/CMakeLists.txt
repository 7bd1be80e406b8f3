csef_add_test(metadata_tests SOURCES test_metadata.cpp test_write_job.cpp test_resolved_job.cpp test_field_slice.cpp LIBS csef::metadata csef::verify)

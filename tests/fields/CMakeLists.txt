csef_add_test(fields_tests SOURCES test_kinematics.cpp test_csef.cpp LIBS csef::fields)

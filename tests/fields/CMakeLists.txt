csef_add_test(fields_tests SOURCES test_kinematics.cpp test_csef.cpp LIBS csef::fields)
csef_add_test(rula_tests SOURCES test_rula.cpp LIBS csef::fields)

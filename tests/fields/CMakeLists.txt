csef_add_test(fields_tests SOURCES test_kinematics.cpp test_models.cpp test_region.cpp test_csef.cpp LIBS csef::fields)
csef_add_test(rula_tests SOURCES test_rula.cpp LIBS csef::fields)
csef_add_test(tsef_fields_tests
  SOURCES test_ik_planar2.cpp test_ik_swivel.cpp test_tsef_brute_force.cpp test_tsef_frame.cpp
  LIBS csef::fields csef::verify)

csef_add_test(robot_tests
  SOURCES test_panda_kinematics.cpp test_impedance.cpp test_impedance_properties.cpp
    test_reference.cpp test_ergonomic_controller.cpp
  LIBS csef::robot csef_test_support)
# Replaces the global operator new/delete, so it must be an executable of its own.
csef_add_test(robot_alloc_tests SOURCES test_robot_alloc.cpp LIBS csef::robot csef_alloc_counter csef_test_support)

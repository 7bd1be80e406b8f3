csef_add_test(baker_tests
  SOURCES test_grid_spec.cpp test_bake_determinism.cpp test_bake_accuracy.cpp
  LIBS csef::baker csef_cli)

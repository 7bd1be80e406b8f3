csef_add_test(sim_tests SOURCES test_panda_model.cpp LIBS csef::sim)

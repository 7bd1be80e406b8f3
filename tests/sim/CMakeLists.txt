csef_add_test(sim_tests SOURCES test_panda_model.cpp test_human_arm.cpp test_closed_loop.cpp test_trial.cpp
               test_sagittal_arm.cpp LIBS csef::sim csef_test_support)
csef_add_test(sim_cocarrying_tests SOURCES test_cocarrying.cpp LIBS csef::sim csef_test_support)

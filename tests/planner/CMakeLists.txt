csef_add_test(planner_tests SOURCES test_plan.cpp LIBS csef::planner)
csef_add_test(planner_baseline_tests SOURCES test_min_jerk.cpp test_closest_ik.cpp test_astar.cpp test_baselines.cpp LIBS csef::planner csef::baker)

csef_add_test(planner_tests
  SOURCES test_plan.cpp test_metrics.cpp test_case1.cpp test_case2.cpp
  LIBS csef::planner csef::baker)
csef_add_test(planner_baseline_tests SOURCES test_min_jerk.cpp test_closest_ik.cpp test_astar.cpp test_baselines.cpp LIBS csef::planner csef::baker)

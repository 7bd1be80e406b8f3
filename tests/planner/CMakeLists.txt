csef_add_test(planner_tests
  SOURCES test_plan.cpp test_metrics.cpp test_case1.cpp test_case2.cpp test_online.cpp
    test_bimanual.cpp
  LIBS csef::planner csef::baker csef_test_support)
# Replaces the global operator new/delete, so it must be an executable of its own.
csef_add_test(planner_alloc_tests SOURCES test_online_alloc.cpp LIBS csef::planner csef_alloc_counter csef_test_support)
csef_add_test(planner_baseline_tests SOURCES test_min_jerk.cpp test_closest_ik.cpp test_astar.cpp test_baselines.cpp LIBS csef::planner csef::baker csef_test_support)

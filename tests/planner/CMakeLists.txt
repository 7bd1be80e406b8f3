csef_add_test(planner_tests SOURCES test_plan.cpp LIBS csef::planner)

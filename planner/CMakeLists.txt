# csef::planner: planning on the baked fields (the CSEF Case 1/2, bimanual and online
# planners, the baselines, path metrics). Depends on csef::runtime and csef::fields only;
# NLopt is a private dependency (no NLopt type in a public header).
csef_add_library(planner
  SOURCES src/plan.cpp src/metrics.cpp src/case1.cpp src/case2.cpp src/bimanual.cpp
  PUBLIC csef::fields csef::runtime
  PRIVATE ${CSEF_NLOPT_TARGET})
# The baselines (TSEF A*, PTP minimum-jerk) and their pieces.
target_sources(csef_planner PRIVATE
  src/min_jerk.cpp
  src/closest_ik.cpp
  src/ptp_planner.cpp
  src/tsef_graph.cpp
  src/grid_astar.cpp
  src/tsef_planner.cpp)

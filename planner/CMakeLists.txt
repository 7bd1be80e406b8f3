# csef::planner: planning on the baked fields (the CSEF Case 1/2, bimanual and online
# planners, the baselines, path metrics). Depends on csef::runtime and csef::fields only;
# NLopt is a private dependency (no NLopt type in a public header).
add_library(csef_planner
  src/plan.cpp
  src/metrics.cpp
  src/case1.cpp
  src/case2.cpp
  src/bimanual.cpp)
add_library(csef::planner ALIAS csef_planner)
set_target_properties(csef_planner PROPERTIES EXPORT_NAME planner OUTPUT_NAME csef_planner)
target_include_directories(csef_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csef_planner PUBLIC csef::fields csef::runtime PRIVATE ${CSEF_NLOPT_TARGET})
csef_target_warnings(csef_planner)
install(TARGETS csef_planner EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# The baselines (TSEF A*, PTP minimum-jerk) and their pieces.
target_sources(csef_planner PRIVATE
  src/min_jerk.cpp
  src/closest_ik.cpp
  src/ptp_planner.cpp
  src/tsef_graph.cpp
  src/grid_astar.cpp
  src/tsef_planner.cpp)

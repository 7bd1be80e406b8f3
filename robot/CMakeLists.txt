# csef::robot: reference generation, the Cartesian impedance controller of the Panda and the
# field-driven controller (docs/robot.md). Depends on Eigen, csef::runtime, csef::fields and
# csef::planner only; nothing private.
add_library(csef_robot
  src/cartesian_impedance.cpp
  src/ergonomic_controller.cpp
  src/object_frame.cpp
  src/panda_kinematics.cpp)
add_library(csef::robot ALIAS csef_robot)
set_target_properties(csef_robot PROPERTIES EXPORT_NAME robot OUTPUT_NAME csef_robot)
target_include_directories(csef_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csef_robot PUBLIC csef::planner csef::fields csef::runtime)
csef_target_warnings(csef_robot)
install(TARGETS csef_robot EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

# The libfranka adapter: built only where libfranka is installed (it is not a Debian
# package), so the untested surface stays one page (robot/franka/).
find_package(Franka 0.9 QUIET)
if(Franka_FOUND)
  add_subdirectory(franka)
endif()

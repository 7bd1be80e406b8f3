# csef::robot: reference generation, the Cartesian impedance controller of the Panda and the
# field-driven controller (docs/robot.md). Depends on Eigen, csef::runtime, csef::fields and
# csef::planner only; nothing private.
csef_add_library(robot
  SOURCES src/cartesian_impedance.cpp src/ergonomic_controller.cpp src/object_frame.cpp
          src/panda_kinematics.cpp src/panda_inertia.cpp src/panda_friction.cpp
  PUBLIC csef::planner csef::fields csef::runtime)

# The libfranka adapter: built only where libfranka is installed (it is not a Debian
# package), so the untested surface stays one page (robot/franka/).
find_package(Franka 0.9 QUIET)
if(Franka_FOUND)
  add_subdirectory(franka)
endif()

# csef_robot_franka: the libfranka adapter, configured only when find_package(Franka)
# succeeds (robot/CMakeLists.txt). Built for programs in this tree or a fork; not installed,
# so an installed csef never needs libfranka.
add_library(csef_robot_franka src/franka_adapter.cpp)
add_library(csef::robot_franka ALIAS csef_robot_franka)
target_include_directories(csef_robot_franka PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csef_robot_franka PUBLIC csef::robot Franka::Franka)
csef_target_warnings(csef_robot_franka)

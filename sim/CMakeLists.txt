# csef::sim: closed-loop simulation of the Panda with the robot controller in the loop and
# a human arm model (docs/simulation.md). Orocos KDL (Debian liborocos-kdl-dev 1.5) gives the
# rigid-body dynamics; it is a private dependency (no KDL type in a public header). Its
# Debian config file defines no imported target, only the library name.
find_package(orocos_kdl 1.5 REQUIRED CONFIG)
add_library(csef_sim
  src/panda_model.cpp
  src/human_arm.cpp
  src/coupled_plant.cpp
  src/trial.cpp)
add_library(csef::sim ALIAS csef_sim)
set_target_properties(csef_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME csef_sim)
target_include_directories(csef_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(csef_sim SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(csef_sim PUBLIC csef::robot csef::planner csef::fields csef::runtime Eigen3::Eigen PRIVATE ${orocos_kdl_LIBRARIES})
csef_target_warnings(csef_sim)
install(TARGETS csef_sim EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

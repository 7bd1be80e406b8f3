# apps/: the `csef` executable, a thin face over csef_cli (the subcommands as a library, so
# tests reach everything the tool does).
add_library(csef_cli STATIC
  cli/src/command_line.cpp
  cli/src/cmd_bake.cpp
  cli/src/cmd_inspect.cpp
  cli/src/cmd_query.cpp
  cli/src/cmd_verify.cpp
  cli/src/cmd_slice.cpp
  cli/src/cmd_score.cpp
  cli/src/run_main.cpp
  cli/src/experiment_config.cpp
  cli/src/plan_session.cpp
  cli/src/path_output.cpp
  cli/src/hdf5_image.cpp
  cli/src/figure_script.cpp
  cli/src/cmd_plan.cpp
  cli/src/cmd_experiment.cpp)
target_include_directories(csef_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(csef_cli PUBLIC csef_config csef_verify csef_metadata csef_baker csef_formats csef_fields
                               csef_runtime
                               PRIVATE Boost::program_options)
csef_target_warnings(csef_cli)
# plan/experiment: the planners, plain HDF5 for the path files, and the shipped tools/ and
# configs/ found in the source tree when not installed.
target_link_libraries(csef_cli PUBLIC csef_planner PRIVATE ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
target_include_directories(csef_cli SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(csef_cli PRIVATE CSEF_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csef/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csef/configs)
# simulate: the closed-loop simulation, when csef::sim is built.
if(CSEF_BUILD_SIM)
  target_sources(csef_cli PRIVATE cli/src/sim_config_values.cpp cli/src/sim_config.cpp
                                 cli/src/cmd_simulate.cpp
                                 cli/src/cocarrying_config.cpp cli/src/cmd_simulate_cocarrying.cpp
                                 cli/src/trial_log_file.cpp)
  target_link_libraries(csef_cli PUBLIC csef_sim)
  target_compile_definitions(csef_cli PUBLIC CSEF_HAVE_SIM=1)
endif()

add_executable(csef csef/main.cpp)
target_link_libraries(csef PRIVATE csef_cli)
csef_target_warnings(csef)
install(TARGETS csef RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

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
  cli/src/cmd_assess.cpp
  cli/src/run_main.cpp
  cli/src/cmd_plan.cpp
  cli/src/cmd_experiment.cpp)
target_include_directories(csef_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(csef_cli PUBLIC csef_study csef_config csef_verify csef_metadata csef_baker
                               csef_formats csef_fields csef_runtime
                               PRIVATE Boost::program_options)
csef_target_warnings(csef_cli)
# simulate: the closed-loop simulation, when csef::study has it (CSEF_HAVE_SIM, public there).
if(CSEF_BUILD_SIM)
  target_sources(csef_cli PRIVATE cli/src/cmd_simulate.cpp)
endif()

add_executable(csef csef/main.cpp)
target_link_libraries(csef PRIVATE csef_cli)
csef_target_warnings(csef)
install(TARGETS csef RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

csef_add_test(cli_tests SOURCES test_parse.cpp test_config.cpp test_commands.cpp test_assessor.cpp test_tsef_cli.cpp
  test_lossy_cli.cpp test_hdf5_image.cpp LIBS csef_cli)
add_dependencies(cli_tests csef)  # a case runs the tool as a child process
# test_hdf5_image.cpp calls the in-memory HDF5 writer of study/src.
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/study/src)
csef_add_test(plan_cli_tests SOURCES test_plan_cli.cpp LIBS csef_cli)
csef_add_test(hardening_cli_tests
  SOURCES test_hardening.cpp test_hardening_outputs.cpp test_hardening_memory.cpp
          test_hardening_files.cpp test_hardening_values.cpp test_hardening_out.cpp LIBS csef_cli)
add_dependencies(hardening_cli_tests csef)  # the memory test measures the tool as a child
target_include_directories(hardening_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/study/src)
# CSEF_SANITIZED: 1 in a sanitizer build (CSEF_SANITIZE set), where the slowest end-to-end
# bakes run on lighter grids (cli_harness.hpp, light_config; docs/benchmarks.md, "CI time").
# Every numeric config key against its documented range (csef/config/key_spec.hpp).
csef_add_test(config_range_tests SOURCES test_config_ranges.cpp LIBS csef_cli)
csef_add_test(assess_cli_tests SOURCES test_assess_cli.cpp LIBS csef_cli csef_test_support)
set(_cli_tests cli_tests plan_cli_tests hardening_cli_tests config_range_tests assess_cli_tests)
if(CSEF_BUILD_SIM)
  csef_add_test(simulate_cli_tests SOURCES test_simulate_cli.cpp test_trial_log.cpp LIBS csef_cli)
  # test_trial_log.cpp calls the log writer of study/src.
  target_include_directories(simulate_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/study/src)
  list(APPEND _cli_tests simulate_cli_tests)
  csef_add_test(cocarrying_cli_tests SOURCES test_cocarrying_cli.cpp LIBS csef_cli)
  list(APPEND _cli_tests cocarrying_cli_tests)
endif()
# The tests that read the commands' HDF5 outputs back with raw HDF5 (hdf5_attribute.hpp).
foreach(t IN LISTS _cli_tests)
  target_include_directories(${t} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${t} PRIVATE ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
endforeach()
# (An if(), not $<BOOL:...>: the sanitizer list "address,undefined" holds a comma, which a
# generator expression would take as a second argument.)
if(CSEF_SANITIZE)
  set(_sanitized 1)
else()
  set(_sanitized 0)
endif()
foreach(t IN LISTS _cli_tests)
  target_compile_definitions(${t} PRIVATE CSEF_SANITIZED=${_sanitized})
endforeach()

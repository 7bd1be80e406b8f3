# examples/: small programs for newcomers (README.md, "Examples"), built with the full build
# (CSEF_BUILD_EXAMPLES) and run as CTest tests that check their output. Each is a plain
# executable linking the same targets an outside project gets from find_package(csef).
# csef_add_example(name LIBS libs... [ARGS args...] [PASS regex] [FIXTURE_SETUP f]
#                  [FIXTURE_NEEDS f])
function(csef_add_example name)
  cmake_parse_arguments(ARG "" "PASS;FIXTURE_SETUP;FIXTURE_NEEDS" "LIBS;ARGS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  csef_target_warnings(${name})
  set(test "examples: ${name}")
  add_test(NAME "${test}" COMMAND ${name} ${ARG_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # The program checks itself and prints its last line ("... OK", "as predicted") only when
  # every check holds; the regex requires that line and the figures before it. (With
  # PASS_REGULAR_EXPRESSION CTest ignores the exit code, so the line is what counts.)
  set_tests_properties("${test}" PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_PASS}" TIMEOUT 300)
  if(ARG_FIXTURE_SETUP)
    set_tests_properties("${test}" PROPERTIES FIXTURES_SETUP ${ARG_FIXTURE_SETUP})
  endif()
  if(ARG_FIXTURE_NEEDS)
    set_tests_properties("${test}" PROPERTIES FIXTURES_REQUIRED ${ARG_FIXTURE_NEEDS})
  endif()
endfunction()

# 04 bakes the file that 01 loads (a CTest fixture), so the two run in that order.
csef_add_example(04_bake_from_code LIBS csef::fields csef::baker csef::formats
  ARGS example_2dof.h5 PASS "read back OK" FIXTURE_SETUP example_2dof_file)
# q_opt (inside Omega: f_e = 0) and a point beyond the joint limits (out_of_bounds).
csef_add_example(01_load_and_query LIBS csef::formats csef::runtime
  ARGS example_2dof.h5 0.7853981634,-1.0471975512 4.0,0
  PASS "f_e = 0.000000  gradient 0.000000 0.000000  status ok.*status out_of_bounds"
  FIXTURE_NEEDS example_2dof_file)
csef_add_example(02_control_loop LIBS csef::fields csef::baker csef::runtime
  PASS "1000 ticks: .* 0 lookups not ok, 0 allocations in the loop.*control loop OK")
csef_add_example(03_gradient_descent LIBS csef::fields
  PASS "inside Omega after [0-9]+ steps, as predicted")

# Benchmarks: executables that print measurements; never run as tests.
# csef_add_bench(name sources... LIBS libs...)
function(csef_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  csef_target_warnings(${name})
endfunction()

include(runtime.cmake OPTIONAL)
include(baker.cmake OPTIONAL)
include(tsef.cmake OPTIONAL)
include(plan.cmake OPTIONAL)

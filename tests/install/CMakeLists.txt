# The installed CMake package works for an outside project: install this build into a
# scratch prefix, then configure, build and run tests/install/consumer against it. The
# runtime-only install is checked with the same consumer by .ci/runtime-only.
set(_flags "")
if(CSEF_SANITIZE)
  set(_flags "-fsanitize=${CSEF_SANITIZE}")
endif()
add_test(NAME "install: find_package(csef) consumer builds and runs"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCSEF_ROOT=${PROJECT_SOURCE_DIR}
    -DFLAGS=${_flags}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties("install: find_package(csef) consumer builds and runs" PROPERTIES TIMEOUT 600)

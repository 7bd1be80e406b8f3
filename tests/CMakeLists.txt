# Catch2 v2 through CTest. One main shared by every test executable (compiling Catch2's
# main is the slowest part of a test build, so it is built once).
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(csef_catch_main STATIC catch_main.cpp)
target_link_libraries(csef_catch_main PUBLIC Catch2::Catch2)

# csef_add_test(name sources... LIBS libs...): one Catch2 executable, its cases registered
# with CTest one by one.
function(csef_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE csef_catch_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE CSEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CSEF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  csef_target_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(runtime)
add_subdirectory(fields)
add_subdirectory(baker)
add_subdirectory(formats)
add_subdirectory(metadata)
add_subdirectory(apps)
add_subdirectory(install)

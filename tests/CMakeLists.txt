# Catch2 v2 through CTest. One main shared by every test executable (compiling Catch2's
# main is the slowest part of a test build, so it is built once).
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(csef_catch_main STATIC catch_main.cpp)
# The runner's own speed does not matter (it lists and starts cases); optimising Catch2's main
# at -O3 costs more compile time than any other file of the project.
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS "-O1;-g0")
target_link_libraries(csef_catch_main PUBLIC Catch2::Catch2)

# csef_add_test(name sources... LIBS libs...): one Catch2 executable, its cases registered
# with CTest one by one.
function(csef_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE csef_catch_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE CSEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CSEF_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             CSEF_PROJECT_VERSION="${PROJECT_VERSION}")
  csef_target_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

# csef_alloc_counter: counting global operator new/delete for allocation-free tests.
add_subdirectory(support)

# The tests of the parts that are built (CSEF_BUILD_*). The baker's and the tool's tests
# bake through the tool's library, so they need the full build.
add_subdirectory(runtime)
if(CSEF_BUILD_FIELDS)
  add_subdirectory(fields)
endif()
if(CSEF_BUILD_FORMATS)
  add_subdirectory(formats)
endif()
if(TARGET csef_motion)
  add_subdirectory(motion)
endif()
if(CSEF_BUILD_BAKER)
  add_subdirectory(concurrency)  # the ThreadSanitizer build's tests (.ci/tsan)
endif()
if(CSEF_BUILD_STUDY)
  add_subdirectory(study)
endif()
if(CSEF_BUILD_APPS)
  add_subdirectory(baker)
  add_subdirectory(metadata)
  add_subdirectory(planner)
  add_subdirectory(apps)
endif()
if(CSEF_BUILD_PYTHON AND CSEF_BUILD_APPS)
  add_subdirectory(python)  # pytest, against the tool and the C++ runtime
endif()
if(CSEF_BUILD_ROBOT)
  add_subdirectory(robot)
endif()
if(CSEF_BUILD_SIM)
  add_subdirectory(sim)
endif()
# The test-only models' own end-to-end tests (CSEF_TEST_MODELS, tests/models).
if(CSEF_TEST_MODELS AND CSEF_BUILD_APPS)
  add_subdirectory(models/planar3/test)
endif()
add_subdirectory(install)

cmake_minimum_required(VERSION 3.25)
project(csef VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Configuration Space Ergonomic Fields: offline baker and real-time runtime")

# Everything is C++20; no compiler extensions so the code stays portable to clang.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared libraries, so that HDF5, OctoMap and OpenMP stay private link dependencies of the
# libraries that use them and never reach a consumer of csef::runtime.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(GNUInstallDirs)  # before the rpath, which names CMAKE_INSTALL_LIBDIR
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" CACHE STRING "")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ---- which parts to build (docs/architecture.md, "Building parts of csef"). Each part
# needs the ones below it; a part whose prerequisites are off is off too (and says so), so
# `-DCSEF_BUILD_FIELDS=OFF -DCSEF_BUILD_FORMATS=OFF` leaves the runtime alone, with Eigen as
# its only dependency.
include(CMakeDependentOption)
option(CSEF_BUILD_FIELDS "Build csef::fields (models, regions, CSEF, TSEF, RULA; Eigen only)" ON)
option(CSEF_BUILD_FORMATS "Build csef::formats (HDF5 and OctoMap files; needs HDF5, OctoMap)" ON)
cmake_dependent_option(CSEF_BUILD_BAKER "Build csef::baker (needs fields and OpenMP)" ON
                       "CSEF_BUILD_FIELDS" OFF)
cmake_dependent_option(CSEF_BUILD_PLANNER "Build csef::planner (needs fields and NLopt)" ON
                       "CSEF_BUILD_FIELDS" OFF)
cmake_dependent_option(CSEF_BUILD_ROBOT "Build csef::robot (impedance controller, references; needs planner)"
                       ON "CSEF_BUILD_PLANNER" OFF)
cmake_dependent_option(CSEF_BUILD_SIM "Build csef::sim (closed-loop Panda simulation; needs robot and Orocos KDL)"
                       ON "CSEF_BUILD_ROBOT" OFF)
cmake_dependent_option(CSEF_BUILD_STUDY
  "Build csef::study (experiments and simulation campaigns; needs baker, formats, planner, Boost)"
  ON "CSEF_BUILD_BAKER;CSEF_BUILD_FORMATS;CSEF_BUILD_PLANNER" OFF)
cmake_dependent_option(CSEF_BUILD_APPS "Build the csef tool (needs study)" ON "CSEF_BUILD_STUDY" OFF)
cmake_dependent_option(CSEF_BUILD_PYTHON
  "Build the Python module csef (needs study; Python 3, NumPy, pybind11)" ON "CSEF_BUILD_STUDY" OFF)
option(CSEF_BUILD_TESTS "Build the Catch2 test suite of the parts that are built" ON)
option(CSEF_BUILD_BENCH "Build the benchmarks of the parts that are built" ON)
option(CSEF_TEST_MODELS "Register the test-only kinematic models of tests/models (docs/extending.md)" OFF)
cmake_dependent_option(CSEF_BUILD_EXAMPLES "Build examples/ (and run them as tests)" ON
                       "CSEF_BUILD_BAKER;CSEF_BUILD_FORMATS" OFF)
option(CSEF_WERROR "Treat warnings as errors" OFF)
set(CSEF_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(CSEF_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; docs/hardening.md)" OFF)

include(cmake/csef_warnings.cmake)
include(cmake/csef_add_library.cmake)

# Only what the chosen parts need is looked for: the runtime (and fields) need Eigen alone.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(CSEF_BUILD_FORMATS)
  enable_language(C)  # FindHDF5 probes the HDF5 C compiler wrapper
  find_package(HDF5 REQUIRED COMPONENTS C HL)
  find_package(octomap REQUIRED)
endif()
if(CSEF_BUILD_BAKER)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
if(CSEF_BUILD_PLANNER)
  # NLopt (Debian libnlopt-cxx-dev 2.7.1): SLSQP for the planner's constrained problems. Its
  # C++ header wraps the C library, so linking either exported target is enough.
  find_package(NLopt 2.7 REQUIRED CONFIG)
  if(TARGET NLopt::nlopt_cxx)
    set(CSEF_NLOPT_TARGET NLopt::nlopt_cxx)
  else()
    set(CSEF_NLOPT_TARGET NLopt::nlopt)
  endif()
endif()
if(CSEF_BUILD_PYTHON)
  include(cmake/csef_python.cmake)  # turns CSEF_BUILD_PYTHON off when Python or pybind11 is missing
endif()
if(CSEF_BUILD_STUDY OR (CSEF_BUILD_FUZZ AND CSEF_BUILD_BAKER AND CSEF_BUILD_FORMATS))
  find_package(Boost 1.74 REQUIRED COMPONENTS program_options)  # csef::config's INI parser
endif()
set(_parts runtime)
foreach(_part FIELDS BAKER FORMATS PLANNER ROBOT SIM STUDY APPS PYTHON TESTS BENCH EXAMPLES)
  if(CSEF_BUILD_${_part})
    string(TOLOWER ${_part} _name)
    list(APPEND _parts ${_name})
  endif()
endforeach()
message(STATUS "csef ${PROJECT_VERSION}: building ${_parts}")

if(CSEF_SANITIZE)
  # -O1: Eigen at -O0 runs 50-100x slower than optimised, which would make the sanitizer
  # run of the suite take an hour; -O1 keeps the sanitizers' reports exact (it comes after,
  # and so overrides, the build type's -O0). -g1: line tables, all a sanitizer report needs,
  # at a fraction of the compile and link time of full debug information.
  add_compile_options(-fsanitize=${CSEF_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -O1 -g1)
  add_link_options(-fsanitize=${CSEF_SANITIZE})
endif()

if(CSEF_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CSEF_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer")
  endif()
  # Coverage instrumentation for every library the targets reach; the targets link the fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(runtime)
if(CSEF_BUILD_FIELDS)
  add_subdirectory(fields)
  # Test-only kinematic models (tests/models): registered like the shipped ones, so the whole
  # toolkit (bake, verify, planners, tool, Python) is built and tested with a model set it was
  # not written for (docs/extending.md). Off by default; .ci/test turns it on.
  if(CSEF_TEST_MODELS)
    add_subdirectory(tests/models)
  endif()
endif()
if(CSEF_BUILD_BAKER)
  add_subdirectory(baker)
endif()
if(CSEF_BUILD_FORMATS)
  add_subdirectory(formats)
endif()
# The file metadata schema and the verifiers join the baker's definitions to the files.
if(CSEF_BUILD_BAKER AND CSEF_BUILD_FORMATS)
  add_subdirectory(metadata)
  add_subdirectory(verify)
endif()
if(CSEF_BUILD_PLANNER)
  add_subdirectory(planner)
endif()
# Recorded motion in (BVH, OpenSim .mot/.sto), for the assessment of the study and its fuzz target.
if(CSEF_BUILD_FIELDS AND CSEF_BUILD_FORMATS)
  add_subdirectory(motion)
endif()
# Bake configs (INI) for the tool, the Python module and the config fuzz targets.
if(CSEF_BUILD_STUDY OR (CSEF_BUILD_FUZZ AND CSEF_BUILD_BAKER AND CSEF_BUILD_FORMATS))
  add_subdirectory(config)
endif()
if(CSEF_BUILD_ROBOT)
  add_subdirectory(robot)
endif()
if(CSEF_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(CSEF_BUILD_STUDY)
  add_subdirectory(study)
endif()
if(CSEF_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(CSEF_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CSEF_BUILD_TESTS OR CSEF_BUILD_EXAMPLES)
  enable_testing()
endif()
if(CSEF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CSEF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CSEF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CSEF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- installed CMake package: find_package(csef) gives csef::runtime, csef::formats, ...
# The config file learns the installed components from the exported targets, so one
# csefConfig.cmake serves a runtime-only install and a full one.
include(CMakePackageConfigHelpers)
install(EXPORT csefTargets NAMESPACE csef:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/csef)
configure_package_config_file(cmake/csefConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/csefConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/csef)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/csefConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/csefConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/csefConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/csef)

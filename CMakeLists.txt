cmake_minimum_required(VERSION 3.25)
project(csef VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Configuration Space Ergonomic Fields: offline baker and real-time runtime")

# C is enabled only because FindHDF5 probes the HDF5 C compiler wrapper.
# Everything is C++20; no compiler extensions so the code stays portable to clang.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared libraries, so that HDF5, OctoMap and OpenMP stay private link dependencies of the
# libraries that use them and never reach a consumer of csef::runtime.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" CACHE STRING "")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CSEF_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CSEF_BUILD_BENCH "Build the benchmarks" ON)
option(CSEF_WERROR "Treat warnings as errors" OFF)
set(CSEF_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

include(GNUInstallDirs)
include(cmake/csef_warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(octomap REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

if(CSEF_SANITIZE)
  # -O1: Eigen at -O0 runs 50-100x slower than optimised, which would make the sanitizer
  # run of the suite take an hour; -O1 keeps the sanitizers' reports exact (it comes after,
  # and so overrides, the build type's -O0).
  add_compile_options(-fsanitize=${CSEF_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -O1 -g)
  add_link_options(-fsanitize=${CSEF_SANITIZE})
endif()

add_subdirectory(runtime)
add_subdirectory(fields)
add_subdirectory(baker)
add_subdirectory(formats)
add_subdirectory(metadata)
add_subdirectory(verify)
add_subdirectory(apps)

if(CSEF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSEF_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- installed CMake package: find_package(csef) gives csef::runtime, csef::formats, ...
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

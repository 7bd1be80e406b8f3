# csef::runtime: the real-time lookup library (Grid<D>, AnyGrid). Its only dependency is
# Eigen (header-only, PUBLIC because the public headers use Eigen types); HDF5, OctoMap,
# Boost and OpenMP must never appear here, so that a controller links nothing but this.
csef_add_library(runtime VERSIONED
  SOURCES src/grid.cpp src/any_grid.cpp
  PUBLIC Eigen3::Eigen)
# csef/runtime/version.hpp: the version of project(), generated so it has one source.
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(version.hpp.in ${_generated}/csef/runtime/version.hpp @ONLY)
target_include_directories(csef_runtime PUBLIC $<BUILD_INTERFACE:${_generated}>)
target_compile_features(csef_runtime PUBLIC cxx_std_20)
# Every header under include/ is public (installed by csef_add_library). detail/ holds the
# lookup kernels that the public templates (grid_impl.hpp) include, so it is installed too.
install(DIRECTORY ${_generated}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")

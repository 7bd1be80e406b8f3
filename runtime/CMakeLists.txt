# csef::runtime: the real-time lookup library (Grid<D>, AnyGrid). Its only dependency is
# Eigen (header-only, PUBLIC because the public headers use Eigen types); HDF5, OctoMap,
# Boost and OpenMP must never appear here, so that a controller links nothing but this.
add_library(csef_runtime
  src/grid.cpp
  src/any_grid.cpp)
add_library(csef::runtime ALIAS csef_runtime)
set_target_properties(csef_runtime PROPERTIES
  EXPORT_NAME runtime
  OUTPUT_NAME csef_runtime
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# csef/runtime/version.hpp: the version of project(), generated so it has one source.
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(version.hpp.in ${_generated}/csef/runtime/version.hpp @ONLY)
target_include_directories(csef_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${_generated}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csef_runtime PUBLIC cxx_std_20)
target_link_libraries(csef_runtime PUBLIC Eigen3::Eigen)
csef_target_warnings(csef_runtime)

install(TARGETS csef_runtime EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every header under include/ is public. detail/ holds the lookup kernels that the public
# templates (grid_impl.hpp) include, so it is installed too; internal headers live in src/.
install(DIRECTORY include/ ${_generated}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")

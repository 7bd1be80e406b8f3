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
target_include_directories(csef_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(csef_runtime PUBLIC cxx_std_20)
target_link_libraries(csef_runtime PUBLIC Eigen3::Eigen)
csef_target_warnings(csef_runtime)

install(TARGETS csef_runtime EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

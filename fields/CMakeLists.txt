# csef::fields: the mathematics (kinematic models, regions, the analytic CSEF). No I/O,
# no threads, no grids.
add_library(csef_fields
  src/planar_arm.cpp
  src/upper_limb.cpp
  src/region.cpp
  src/csef.cpp
  src/ik_planar2.cpp
  src/ik_swivel.cpp
  src/tsef_gradient.cpp
  src/tsef.cpp
  src/tsef_presets.cpp
  src/presets.cpp)
add_library(csef::fields ALIAS csef_fields)
set_target_properties(csef_fields PROPERTIES EXPORT_NAME fields OUTPUT_NAME csef_fields)
target_include_directories(csef_fields PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # internal headers
target_link_libraries(csef_fields PUBLIC Eigen3::Eigen)
csef_target_warnings(csef_fields)
install(TARGETS csef_fields EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only include/ is public; src/*.hpp are internal and never installed.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# RULA assessor and its differentiable surrogate (Result<T> comes from csef::runtime's
# header-only result.hpp).
target_sources(csef_fields PRIVATE
  src/rula_tables.cpp
  src/rula_bands.cpp
  src/rula_options.cpp
  src/rula_angles.cpp
  src/rula_score.cpp
  src/rula_surrogate.cpp
  src/rula_optimum.cpp)
target_link_libraries(csef_fields PUBLIC csef::runtime)

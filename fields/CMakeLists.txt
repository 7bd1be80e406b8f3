# csef::fields: the mathematics (kinematic models, regions, the analytic CSEF). No I/O,
# no threads, no grids.
add_library(csef_fields
  src/region.cpp
  src/csef.cpp
  src/tsef_gradient.cpp
  src/tsef.cpp
  src/model_parameters.cpp
  src/model_registry.cpp)
# One folder per kinematic model (docs/extending.md): FK and Jacobian, IK branches, the
# TSEF over those branches, the paper's presets. Registered in src/model_registry.cpp.
target_sources(csef_fields PRIVATE
  src/models/planar2/planar_arm2.cpp
  src/models/planar2/ik_planar2.cpp
  src/models/planar2/tsef_planar2.cpp
  src/models/planar2/presets.cpp
  src/models/upper_limb4/upper_limb4.cpp
  src/models/upper_limb4/ik_swivel.cpp
  src/models/upper_limb4/tsef_upper_limb4.cpp
  src/models/upper_limb4/presets.cpp)
add_library(csef::fields ALIAS csef_fields)
set_target_properties(csef_fields PROPERTIES EXPORT_NAME fields OUTPUT_NAME csef_fields)
target_include_directories(csef_fields PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(csef_fields PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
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

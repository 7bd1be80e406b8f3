# csef::baker: turns a field definition into a sampled grid (grid layout, OpenMP, progress).
# No file formats. OpenMP stays private: nothing in the public headers needs it.
add_library(csef_baker
  src/grid_spec.cpp
  src/progress.cpp
  src/parallel_nodes.cpp
  src/bake_tsef.cpp
  src/bake_tsef_switches.cpp
  src/bake_csef.cpp
  src/bake_region.cpp
  src/bake_job.cpp)
add_library(csef::baker ALIAS csef_baker)
# Exact weighted distance transforms (docs/distance_transform.md).
target_sources(csef_baker PRIVATE
  src/distance_transform_1d.cpp
  src/distance_transform_passes.cpp
  src/distance_transform.cpp
  src/distance_transform_region.cpp)
set_target_properties(csef_baker PROPERTIES EXPORT_NAME baker OUTPUT_NAME csef_baker)
target_include_directories(csef_baker PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # internal headers
target_link_libraries(csef_baker PUBLIC csef_fields csef_runtime PRIVATE OpenMP::OpenMP_CXX)
csef_target_warnings(csef_baker)
install(TARGETS csef_baker EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only include/ is public; src/*.hpp are internal and never installed.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

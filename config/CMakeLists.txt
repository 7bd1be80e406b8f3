# csef::config: bake configs (INI files, docs/configs.md) read into a baker::BakeJob, and the
# strict text-to-number parsing they share with the tool's arguments. Boost.Program_options
# (its config-file parser) stays private.
add_library(csef_config
  src/parse.cpp
  src/bake_config.cpp)
add_library(csef::config ALIAS csef_config)
set_target_properties(csef_config PROPERTIES EXPORT_NAME config OUTPUT_NAME csef_config)
target_include_directories(csef_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csef_config PUBLIC csef_baker csef_fields csef_runtime
                                  PRIVATE Boost::program_options)
csef_target_warnings(csef_config)
install(TARGETS csef_config EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

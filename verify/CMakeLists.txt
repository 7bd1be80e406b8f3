# csef::verify: the checks a file passes before it goes on a robot, each against an
# independent reference rebuilt from the file's own metadata: the analytic CSEF, the
# brute-force distance to an assessor's region, the brute-force TSEF.
add_library(csef_verify
  src/csef_verify.cpp
  src/region_verify.cpp
  src/tsef_brute_force.cpp
  src/tsef_verify.cpp)
add_library(csef::verify ALIAS csef_verify)
set_target_properties(csef_verify PROPERTIES EXPORT_NAME verify OUTPUT_NAME csef_verify)
target_include_directories(csef_verify PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csef_verify PUBLIC csef_metadata csef_formats csef_baker csef_fields
                                         csef_runtime)
csef_target_warnings(csef_verify)
install(TARGETS csef_verify EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

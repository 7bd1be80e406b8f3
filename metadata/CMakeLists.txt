# csef::metadata: the file-metadata schema between the bake and the file (attribute names next
# to the HDF5 schema of csef::formats): a baker::BakeJob's bakes to file images, and the
# definitions (CSEF, TSEF, model, RULA options) rebuilt from a file's attributes.
add_library(csef_metadata
  src/attributes.cpp
  src/csef_file.cpp
  src/tsef_file.cpp
  src/job_files.cpp
  src/file_check.cpp)
add_library(csef::metadata ALIAS csef_metadata)
set_target_properties(csef_metadata PROPERTIES EXPORT_NAME metadata OUTPUT_NAME csef_metadata)
target_include_directories(csef_metadata PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csef_metadata PUBLIC csef_formats csef_baker csef_fields csef_runtime)
csef_target_warnings(csef_metadata)
install(TARGETS csef_metadata EXPORT csefTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

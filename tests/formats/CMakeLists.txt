# tests for formats/ (see tests/CMakeLists.txt for csef_add_test)
csef_add_test(formats_tests
  SOURCES
    test_round_trip.cpp
    test_read_errors.cpp
    test_write_validation.cpp
    test_atomic_write.cpp
    test_interop.cpp
    test_sizes_and_grid.cpp
    test_support.cpp
    hdf5_edit.cpp
  LIBS csef::formats)
# The tests damage files on purpose with raw HDF5 calls (hdf5_edit.cpp), so they link HDF5
# themselves; csef::formats does not pass it on.
if(TARGET hdf5::hdf5)
  target_link_libraries(formats_tests PRIVATE hdf5::hdf5)
else()
  target_include_directories(formats_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(formats_tests PRIVATE ${HDF5_C_LIBRARIES})
endif()

# The public headers must compile without HDF5's include directory (Debian keeps hdf5.h in
# /usr/include/hdf5/serial, off the default path): HDF5 must stay private to csef::formats.
add_library(formats_public_headers_check OBJECT public_headers_check.cpp)
target_link_libraries(formats_public_headers_check PRIVATE csef::formats)
csef_target_warnings(formats_public_headers_check)
add_dependencies(formats_tests formats_public_headers_check)

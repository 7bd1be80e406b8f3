# A project outside csef that uses the installed package, as a controller would. It works
# against a full install and against a runtime-only one (.ci/runtime-only): the runtime is
# required, formats is used when it is installed.
cmake_minimum_required(VERSION 3.25)
project(csef_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(csef 0.1 REQUIRED COMPONENTS runtime OPTIONAL_COMPONENTS fields baker formats)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE csef::runtime)
target_compile_definitions(consumer PRIVATE CSEF_PACKAGE_VERSION="${csef_VERSION}")
if(csef_formats_FOUND)
  target_link_libraries(consumer PRIVATE csef::formats)
  target_compile_definitions(consumer PRIVATE CONSUMER_HAS_FORMATS=1)
endif()

# Every installed header, included by one translation unit that links only the installed
# components: each header's includes resolve inside the install (no internal header is
# missing) and none needs HDF5, OctoMap or Boost on the include path.
get_target_property(_include_dirs csef::runtime INTERFACE_INCLUDE_DIRECTORIES)
set(_source "")
foreach(_dir IN LISTS _include_dirs)
  file(GLOB_RECURSE _headers RELATIVE ${_dir} ${_dir}/csef/*.hpp)
  list(SORT _headers)
  foreach(_header IN LISTS _headers)
    string(APPEND _source "#include \"${_header}\"\n")
  endforeach()
endforeach()
file(CONFIGURE OUTPUT all_headers.cpp CONTENT "${_source}")
add_library(all_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
target_link_libraries(all_headers PRIVATE csef::runtime)
foreach(_component fields baker formats)
  if(csef_${_component}_FOUND)
    target_link_libraries(all_headers PRIVATE csef::${_component})
  endif()
endforeach()
add_dependencies(consumer all_headers)

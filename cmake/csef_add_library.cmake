# csef_add_library(<name> SOURCES src... [PUBLIC libs...] [PRIVATE libs...] [VERSIONED])
#
# One csef library, the same way for every part: the target csef_<name> (file
# libcsef_<name>.so) with the alias csef::<name> and the export name <name> (so consumers of
# the installed package write csef::<name>), its headers from <dir>/include (public, and
# installed: every *.hpp under it) and <dir>/src (private: internal headers), the project's
# warnings, and the install rules into the csefTargets export set. PUBLIC and PRIVATE are
# passed to target_link_libraries; VERSIONED adds VERSION/SOVERSION from project() (for the
# libraries with a stable ABI promise). <dir> is the calling CMakeLists.txt's folder. Further
# sources, link dependencies or install rules are added by the caller afterwards with the
# plain CMake commands on csef_<name>.
#
#   csef_add_library(planner SOURCES src/plan.cpp src/case1.cpp
#                    PUBLIC csef::fields csef::runtime PRIVATE ${CSEF_NLOPT_TARGET})
function(csef_add_library name)
  cmake_parse_arguments(ARG "VERSIONED" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "csef_add_library(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(target csef_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(csef::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  if(ARG_VERSIONED)
    set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  csef_target_warnings(${target})
  install(TARGETS ${target} EXPORT csefTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Only include/ is public; src/*.hpp are internal and never installed.
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endfunction()

# The Python module `csef` (docs/python.md): the extension csef._csef (pybind11, one source
# per bound area) and the pure-Python package around it. In the build tree the package is
# assembled in ${PROJECT_BINARY_DIR}/python/csef (PYTHONPATH=<build>/python); installed, it
# goes to <prefix>/${CSEF_PYTHON_INSTALL_DIR}/csef with an rpath to <prefix>/${CMAKE_INSTALL_LIBDIR}.
set(CSEF_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the csef package, relative to the prefix")

set(_pkg ${PROJECT_BINARY_DIR}/python/csef)
# NO_EXTRAS: no link-time optimisation (a slow serial LTO link for no measured gain; the
# batch loop is the runtime library's own code).
pybind11_add_module(csef_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/field.cpp
  src/bake.cpp
  src/rula.cpp
  src/planner.cpp
  src/study.cpp
  src/assess.cpp)
target_link_libraries(csef_python PRIVATE csef_study csef_config csef_metadata csef_planner csef_formats
                                          csef_baker csef_fields csef_runtime)
target_include_directories(csef_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
csef_target_warnings(csef_python)
file(RELATIVE_PATH _to_libs /${CSEF_PYTHON_INSTALL_DIR}/csef /${CMAKE_INSTALL_LIBDIR})
set_target_properties(csef_python PROPERTIES
  OUTPUT_NAME _csef
  LIBRARY_OUTPUT_DIRECTORY ${_pkg}
  INSTALL_RPATH "$ORIGIN/${_to_libs}")

# The pure-Python files, copied next to the extension on every build.
set(_py_sources __init__.py __init__.pyi _xarray.py rula.py rula.pyi planner.py planner.pyi study.py study.pyi
                py.typed)
set(_py_outputs "")
foreach(_f ${_py_sources})
  add_custom_command(OUTPUT ${_pkg}/${_f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/csef/${_f} ${_pkg}/${_f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/csef/${_f} VERBATIM)
  list(APPEND _py_outputs ${_pkg}/${_f})
endforeach()
add_custom_target(csef_python_package ALL DEPENDS ${_py_outputs})
add_dependencies(csef_python csef_python_package)

install(TARGETS csef_python LIBRARY DESTINATION ${CSEF_PYTHON_INSTALL_DIR}/csef)
list(TRANSFORM _py_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/csef/)
install(FILES ${_py_sources} DESTINATION ${CSEF_PYTHON_INSTALL_DIR}/csef)

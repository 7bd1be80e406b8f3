# The Python module's tests (pytest, Debian's python3-pytest) against the C++ results on the
# same files: `reference_sample` prints the C++ runtime's lookups at full precision (hex
# floats) and the tests require the module's to be identical.
add_executable(csef_py_reference reference_sample.cpp)
target_link_libraries(csef_py_reference PRIVATE csef_formats csef_runtime)
csef_target_warnings(csef_py_reference)

set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
         "CSEF_TOOL=$<TARGET_FILE:csef>"
         "CSEF_REFERENCE=$<TARGET_FILE:csef_py_reference>"
         "CSEF_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
         "CSEF_BUILD_DIR=${PROJECT_BINARY_DIR}"
         "CSEF_CMAKE=${CMAKE_COMMAND}")
foreach(_t field bake rula planner study assess example install hardening readers)
  add_test(NAME "python: test_${_t}.py"
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${_t}  # its own, for ctest -j
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.py)
  set_tests_properties("python: test_${_t}.py" PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 600)
endforeach()

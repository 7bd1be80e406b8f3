# cmake -P script: install BUILD_DIR into WORK_DIR/prefix, check that only public headers
# were installed, build the consumer (SOURCE_DIR) against the prefix, run it.
#   CSEF_ROOT      the csef source tree (public headers are <library>/include/csef/...)
#   CONSUMER_ARGS  extra arguments for configuring the consumer (a ;-list), e.g. the
#                  CMAKE_DISABLE_FIND_PACKAGE_* switches of .ci/runtime-only
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)

# Internal headers (any src/*.hpp) must never be installed: every installed header is one
# of a library's include/ headers, or the generated version header.
file(GLOB_RECURSE installed RELATIVE ${WORK_DIR}/prefix/include ${WORK_DIR}/prefix/include/*)
if(NOT installed)
  message(FATAL_ERROR "no headers installed under ${WORK_DIR}/prefix/include")
endif()
# The public include folders: the libraries', the configure step's (the model list,
# registered_models.hpp) and those of registered test models (CSEF_TEST_MODELS, tests/models).
set(roots "${BUILD_DIR}/generated/include")
foreach(library runtime fields baker formats config metadata verify motion planner robot sim study)
  list(APPEND roots "${CSEF_ROOT}/${library}/include")
endforeach()
file(GLOB model_roots LIST_DIRECTORIES true "${CSEF_ROOT}/tests/models/*/include")
list(APPEND roots ${model_roots})
foreach(header IN LISTS installed)
  set(public FALSE)
  foreach(root IN LISTS roots)
    if(EXISTS ${root}/${header})
      set(public TRUE)
    endif()
  endforeach()
  if(NOT public AND NOT header STREQUAL "csef/runtime/version.hpp")
    message(FATAL_ERROR "installed header ${header} is not a public header of csef")
  endif()
endforeach()
list(LENGTH installed count)
message(STATUS "${count} installed headers, all public")

run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix "-DCMAKE_CXX_FLAGS=${FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}" ${CONSUMER_ARGS})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${WORK_DIR}/field.h5)

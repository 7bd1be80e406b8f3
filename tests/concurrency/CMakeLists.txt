# The concurrency tests: the baker's OpenMP loops and the runtime's concurrent queries, in one
# executable that needs neither HDF5 nor the tool, so that the ThreadSanitizer build
# (.ci/tsan, clang with its instrumented libomp) builds only this.
find_package(Threads REQUIRED)
csef_add_test(concurrency_tests
  SOURCES test_baker_threads.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../runtime/test_concurrency.cpp
  LIBS csef::baker Threads::Threads)

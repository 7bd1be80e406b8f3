# tests for runtime/ (see tests/CMakeLists.txt for csef_add_test)
find_package(Threads REQUIRED)

csef_add_test(runtime_tests
  SOURCES
    test_create.cpp
    test_multilinear.cpp
    test_hermite.cpp
    test_bounds.cpp
    test_any_grid.cpp
    test_concurrency.cpp
  LIBS csef::runtime Threads::Threads)

# Replaces the global operator new/delete, so it must be an executable of its own.
csef_add_test(runtime_alloc_tests
  SOURCES test_alloc_free.cpp
  LIBS csef::runtime csef_alloc_counter)

# tests for runtime/ (see tests/CMakeLists.txt for csef_add_test)

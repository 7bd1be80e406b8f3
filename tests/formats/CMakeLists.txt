# tests for formats/ (see tests/CMakeLists.txt for csef_add_test)

# tests for baker/ (see tests/CMakeLists.txt for csef_add_test)

# tests for fields/ (see tests/CMakeLists.txt for csef_add_test)

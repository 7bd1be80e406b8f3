# tests for install/ (see tests/CMakeLists.txt for csef_add_test)

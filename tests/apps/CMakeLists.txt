# tests for apps/ (see tests/CMakeLists.txt for csef_add_test)

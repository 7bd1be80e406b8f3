# A project outside csef that uses the installed package, as a controller would.
cmake_minimum_required(VERSION 3.25)
project(csef_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(csef 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE csef::runtime csef::formats)

# csef_alloc_counter: replaces the global operator new/delete of the executable that links it
# with counting versions (alloc_counter.hpp: csef::test::AllocationCounter). An OBJECT
# library, so the replacement is always linked in (a static archive member would be pulled
# only if something referenced it). Link it into an executable of its own: the replacement
# is global.
add_library(csef_alloc_counter OBJECT alloc_counter.cpp)
target_include_directories(csef_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
csef_target_warnings(csef_alloc_counter)
# A test that counts allocations must see them: GCC (>= 10) otherwise removes a new/delete
# pair whose memory is unused (-fallocation-dce), and `delete new int` would count nothing.
target_compile_options(csef_alloc_counter INTERFACE
                       $<$<CXX_COMPILER_ID:GNU>:-fno-allocation-dce>)

# csef_test_support: the header-only helpers shared by the tests of several parts
# (planner_test_util.hpp: a CSEF sampled straight onto a runtime grid, for the planner's,
# robot's and simulation's tests). Its users link the parts the header needs themselves.
add_library(csef_test_support INTERFACE)
target_include_directories(csef_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

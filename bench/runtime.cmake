# runtime/ benchmarks (included by bench/CMakeLists.txt; see csef_add_bench there).
csef_add_bench(bench_lookup SOURCES bench_lookup.cpp LIBS csef::runtime)
# The same measurement with the query loops in a separate translation unit that also holds
# heavy code, compiled with no inlining budget left (GCC's growth limits at zero): what a
# controller's own build gives. The lookups must not get slower here (docs/runtime.md).
csef_add_bench(bench_lookup_heavy SOURCES bench_lookup.cpp lookup_heavy_tu.cpp LIBS csef::runtime)
target_compile_definitions(bench_lookup_heavy PRIVATE CSEF_BENCH_HEAVY_TU=1)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(lookup_heavy_tu.cpp PROPERTIES
    COMPILE_OPTIONS "--param=inline-unit-growth=0;--param=large-function-growth=0")
endif()

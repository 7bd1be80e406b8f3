# runtime/ benchmarks (included by bench/CMakeLists.txt; see csef_add_bench there).
csef_add_bench(bench_lookup SOURCES bench_lookup.cpp LIBS csef::runtime)

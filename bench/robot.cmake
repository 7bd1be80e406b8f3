# robot/ benchmarks (included by bench/CMakeLists.txt; see csef_add_bench there).
csef_add_bench(bench_controller SOURCES bench_controller.cpp LIBS csef::robot csef::baker)

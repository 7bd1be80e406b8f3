# planner/ benchmarks (included by bench/CMakeLists.txt; see csef_add_bench there).
csef_add_bench(bench_plan SOURCES bench_plan.cpp LIBS csef::planner csef::baker)

csef_add_bench(bench_tsef SOURCES bench_tsef.cpp LIBS csef::baker)

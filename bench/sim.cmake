csef_add_bench(bench_sim SOURCES bench_sim.cpp LIBS csef::sim csef::baker)

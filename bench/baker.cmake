# Baker benchmarks (included by bench/CMakeLists.txt).
csef_add_bench(bench_distance_transform SOURCES bench_distance_transform.cpp LIBS csef::baker)
csef_add_bench(bench_bake SOURCES bench_bake.cpp LIBS csef::baker)

# formats/ benchmarks (included by bench/CMakeLists.txt).
csef_add_bench(bench_quantize SOURCES bench_quantize.cpp LIBS csef::formats)

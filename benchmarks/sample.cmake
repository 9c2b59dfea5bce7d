# Sample generation (docs/performance.md, "Sample generation").
gouge_add_benchmark(bench_sample SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_sample.cpp LIBS gouge::core)

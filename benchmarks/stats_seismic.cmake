# Statistics: ETAS, Omori, b-values, conditional probabilities (docs/performance.md, "Statistics").
gouge_add_benchmark(bench_seismic SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_seismic.cpp LIBS gouge::stats)

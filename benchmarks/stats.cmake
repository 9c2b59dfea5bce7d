# Statistics: power-law fits and bootstrap (docs/performance.md, "Statistics").
gouge_add_benchmark(bench_powerlaw SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_powerlaw.cpp LIBS gouge::stats)

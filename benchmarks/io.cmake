# Output side: CSV row, progress check, checkpoint, VTK snapshot (docs/io.md, "Cost").
gouge_add_benchmark(bench_io SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_io.cpp LIBS gouge::experiment)

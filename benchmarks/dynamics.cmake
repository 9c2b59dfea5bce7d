# Dynamics: steps per second of the default simulation in steady shear (docs/performance.md, "Dynamics").
gouge_add_benchmark(bench_shear SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_shear.cpp LIBS gouge::core)

# Dynamics: steps per second of the default simulation in steady shear (docs/performance.md, "Dynamics").
gouge_add_benchmark(bench_shear SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_shear.cpp LIBS gouge::core)
# How often the step's contacts keep their overlap's structure from one step to the next, on
# bench_shear's steady states (docs/performance.md, "Approaches tried and rejected").
add_executable(overlap_coherence ${CMAKE_CURRENT_LIST_DIR}/overlap_coherence.cpp)
target_link_libraries(overlap_coherence PRIVATE gouge::core gouge_warnings)
target_compile_options(overlap_coherence PRIVATE -O3)

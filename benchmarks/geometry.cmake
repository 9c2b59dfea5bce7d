# Geometry kernel: overlap() against Boost.Geometry (docs/performance.md, "Geometry kernel").
gouge_add_benchmark(bench_overlap SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_overlap.cpp LIBS gouge::core)
# Boost.Geometry's overlay copies Eigen points that g++ cannot prove initialised (a false positive
# inside the oracle's headers, not in gouge's code).
target_compile_options(bench_overlap PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# Every field of overlap() for a fixed set of pairs, to check that a kernel change is bit-identical.
add_executable(overlap_dump ${CMAKE_CURRENT_LIST_DIR}/overlap_dump.cpp)
target_link_libraries(overlap_dump PRIVATE gouge::core gouge_warnings)
target_compile_options(overlap_dump PRIVATE -O3)

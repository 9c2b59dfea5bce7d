# Geometry kernel tests: polygon mass properties, and overlap() against Boost.Geometry and the
# analytic cases (two translation units, to keep the Catch2 build short).
gouge_add_test(test_geometry SOURCES test_polygon.cpp test_overlap.cpp LIBS gouge::core)
# Boost.Geometry's overlay copies Eigen points that g++ cannot prove initialised (a false positive
# inside the oracle's headers, not in gouge's code).
target_compile_options(test_geometry PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# libFuzzer target for overlap() (configure with the `fuzz` preset: clang, GOUGE_BUILD_FUZZERS=ON).
# The kernel's sources are compiled into the fuzzer itself so that they carry the coverage
# instrumentation and the sanitizers; run it with tests/fuzz/smoke.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GOUGE_BUILD_FUZZERS needs clang++ (libFuzzer); use `cmake --preset fuzz`")
endif()
add_executable(fuzz_overlap fuzz_overlap.cpp
  ${PROJECT_SOURCE_DIR}/lib/geometry/overlap.cpp ${PROJECT_SOURCE_DIR}/lib/geometry/polygon.cpp)
target_include_directories(fuzz_overlap PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_overlap PRIVATE Eigen3::Eigen fmt::fmt Boost::headers gouge_warnings)
target_compile_features(fuzz_overlap PRIVATE cxx_std_20)
target_compile_options(fuzz_overlap PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_overlap PRIVATE -fsanitize=fuzzer,address,undefined)

# libFuzzer targets (configure with the `fuzz` preset: clang, GOUGE_BUILD_FUZZERS=ON); run them
# with tests/fuzz/smoke. The code under test is compiled into each fuzzer itself so that it carries
# the coverage instrumentation and the sanitizers; the rest comes from the (uninstrumented) libraries.
#   fuzz_overlap     overlap() (both overloads) against Boost.Geometry and exact rational clipping
#   fuzz_config      gouge::experiment::parse_config on arbitrary text, with and without [law] keys
#   fuzz_sample      gouge::sample::read_sample on arbitrary bytes
#   fuzz_table       gouge::stats::read_table / read_column on arbitrary bytes
#   fuzz_checkpoint  io::BinaryReader + Simulation::serialize of a small simulation on arbitrary payloads
# Seeds: tests/fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GOUGE_BUILD_FUZZERS needs clang++ (libFuzzer); use `cmake --preset fuzz`")
endif()
find_package(tomlplusplus REQUIRED)

function(gouge_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
  target_link_libraries(${name} PRIVATE ${F_LIBS} Eigen3::Eigen fmt::fmt Boost::headers gouge_warnings)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

set(src ${PROJECT_SOURCE_DIR}/lib)
gouge_add_fuzzer(fuzz_overlap SOURCES fuzz_overlap.cpp ${src}/geometry/overlap.cpp ${src}/geometry/polygon.cpp)
gouge_add_fuzzer(fuzz_config SOURCES fuzz_config.cpp ${src}/experiment/config.cpp
                 LIBS gouge_core tomlplusplus::tomlplusplus)
gouge_add_fuzzer(fuzz_sample SOURCES fuzz_sample.cpp ${src}/sample/sample_io.cpp ${src}/geometry/overlap.cpp
                 ${src}/geometry/polygon.cpp LIBS gouge_core)
gouge_add_fuzzer(fuzz_table SOURCES fuzz_table.cpp ${src}/stats/table.cpp LIBS gouge_stats)
gouge_add_fuzzer(fuzz_checkpoint SOURCES fuzz_checkpoint.cpp ${src}/io/archive.cpp ${src}/neighbor/verlet_list.cpp
                 ${src}/geometry/overlap.cpp LIBS gouge_core)

find_package(benchmark REQUIRED)

# gouge_add_benchmark(NAME SOURCES... LIBS...): a Google Benchmark program (not run by CTest).
function(gouge_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark_main gouge_warnings ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -O3)
  target_compile_definitions(${name} PRIVATE GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB bench_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(list IN LISTS bench_lists)
  include(${list})
endforeach()

cmake_minimum_required(VERSION 3.22)
project(gouge VERSION 0.1.0
        DESCRIPTION "2D discrete-element simulation of sheared polygon gouge and avalanche statistics"
        LANGUAGES CXX)

# Options default to ON only when gouge is the top-level project (fmt/libigl style), so that
# add_subdirectory(gouge) users get just the libraries.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" GOUGE_TOP_LEVEL)
option(GOUGE_BUILD_TESTS "Build the Catch2 test suite" ${GOUGE_TOP_LEVEL})
option(GOUGE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${GOUGE_TOP_LEVEL})
option(GOUGE_BUILD_PROGRAMS "Build gouge-sample, gouge-shear, gouge-stats and the examples" ${GOUGE_TOP_LEVEL})
option(GOUGE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(GOUGE_WERROR "Treat warnings as errors" OFF)
option(GOUGE_INSTALL "Generate the install rules" ${GOUGE_TOP_LEVEL})
option(GOUGE_MPI "gouge-campaign's MPI executor, when CMake finds MPI (Debian: libopenmpi-dev)" ON)

if(GOUGE_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(GougeWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(fmt 9 REQUIRED)

add_subdirectory(lib)

if(GOUGE_BUILD_PROGRAMS)
  add_subdirectory(examples)
endif()

if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GOUGE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(GOUGE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(GOUGE_INSTALL)
  include(GougeInstall)
endif()

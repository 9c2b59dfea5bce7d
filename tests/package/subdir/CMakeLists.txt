# Built by .ci/run with gouge as a subdirectory: only the libraries are built, via ALIAS targets.
cmake_minimum_required(VERSION 3.22)
project(gouge_consumer_subdir LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
add_subdirectory(${GOUGE_SOURCE_DIR} gouge)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE gouge::core gouge::stats)

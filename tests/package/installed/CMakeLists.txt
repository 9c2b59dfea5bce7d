# Built by .ci/run against an installed gouge: find_package must find everything it needs.
cmake_minimum_required(VERSION 3.22)
project(gouge_consumer_installed LANGUAGES CXX)
find_package(gouge 0.1 CONFIG REQUIRED)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE gouge::core gouge::stats)

add_executable(campaign_consumer ../campaign_consumer.cpp)
target_link_libraries(campaign_consumer PRIVATE gouge::campaign)

# custom_contact_law: a user's program with its own contact law, a standalone CMake project.
#
# Out of the tree, against an installed gouge (docs/custom-law.md):
#   cmake -S examples/custom_contact_law -B build -DCMAKE_PREFIX_PATH=/opt/gouge && cmake --build build
# In the tree, examples/CMakeLists.txt adds it with add_subdirectory and gouge::experiment exists.
cmake_minimum_required(VERSION 3.22)
project(custom_contact_law CXX)

# An experiment runs ~30 times slower unoptimized: Release unless a build type is given.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET gouge::experiment)
  find_package(gouge CONFIG REQUIRED)
endif()

add_executable(custom_contact_law main.cpp)
target_compile_features(custom_contact_law PRIVATE cxx_std_20)
target_link_libraries(custom_contact_law PRIVATE gouge::experiment)

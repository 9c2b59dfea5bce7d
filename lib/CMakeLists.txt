# gouge::core — geometry, samples, contact, neighbour lists, integrators, boundaries, simulation, I/O.
# gouge::stats — avalanche statistics; links only the standard library, Eigen and fmt.
# gouge::experiment — the shear experiment as a library; links gouge::core and gouge::stats.
# gouge::campaign — grids of experiments and their executors; links gouge::experiment.
configure_file("${PROJECT_SOURCE_DIR}/cmake/version.hpp.in" "${PROJECT_BINARY_DIR}/include/gouge/version.hpp" @ONLY)

foreach(target IN ITEMS gouge_core gouge_stats gouge_experiment gouge_campaign)
  add_library(${target})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen fmt::fmt PRIVATE $<BUILD_INTERFACE:gouge_warnings>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()
set_target_properties(gouge_core PROPERTIES EXPORT_NAME core)
set_target_properties(gouge_stats PROPERTIES EXPORT_NAME stats)
set_target_properties(gouge_experiment PROPERTIES EXPORT_NAME experiment)
set_target_properties(gouge_campaign PROPERTIES EXPORT_NAME campaign)
find_package(Threads REQUIRED)
target_link_libraries(gouge_core PUBLIC Boost::headers Threads::Threads)
add_library(gouge::core ALIAS gouge_core)
add_library(gouge::stats ALIAS gouge_stats)
add_library(gouge::experiment ALIAS gouge_experiment)
add_library(gouge::campaign ALIAS gouge_campaign)

# Each module lists its own sources (target_sources) in its folder.
foreach(module IN ITEMS geometry sample neighbor io sim)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(stats)
add_subdirectory(experiment)
add_subdirectory(campaign)

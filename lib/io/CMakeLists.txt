find_package(tomlplusplus REQUIRED)

# The embedded default configuration: lib/io/default.toml compiled in as a string.
# CMAKE_CONFIGURE_DEPENDS: editing default.toml re-runs CMake, which regenerates the source.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/default.toml")
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/default.toml" GOUGE_DEFAULT_TOML)
configure_file(default_config.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp" @ONLY)

target_sources(gouge_core PRIVATE
  archive.cpp
  config.cpp
  csv.cpp
  files.cpp
  progress.cpp
  summary.cpp
  vtk.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp")
target_link_libraries(gouge_core PRIVATE tomlplusplus::tomlplusplus)

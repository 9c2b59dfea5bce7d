# gouge::experiment — the shear experiment as a library (configuration, run directory, driver,
# command line); links gouge::core and gouge::stats. TOML++ and CLI11 stay private.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
target_sources(gouge_experiment PRIVATE
  command_line.cpp
  config.cpp
  frame.cpp
  run_directory.cpp
  run_reader.cpp
  sample_file.cpp
  summary.cpp)
target_link_libraries(gouge_experiment PUBLIC gouge_core gouge_stats
                      PRIVATE tomlplusplus::tomlplusplus $<BUILD_INTERFACE:CLI11::CLI11>)

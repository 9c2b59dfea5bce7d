find_package(tomlplusplus REQUIRED)

target_sources(gouge_core PRIVATE
  archive.cpp
  config.cpp
  csv.cpp
  files.cpp
  progress.cpp
  summary.cpp
  vtk.cpp)
target_link_libraries(gouge_core PRIVATE tomlplusplus::tomlplusplus)

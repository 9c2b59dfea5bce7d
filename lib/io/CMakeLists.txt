target_sources(gouge_core PRIVATE
  archive.cpp
  csv.cpp
  files.cpp
  progress.cpp
  vtk.cpp
  vtk_read.cpp)

# gouge-shear: one shear experiment (DESIGN.md §2; docs/shear.md).
find_package(CLI11 CONFIG REQUIRED)
add_executable(gouge-shear main.cpp experiment.cpp frame.cpp)
target_link_libraries(gouge-shear PRIVATE gouge::core gouge::stats CLI11::CLI11 gouge_warnings)
if(GOUGE_INSTALL)
  install(TARGETS gouge-shear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

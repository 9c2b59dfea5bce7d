# gouge-shear: one shear experiment with the paper's law (DESIGN.md §2; docs/shear.md).
add_executable(gouge-shear main.cpp)
target_link_libraries(gouge-shear PRIVATE gouge::experiment gouge_warnings)
if(GOUGE_INSTALL)
  install(TARGETS gouge-shear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

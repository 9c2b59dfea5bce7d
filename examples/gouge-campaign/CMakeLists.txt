# gouge-campaign: a grid of shear experiments on a local process pool or MPI ranks (DESIGN.md §2;
# docs/campaign.md).
find_package(CLI11 CONFIG REQUIRED)
add_executable(gouge-campaign main.cpp)
target_link_libraries(gouge-campaign PRIVATE gouge::campaign CLI11::CLI11 gouge_warnings)
if(GOUGE_INSTALL)
  install(TARGETS gouge-campaign RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

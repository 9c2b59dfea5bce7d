# gouge-stats: one program, one subcommand registry; every cmd_*.cpp here adds subcommands.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB gouge_stats_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
add_executable(gouge-stats main.cpp command.cpp ${gouge_stats_commands})
target_link_libraries(gouge-stats PRIVATE gouge::stats gouge::experiment CLI11::CLI11 nlohmann_json::nlohmann_json gouge_warnings)
if(GOUGE_INSTALL)
  install(TARGETS gouge-stats RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# gouge-sample: generate a polygon sample (DESIGN.md §2), write it, print a JSON report.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(gouge-sample main.cpp)
target_link_libraries(gouge-sample PRIVATE gouge::core CLI11::CLI11 nlohmann_json::nlohmann_json gouge_warnings)
if(GOUGE_INSTALL)
  install(TARGETS gouge-sample RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# What the figure programs (examples/figNN_*/) share: the command line, the runs they read and the
# CSV tables they write (figure.hpp), and figures.py for their plot scripts. Not installed.
find_package(CLI11 CONFIG REQUIRED)
add_library(gouge_figures STATIC figure.cpp)
target_include_directories(gouge_figures PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gouge_figures PUBLIC gouge::experiment CLI11::CLI11 PRIVATE gouge_warnings)

# gouge_add_figure(NAME): the program NAME from NAME.cpp in the calling folder, linked to gouge_figures.
function(gouge_add_figure name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gouge_figures gouge_warnings)
endfunction()

# Command-line programs (installed) and example drivers (built, not installed).
# examples/figures first: the shared module of the figure programs, which defines gouge_add_figure().
add_subdirectory(figures)
file(GLOB program_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(list IN LISTS program_lists)
  get_filename_component(dir ${list} DIRECTORY)
  if(NOT dir STREQUAL "${CMAKE_CURRENT_SOURCE_DIR}/figures")
    add_subdirectory(${dir})
  endif()
endforeach()

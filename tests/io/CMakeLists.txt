find_package(nlohmann_json REQUIRED)

# Everything that writes files.
gouge_add_test(gouge_io_tests
  SOURCES test_output.cpp test_vtk_read.cpp
  LIBS gouge::experiment nlohmann_json::nlohmann_json)

# Writes sample VTK, CSV and .pvd files with known contents, for the Python checks below.
add_executable(gouge_io_fixture fixture.cpp)
target_link_libraries(gouge_io_fixture PRIVATE gouge::experiment gouge_warnings)

# The .vtp files load with VTK's own reader (Debian python3-vtk9) and hold the values written.
add_test(NAME io:vtk_reader
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_vtk.py"
          $<TARGET_FILE:gouge_io_fixture> "${CMAKE_CURRENT_BINARY_DIR}/vtk_check")
# scripts/plot_fig04.py renders a synthetic run and rejects missing or malformed input.
add_test(NAME io:plot_fig04
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_plot_fig04.py"
          $<TARGET_FILE:gouge_io_fixture> "${PROJECT_SOURCE_DIR}/scripts/plot_fig04.py"
          "${CMAKE_CURRENT_BINARY_DIR}/plot_check")
set_tests_properties(io:vtk_reader io:plot_fig04 PROPERTIES TIMEOUT 120)

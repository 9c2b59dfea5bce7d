# End-to-end tests of the programs (gouge-shear): they run the built executables.
if(TARGET gouge-shear)
  find_package(nlohmann_json REQUIRED)
  gouge_add_test(test_gouge_shear SOURCES test_gouge_shear.cpp LIBS gouge::experiment nlohmann_json::nlohmann_json COST 20)
  target_compile_definitions(test_gouge_shear PRIVATE GOUGE_SHEAR_EXE="$<TARGET_FILE:gouge-shear>")
  target_compile_definitions(test_gouge_shear PRIVATE GOUGE_SAMPLE_EXE="$<TARGET_FILE:gouge-sample>")
  add_dependencies(test_gouge_shear gouge-shear gouge-sample)
  # The .vtp snapshots of a short run load with VTK's own reader (Debian python3-vtk9).
  add_test(NAME programs:shear_vtk_reader
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_shear_vtk.py"
            $<TARGET_FILE:gouge-shear> "${CMAKE_CURRENT_BINARY_DIR}/vtk_check")
  set_tests_properties(programs:shear_vtk_reader PROPERTIES TIMEOUT 300)
endif()

# scripts/report, the generator of docs/reproduction.md, on a tiny campaign directory made from the
# fixture run of tests/figures (figures:run, the 8x8 run): test_report.sh checks a section per figure,
# that every referenced PNG exists, a deterministic page, the "not yet run" checks naming the
# campaign file's entry, and bad input (about 30 s of CPU).
foreach(program IN ITEMS gouge-shear fig05_avalanche fig06_energy_distribution fig08_aftershocks fig09_time_series
                         fig10_conditional fig12_stiffness)
  if(NOT TARGET ${program})
    return()
  endif()
endforeach()
add_test(NAME report:reproduction
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh" "${PROJECT_SOURCE_DIR}/scripts/report"
          "${PROJECT_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/../figures/run" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(report:reproduction PROPERTIES FIXTURES_REQUIRED figures_run TIMEOUT 300 COST 30)

# The figure commands (scripts/figure N, examples/figNN_*/) on one short run, made once by the
# fixture test figures:run: the default experiment on an 8x8 sample sheared 10x faster (1.25e-3
# 1/s, the running baseline over 40 s = the default's 0.05 of strain, runs above the threshold
# merged across gaps under 0.5 s, the loading transient to strain 0.05) to strain 0.3: 9 events
# and three kept pre-event snapshots in about 1 s of CPU (the default 16x16 experiment needs
# strain 0.2 and 34 s, 25 min under ASan, for as many). check_figures.py asserts on the numbers of each figure's CSV files and that
# a PNG is drawn, and that bad input writes nothing.
set(figure_programs fig05_avalanche fig06_energy_distribution fig08_aftershocks fig09_time_series
    fig10_conditional fig12_stiffness)
foreach(program IN LISTS figure_programs)
  if(NOT TARGET ${program})
    return()
  endif()
endforeach()
gouge_add_test(test_figures SOURCES test_figure.cpp LIBS gouge_figures)
if(NOT TARGET gouge-shear)
  return()
endif()
set(run_dir "${CMAKE_CURRENT_BINARY_DIR}/run")
add_test(NAME figures:run
  COMMAND $<TARGET_FILE:gouge-shear> --strain 0.3 --set sample.nx=8 --set sample.ny=8 --set run.shear_rate=1.25e-3
          --set events.baseline_window=40 --set events.transient_strain=0.05 --set events.min_quiet_gap=0.5
          --set output.snapshot_every=0
          --force --out "${run_dir}")
set_tests_properties(figures:run PROPERTIES FIXTURES_SETUP figures_run TIMEOUT 600 COST 10)
foreach(figure IN ITEMS 05 06 07 08 09 10 11 12 bad_input)
  string(REGEX REPLACE "^0" "" number "${figure}")
  set(name figures:fig${figure})
  if(figure STREQUAL "bad_input")
    set(number bad)
    set(name figures:bad_input)
  endif()
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py" ${number}
            "${PROJECT_SOURCE_DIR}/scripts/figure" "${PROJECT_BINARY_DIR}" "${run_dir}"
            "${CMAKE_CURRENT_BINARY_DIR}/${figure}")
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED figures_run TIMEOUT 120)
endforeach()

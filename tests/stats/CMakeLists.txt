# gouge::stats tests. Block 1: stats-powerlaw (input, random, avalanches, binning, power laws,
# gouge-stats powerlaw). Block 2 (below): stats-seismic.
gouge_add_test(stats_table SOURCES test_table.cpp LIBS gouge::stats)
gouge_add_test(stats_powerlaw SOURCES test_powerlaw.cpp LIBS gouge::stats)
gouge_add_test(stats_avalanche SOURCES test_avalanche.cpp LIBS gouge::stats)
gouge_add_test(stats_running SOURCES test_running.cpp LIBS gouge::stats)
if(TARGET gouge-stats)
  # Program tests run the built gouge-stats; the path comes in as GOUGE_STATS_PROGRAM.
  find_package(nlohmann_json REQUIRED)
  gouge_add_test(stats_program_powerlaw SOURCES test_program_powerlaw.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(stats_program_powerlaw gouge-stats)
  target_compile_definitions(stats_program_powerlaw PRIVATE GOUGE_STATS_PROGRAM="$<TARGET_FILE:gouge-stats>")
endif()

# ---- stats-seismic tests below this line ----
gouge_add_test(stats_bvalue SOURCES test_bvalue.cpp LIBS gouge::stats)
gouge_add_test(stats_omori SOURCES test_omori.cpp LIBS gouge::stats)
if(TARGET gouge-stats)
  find_package(nlohmann_json REQUIRED)
  gouge_add_test(stats_program_seismic SOURCES test_program_seismic.cpp LIBS gouge::stats nlohmann_json::nlohmann_json)
  add_dependencies(stats_program_seismic gouge-stats)
  target_compile_definitions(stats_program_seismic PRIVATE GOUGE_STATS_PROGRAM="$<TARGET_FILE:gouge-stats>")
endif()

# gouge::stats tests. Block 1: stats-powerlaw (input, random, avalanches, binning, power laws,
# gouge-stats powerlaw). Block 2 (below): stats-seismic.
gouge_add_test(stats_table SOURCES test_table.cpp LIBS gouge::stats)
gouge_add_test(stats_powerlaw SOURCES test_powerlaw.cpp LIBS gouge::stats)
gouge_add_test(stats_avalanche SOURCES test_avalanche.cpp LIBS gouge::stats)

# ---- stats-seismic tests below this line ----
gouge_add_test(stats_bvalue SOURCES test_bvalue.cpp LIBS gouge::stats)
gouge_add_test(stats_omori SOURCES test_omori.cpp LIBS gouge::stats)

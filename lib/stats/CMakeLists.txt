# gouge::stats sources. stats-powerlaw: input, random, avalanches, binning, power laws.
target_sources(gouge_stats PRIVATE table.cpp special.cpp powerlaw.cpp compare.cpp avalanche.cpp running.cpp binning.cpp)

# ---- stats-seismic sources below this line (target_sources(gouge_stats PRIVATE ...)) ----
target_sources(gouge_stats PRIVATE bvalue.cpp optimize.cpp omori.cpp etas.cpp aftershocks.cpp conditional.cpp)

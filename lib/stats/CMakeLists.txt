target_sources(gouge_stats PRIVATE version.cpp)

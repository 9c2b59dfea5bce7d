target_sources(gouge_core PRIVATE polygon.cpp overlap.cpp)

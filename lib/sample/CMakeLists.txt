target_sources(gouge_core PRIVATE generate.cpp sample_io.cpp svg.cpp)

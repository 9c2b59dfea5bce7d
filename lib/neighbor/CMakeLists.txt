target_sources(gouge_core PRIVATE verlet_list.cpp)

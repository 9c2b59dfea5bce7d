target_sources(gouge_core PRIVATE simulation.cpp thread_pool.cpp)

gouge_add_test(test_sim SOURCES test_simulation.cpp LIBS gouge::core)

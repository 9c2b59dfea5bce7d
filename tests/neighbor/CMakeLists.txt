gouge_add_test(test_neighbor SOURCES test_verlet_list.cpp LIBS gouge::core)

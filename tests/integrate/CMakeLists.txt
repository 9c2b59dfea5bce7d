gouge_add_test(test_integrate SOURCES test_integrators.cpp LIBS gouge::core)

gouge_add_test(test_boundary SOURCES test_shear_cell.cpp LIBS gouge::core)

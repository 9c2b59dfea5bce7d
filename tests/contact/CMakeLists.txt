gouge_add_test(test_contact SOURCES test_contact.cpp LIBS gouge::core)
gouge_add_test(test_check_law SOURCES test_check_law.cpp LIBS gouge::core)

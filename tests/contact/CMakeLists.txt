gouge_add_test(test_contact SOURCES test_contact.cpp LIBS gouge::core)

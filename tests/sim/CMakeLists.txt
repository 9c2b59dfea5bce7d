gouge_add_test(test_sim SOURCES test_simulation.cpp LIBS gouge::core)
gouge_add_test(test_checkpoint_validation SOURCES test_checkpoint_validation.cpp LIBS gouge::core)
gouge_add_test(test_thread_pool SOURCES test_thread_pool.cpp LIBS gouge::core)

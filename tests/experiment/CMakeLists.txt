# The experiment module: configuration, run directory, columns, summary.
gouge_add_test(test_experiment SOURCES test_config.cpp LIBS gouge::experiment)

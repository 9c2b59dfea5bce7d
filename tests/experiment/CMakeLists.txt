# The experiment module: configuration, run directory, columns, summary.
find_package(nlohmann_json REQUIRED)
gouge_add_test(test_experiment SOURCES test_config.cpp test_run_directory.cpp test_run_reader.cpp test_sample_file.cpp LIBS gouge::experiment nlohmann_json::nlohmann_json)
gouge_add_test(test_values SOURCES test_values.cpp LIBS gouge::experiment)

find_package(nlohmann_json 3 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_experiments_tests
  SOURCES
    avoidance_experiment_test.cpp
    servo_experiment_test.cpp
    spherical_experiment_test.cpp
  LIBS vsnav::experiments nlohmann_json::nlohmann_json)

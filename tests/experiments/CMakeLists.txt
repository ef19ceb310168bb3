vsnav_add_test_executable(vsnav_experiments_tests
  SOURCES
    avoidance_experiment_test.cpp
    servo_experiment_test.cpp
    mission_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_experiments_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

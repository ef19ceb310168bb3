vsnav_add_test_executable(vsnav_experiments_tests
  SOURCES
    avoidance_experiment_test.cpp
    servo_experiment_test.cpp
    mission_test.cpp
  LIBS vsnav::experiments)

# The batch's plan (suite files, shards) and its summary (medians, merge), on made-up metrics.
vsnav_add_test_executable(vsnav_batch_tests
  SOURCES
    batch_plan_test.cpp
    batch_summary_test.cpp
    setting_overrides_test.cpp
    batch_runner_test.cpp
  LIBS vsnav::experiments yaml-cpp)

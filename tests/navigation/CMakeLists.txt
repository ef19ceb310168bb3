vsnav_add_test_executable(vsnav_navigation_tests
  SOURCES
    navigator_config_test.cpp
    behavior_machine_test.cpp
    motion_estimate_test.cpp
    target_memory_test.cpp
    navigator_test.cpp
    spherical_goal_task_test.cpp
  LIBS vsnav::navigation vsnav::sim)

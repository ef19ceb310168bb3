vsnav_add_test_executable(vsnav_navigation_tests
  SOURCES
    navigator_config_test.cpp
    behavior_machine_test.cpp
    motion_estimate_test.cpp
    target_memory_test.cpp
    plane_distance_estimator_test.cpp
    navigator_test.cpp
    spherical_goal_task_test.cpp
    laser_watchdog_test.cpp
    goal_task_test.cpp
    straight_line_rule_test.cpp
    avoidance_task_test.cpp
    behavior_command_test.cpp
    safety_guard_test.cpp
    seen_motion_test.cpp
  LIBS vsnav::navigation vsnav::sim)

vsnav_add_test_executable(vsnav_control_tests
  SOURCES
    unicycle_test.cpp
    robot_camera_jacobian_test.cpp
    path_following_test.cpp
    waypoint_following_test.cpp
    final_approach_test.cpp
    obstacle_envelope_test.cpp
    avoidance_blending_test.cpp
    motion_prediction_test.cpp
    potential_field_test.cpp
    heading_controller_test.cpp
    interaction_matrix_test.cpp
    servo_law_test.cpp
    spherical_features_test.cpp
    symmetric_features_test.cpp
    spherical_switching_test.cpp
  LIBS vsnav::control)

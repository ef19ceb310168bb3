vsnav_add_test_executable(vsnav_laser_tests
  SOURCES
    laser_scan_test.cpp
    frozen_scan_detector_test.cpp
    point_groups_test.cpp
    isolated_point_filter_test.cpp
    segmentation_test.cpp
    segment_merging_test.cpp
    polygonal_chain_test.cpp
    convex_chain_test.cpp
    obstacle_model_test.cpp
    obstacle_boundary_test.cpp
    collision_prediction_test.cpp
    local_obstacle_memory_test.cpp
    scan_file_test.cpp
    laser_parameters_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS vsnav::laser)

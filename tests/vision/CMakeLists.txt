vsnav_add_test_executable(vsnav_vision_tests
  SOURCES
    homography_fit_test.cpp
    robust_homography_test.cpp
    esm_tracker_test.cpp
    reference_esm_tracker.cpp
    feature_extractor_test.cpp
    brief_test.cpp
    surf_test.cpp
    freak_test.cpp
    synthetic_views_test.cpp
    feature_matcher_test.cpp
    far_poster_search_test.cpp
    landmark_detector_test.cpp
    landmark_tracker_test.cpp
    homography_accuracy_test.cpp
  LIBS vsnav::vision)

# Stereo visual odometry and the tracker on rendered views: their own executable, since the tests on rendered
# images need the simulator and the allocation test the counting operator new.
vsnav_add_test_executable(vsnav_stereo_tests
  SOURCES
    landmark_tracker_rendered_test.cpp
    stereo_rig_test.cpp
    stereo_matching_test.cpp
    stereo_motion_test.cpp
    subpixel_refinement_test.cpp
    stereo_odometry_test.cpp
    "${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp"
  LIBS vsnav::vision vsnav::sim)

# The detector on posters rendered by the simulator (far away, next to another poster): needs vsnav::sim.
vsnav_add_test_executable(vsnav_detection_range_tests
  SOURCES
    landmark_detector_range_test.cpp
  LIBS vsnav::vision vsnav::sim)

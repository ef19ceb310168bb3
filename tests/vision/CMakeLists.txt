vsnav_add_test_executable(vsnav_vision_tests
  SOURCES
    homography_fit_test.cpp
    robust_homography_test.cpp
    esm_tracker_test.cpp
    feature_extractor_test.cpp
    brief_test.cpp
    surf_test.cpp
    freak_test.cpp
    synthetic_views_test.cpp
    feature_matcher_test.cpp
    landmark_detector_test.cpp
    landmark_tracker_test.cpp
    homography_accuracy_test.cpp
  LIBS vsnav::vision)

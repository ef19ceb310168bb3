vsnav_add_test_executable(vsnav_vision_tests
  SOURCES
    homography_fit_test.cpp
    robust_homography_test.cpp
    esm_tracker_test.cpp
  LIBS vsnav::vision)

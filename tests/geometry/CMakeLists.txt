# OpenCV is the independent oracle for the homography decomposition (THESIS §2); the module itself does
# not use it.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)

vsnav_add_test_executable(vsnav_geometry_tests
  SOURCES
    angle_test.cpp
    pose2_test.cpp
    se3_test.cpp
    pinhole_camera_test.cpp
    spherical_camera_test.cpp
    homography_test.cpp
    cubic_bspline_test.cpp
    path_error_test.cpp
    polyline_test.cpp
    unicycle_velocity_test.cpp
  LIBS vsnav::geometry opencv_core opencv_calib3d)

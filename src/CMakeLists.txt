# The umbrella target: everything vsnav has, for users who do not pick modules one by one.
add_library(vsnav INTERFACE)
add_library(vsnav::vsnav ALIAS vsnav)
install(TARGETS vsnav EXPORT vsnavTargets)

# Modules, lowest first (DESIGN.md). DEPENDS may only name modules above the one being added.
vsnav_add_module(geometry
  SOURCES
    geometry/angle.cpp
    geometry/pose2.cpp
    geometry/se3.cpp
    geometry/pinhole_camera.cpp
    geometry/spherical_camera.cpp
    geometry/homography.cpp
    geometry/cubic_bspline.cpp
    geometry/path_error.cpp
    geometry/polyline.cpp
  PUBLIC_LIBS Eigen3::Eigen)

# OpenCV: images (cv::Mat, 8-bit grey at the module's boundaries), features, matching, pyramids.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d flann calib3d imgcodecs videoio)
vsnav_add_module(vision
  SOURCES
    vision/homography_fit.cpp
    vision/robust_homography.cpp
    vision/poster_quad.cpp
    vision/esm_tracker.cpp
    vision/feature_extractor.cpp
    vision/brief.cpp
    vision/surf.cpp
    vision/freak.cpp
    vision/feature_matcher.cpp
    vision/landmark_detector.cpp
    vision/landmark_tracker.cpp
    vision/image_io.cpp
    vision/image_pair_homography.cpp
    vision/synthetic_views.cpp
  DEPENDS geometry
  PUBLIC_LIBS opencv_core opencv_imgproc opencv_features2d opencv_flann opencv_calib3d opencv_imgcodecs
              opencv_videoio)

# Cairo has no CMake package; pkg-config finds it (the installed package config does the same).
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)

vsnav_add_module(report
  SOURCES
    report/plot.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::Cairo)

vsnav_add_module(experiments
  SOURCES
    experiments/features_eval.cpp
  DEPENDS geometry vision report)

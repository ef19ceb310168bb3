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

vsnav_add_module(control
  SOURCES
    control/unicycle.cpp
    control/robot_camera_jacobian.cpp
    control/path_following.cpp
    control/obstacle_envelope.cpp
    control/avoidance_blending.cpp
    control/potential_field.cpp
    control/heading_controller.cpp
    control/interaction_matrix.cpp
    control/servo_law.cpp
    control/image_based_servo.cpp
    control/pose_based_servo.cpp
    control/hybrid_servo.cpp
    control/spherical_servo.cpp
    control/goal_reaching.cpp
  DEPENDS geometry)

# Cairo has no CMake package; pkg-config finds it (the installed package config does the same).
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)

vsnav_add_module(report
  SOURCES
    report/plot.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::Cairo)

find_package(nlohmann_json 3 REQUIRED CONFIG)

vsnav_add_module(experiments
  SOURCES
    experiments/experiment.cpp
    experiments/avoidance_simulation.cpp
    experiments/avoidance_experiment.cpp
    experiments/point_homography.cpp
    experiments/servo_simulation.cpp
    experiments/servo_experiment.cpp
  DEPENDS geometry control report
  PRIVATE_LIBS nlohmann_json::nlohmann_json)

# The umbrella target: everything vsnav has, for users who do not pick modules one by one.
add_library(vsnav INTERFACE)
add_library(vsnav::vsnav ALIAS vsnav)
install(TARGETS vsnav EXPORT vsnavTargets)

# Modules, lowest first (DESIGN.md). DEPENDS may only name modules above the one being added.
vsnav_add_module(geometry
  SOURCES
    geometry/angle.cpp
    geometry/pose2.cpp
    geometry/unicycle_velocity.cpp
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
    vision/vision_parameters.cpp
    vision/robust_homography.cpp
    vision/poster_quad.cpp
    vision/esm_tracker.cpp
    vision/feature_extractor.cpp
    vision/brief.cpp
    vision/surf.cpp
    vision/freak.cpp
    vision/feature_matcher.cpp
    vision/far_poster_search.cpp
    vision/landmark_detector.cpp
    vision/landmark_tracker.cpp
    vision/image_io.cpp
    vision/image_pair_homography.cpp
    vision/homography_accuracy.cpp
    vision/synthetic_views.cpp
    vision/stereo_rig.cpp
    vision/stereo_matching.cpp
    vision/subpixel_refinement.cpp
    vision/stereo_motion.cpp
    vision/stereo_odometry.cpp
  DEPENDS geometry
  PUBLIC_LIBS opencv_core opencv_imgproc opencv_features2d opencv_flann opencv_calib3d opencv_imgcodecs
              opencv_videoio)

find_package(yaml-cpp 0.6 REQUIRED)
vsnav_add_module(laser
  SOURCES
    laser/laser_scan.cpp
    laser/frozen_scan_detector.cpp
    laser/isolated_point_filter.cpp
    laser/segmentation.cpp
    laser/segment_merging.cpp
    laser/polygonal_chain.cpp
    laser/convex_chain.cpp
    laser/laser_parameters.cpp
    laser/obstacle_model.cpp
    laser/obstacle_boundary.cpp
    laser/collision_prediction.cpp
    laser/local_obstacle_memory.cpp
    laser/seen_space.cpp
    laser/scan_file.cpp
    laser/constant_velocity_filter.cpp
    laser/obstacle_tracker.cpp
  DEPENDS geometry
  PRIVATE_LIBS yaml-cpp)

vsnav_add_module(control
  SOURCES
    control/unicycle.cpp
    control/robot_camera_jacobian.cpp
    control/path_following.cpp
    control/waypoint_following.cpp
    control/obstacle_envelope.cpp
    control/avoidance_blending.cpp
    control/motion_prediction.cpp
    control/potential_field.cpp
    control/heading_controller.cpp
    control/interaction_matrix.cpp
    control/servo_law.cpp
    control/image_based_servo.cpp
    control/pose_based_servo.cpp
    control/hybrid_servo.cpp
    control/spherical_features.cpp
    control/symmetric_features.cpp
    control/spherical_servo.cpp
    control/spherical_switching.cpp
    control/goal_reaching.cpp
    control/control_parameters.cpp
    control/final_approach.cpp
  DEPENDS geometry)

# The robot's brain: perception, estimation, behaviours and motion joined (THESIS §7). yaml-cpp reads the
# navigator's configuration.
vsnav_add_module(navigation
  SOURCES
    navigation/tick_report.cpp
    navigation/mission_target.cpp
    navigation/route.cpp
    navigation/route_folder.cpp
    navigation/route_progress.cpp
    navigation/route_teacher.cpp
    navigation/motion_estimate.cpp
    navigation/plane_distance_estimator.cpp
    navigation/target_memory.cpp
    navigation/behavior_machine.cpp
    navigation/navigator_config.cpp
    navigation/navigation_parameters.cpp
    navigation/navigation_method.cpp
    navigation/spherical_goal_task.cpp
    navigation/sensor_frame.cpp
    navigation/laser_watchdog.cpp
    navigation/obstacle_sensing.cpp
    navigation/contact_prediction.cpp
    navigation/target_sensing.cpp
    navigation/goal_task.cpp
    navigation/straight_line_rule.cpp
    navigation/margin_slide.cpp
    navigation/narrow_passage.cpp
    navigation/avoidance_task.cpp
    navigation/behavior_command.cpp
    navigation/seen_motion.cpp
    navigation/clearance_margin.cpp
    navigation/safety_guard.cpp
    navigation/navigator.cpp
    navigation/walker_evasion.cpp
    navigation/goal_occupancy.cpp
    navigation/plane_normal_vote.cpp
  DEPENDS geometry vision laser control
  PRIVATE_LIBS yaml-cpp)

# The simulator knows only geometry (DESIGN.md): OpenCV for its images, yaml-cpp for scenario files.
vsnav_add_module(sim
  SOURCES
    sim/world.cpp
    sim/ray_intersection.cpp
    sim/laser_simulator.cpp
    sim/unicycle_motion.cpp
    sim/odometry_model.cpp
    sim/procedural_texture.cpp
    sim/scene_shading.cpp
    sim/camera_renderer.cpp
    sim/pixel_noise.cpp
    sim/yaml_fields.cpp
    sim/scenario.cpp
    sim/scenario_writer.cpp
    sim/faults.cpp
    sim/ground_truth.cpp
    sim/scenario_generator.cpp
    sim/indoor_scenarios.cpp
    sim/route_scenarios.cpp
    sim/shortest_path.cpp
    sim/simulation.cpp
    sim/walker.cpp
    sim/people_scenarios.cpp
    sim/pedestrians.cpp
  DEPENDS geometry
  PUBLIC_LIBS opencv_core
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs yaml-cpp)

find_package(nlohmann_json 3 REQUIRED CONFIG)

# Cairo has no CMake package; pkg-config finds it (the installed package config does the same).
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)

vsnav_add_module(report
  SOURCES
    report/plot.cpp
    report/laser_plot.cpp
    report/world_plot.cpp
    report/mission_record.cpp
    report/mission_metrics.cpp
    report/route_metrics.cpp
    report/trajectory_csv.cpp
    report/mission_plot.cpp
    report/mission_video.cpp
    report/mission_report.cpp
    report/replay_metrics.cpp
    report/replay_report.cpp
  DEPENDS laser sim
  PUBLIC_LIBS Eigen3::Eigen opencv_core opencv_videoio
  PRIVATE_LIBS PkgConfig::Cairo opencv_imgproc nlohmann_json::nlohmann_json)

vsnav_add_module(experiments
  SOURCES
    experiments/features_eval.cpp
    experiments/experiment.cpp
    experiments/avoidance_simulation.cpp
    experiments/avoidance_experiment.cpp
    experiments/servo_simulation.cpp
    experiments/servo_experiment.cpp
    experiments/mission.cpp
    experiments/route_teaching.cpp
    experiments/batch_plan.cpp
    experiments/batch_summary.cpp
    experiments/setting_overrides.cpp
    experiments/batch_runner.cpp
    experiments/batch_store.cpp
    experiments/mission_setup.cpp
    experiments/mission_recorder.cpp
    experiments/spherical_simulation.cpp
    experiments/spherical_measures.cpp
    experiments/spherical_case_report.cpp
    experiments/spherical_appendix_c_experiment.cpp
    experiments/spherical_laws_experiment.cpp
    experiments/spherical_switching_experiment.cpp
  DEPENDS geometry vision laser control navigation sim report
  PRIVATE_LIBS nlohmann_json::nlohmann_json yaml-cpp)

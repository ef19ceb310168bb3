find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)

vsnav_add_test_executable(vsnav_sim_tests
  SOURCES
    ray_intersection_test.cpp
    camera_renderer_test.cpp
    camera_renderer_equivalence_test.cpp
    pixel_noise_test.cpp
    reference_renderer.cpp
    laser_simulator_test.cpp
    unicycle_motion_test.cpp
    odometry_model_test.cpp
    scenario_test.cpp
    scenario_generator_test.cpp
    indoor_scenarios_test.cpp
    route_scenarios_test.cpp
    simulation_test.cpp
    faults_test.cpp
    scenario_files_test.cpp
    shortest_path_test.cpp
    world_test.cpp
    walker_test.cpp
    walking_people_test.cpp
    people_scenarios_test.cpp
    pedestrians_test.cpp
  LIBS vsnav::sim opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d)
target_compile_definitions(vsnav_sim_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

find_package(nlohmann_json 3 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_experiments_tests
  SOURCES
    avoidance_experiment_test.cpp
    servo_experiment_test.cpp
    mission_test.cpp
    docking_mission_test.cpp
    mission_route_test.cpp
    spherical_experiment_test.cpp
    walker_tracking_test.cpp
  LIBS vsnav::experiments nlohmann_json::nlohmann_json)

# The thesis experiment with stereo visual odometry (a full mission rendering two cameras: its own executable).
vsnav_add_test_executable(vsnav_stereo_mission_tests
  SOURCES
    stereo_mission_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_stereo_mission_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

# The batch's plan (suite files, shards) and its summary (medians, merge), on made-up metrics.
vsnav_add_test_executable(vsnav_batch_tests
  SOURCES
    batch_plan_test.cpp
    batch_summary_test.cpp
    setting_overrides_test.cpp
    batch_runner_test.cpp
  LIBS vsnav::experiments yaml-cpp)

# What vsnav run builds before a mission (scenario, settings, configuration) and records of it (a short real
# mission; camera.mp4 read back with OpenCV).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
vsnav_add_test_executable(vsnav_mission_run_tests
  SOURCES
    mission_setup_test.cpp
    mission_recorder_test.cpp
  LIBS vsnav::experiments opencv_core opencv_imgproc opencv_videoio)
target_compile_definitions(vsnav_mission_run_tests PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
target_compile_definitions(vsnav_experiments_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

# Issue #21: the narrow corridor and the doorway, closed loop with three noise seeds each (six missions).
vsnav_add_test_executable(vsnav_indoor_mission_tests
  SOURCES indoor_mission_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_indoor_mission_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\""
                           "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")

# Issue #22: a short route of two key views through a door, closed loop with three noise seeds.
vsnav_add_test_executable(vsnav_route_mission_tests
  SOURCES route_mission_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_route_mission_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\""
                           "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")

# Issue #8 item 3: the navigator on perspective and on spherical features where the virtual target passes
# behind the camera (scenarios/target_behind_camera.yaml, two closed-loop missions).
vsnav_add_test_executable(vsnav_spherical_navigation_tests
  SOURCES spherical_navigation_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_spherical_navigation_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

# Issue #10 item 4: the same mission alone and on two batch threads writes the same trajectory.csv.
vsnav_add_test_executable(vsnav_determinism_tests
  SOURCES determinism_test.cpp
  LIBS vsnav::experiments opencv_core)
target_compile_definitions(vsnav_determinism_tests PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")

# Issue #10 item 2: short missions under each class of sensor fault, and the stale-laser one-tick rule.
vsnav_add_test_executable(vsnav_fault_mission_tests
  SOURCES faults_mission_test.cpp
  LIBS vsnav::experiments)

# Issue #22 item 3: teaching the route scenarios in the simulator, then repeating what was taught.
vsnav_add_test_executable(vsnav_route_teaching_tests
  SOURCES route_teaching_test.cpp
  LIBS vsnav::experiments)
target_compile_definitions(vsnav_route_teaching_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)

# vsnav_add_cli_test_executable(NAME SOURCES ... LIBS ...): tests that run the built `vsnav` binary as a
# user would (tests/support/run_vsnav.hpp). One executable per command group, so that each builds apart.
function(vsnav_add_cli_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  vsnav_add_test_executable(${name} SOURCES ${arg_SOURCES} LIBS ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
  add_dependencies(${name} vsnav_cli)
  # At least C++17 (std::filesystem) for a CLI test that links no vsnav module (which would bring C++20): clang 14
  # defaults to C++14 (the fuzz preset builds these tests with clang), gcc 12 to C++17. Not C++20 here: gcc 12
  # warns falsely (-Wrestrict) on "literal" + std::string in these files when compiling them as C++20.
  target_compile_features(${name} PRIVATE cxx_std_17)
endfunction()

vsnav_add_cli_test_executable(vsnav_cli_tests
  SOURCES cli_test.cpp
  LIBS vsnav::geometry)
# homography, track, features-eval: the tests write their images with OpenCV.
vsnav_add_cli_test_executable(vsnav_vision_cli_tests
  SOURCES vision_cli_test.cpp
  LIBS vsnav::vision nlohmann_json::nlohmann_json)
vsnav_add_cli_test_executable(vsnav_laser_cli_tests
  SOURCES laser_cli_test.cpp
  LIBS vsnav::laser nlohmann_json::nlohmann_json)
vsnav_add_cli_test_executable(vsnav_experiment_cli_tests
  SOURCES experiment_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
vsnav_add_cli_test_executable(vsnav_world_cli_tests
  SOURCES world_cli_test.cpp
  LIBS opencv_core opencv_imgcodecs)
# vsnav run and vsnav batch on short missions (tests/data).
vsnav_add_cli_test_executable(vsnav_run_cli_tests
  SOURCES run_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json opencv_core opencv_videoio)
# vsnav batch, its shards run by GNU parallel (batch_parallel_cli_test.cpp: the recipe of docs/experiments.md), and
# scripts/compare-trajectories.sh, which compares two builds' batches (compare_trajectories_cli_test.cpp).
vsnav_add_cli_test_executable(vsnav_batch_cli_tests
  SOURCES batch_cli_test.cpp batch_parallel_cli_test.cpp compare_trajectories_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_batch_cli_tests PRIVATE "VSNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# vsnav config, and the docs' parameter tables it generates.
vsnav_add_cli_test_executable(vsnav_config_cli_tests
  SOURCES config_cli_test.cpp)
target_compile_definitions(vsnav_config_cli_tests PRIVATE "VSNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# vsnav run with stereo visual odometry (motion: stereo).
vsnav_add_cli_test_executable(vsnav_stereo_cli_tests
  SOURCES stereo_run_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# Nothing lost (issue #10 item 3): vsnav run and vsnav batch stopped by signals, batch --resume.
vsnav_add_cli_test_executable(vsnav_interruption_cli_tests
  SOURCES interruption_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# vsnav batch --set: every run changed the same way, checked up front, recorded.
vsnav_add_cli_test_executable(vsnav_batch_settings_cli_tests
  SOURCES batch_settings_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
foreach(target vsnav_run_cli_tests vsnav_batch_cli_tests vsnav_batch_settings_cli_tests vsnav_stereo_cli_tests
               vsnav_interruption_cli_tests)
  target_compile_definitions(${target} PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
endforeach()
vsnav_add_cli_test_executable(vsnav_spherical_cli_tests
  SOURCES spherical_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# vsnav run with spherical features (issue #8 item 3): messages on bad settings of scenarios/target_behind_camera.yaml.
vsnav_add_cli_test_executable(vsnav_spherical_run_cli_tests
  SOURCES spherical_run_cli_test.cpp)
target_compile_definitions(vsnav_spherical_run_cli_tests PRIVATE "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")
# vsnav run --bag and vsnav replay (ROS bags, docs/ros.md); without ROS they must fail with exit 2.
vsnav_add_cli_test_executable(vsnav_bag_cli_tests
  SOURCES bag_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json vsnav::sim opencv_imgcodecs)
target_compile_definitions(vsnav_bag_cli_tests PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\""
                                                       "VSNAV_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\""
                                                       "VSNAV_ROS_BUILT=$<BOOL:${VSNAV_ROS_FOUND}>")
# Reproducible batches (issue #10): every run's trajectory.csv with --jobs 1 and 2, after an interruption and --resume.
vsnav_add_cli_test_executable(vsnav_batch_reproducibility_cli_tests
  SOURCES batch_reproducibility_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_batch_reproducibility_cli_tests
  PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
# vsnav teach: a route taught in the simulator, written as a folder, repeated by vsnav run.
vsnav_add_cli_test_executable(vsnav_teach_cli_tests
  SOURCES teach_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_teach_cli_tests PRIVATE "VSNAV_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")

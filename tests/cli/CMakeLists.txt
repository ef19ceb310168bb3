vsnav_add_test_executable(vsnav_cli_tests
  SOURCES cli_test.cpp
  LIBS vsnav::geometry)
target_compile_definitions(vsnav_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_cli_tests vsnav_cli)

find_package(nlohmann_json 3 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_laser_cli_tests
  SOURCES laser_cli_test.cpp
  LIBS vsnav::laser nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_laser_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_laser_cli_tests vsnav_cli)
vsnav_add_test_executable(vsnav_experiment_cli_tests
  SOURCES experiment_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_experiment_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_experiment_cli_tests vsnav_cli)
# vsnav world: its own executable, so that each module's CLI tests build apart.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
vsnav_add_test_executable(vsnav_world_cli_tests
  SOURCES world_cli_test.cpp
  LIBS opencv_core opencv_imgcodecs)
target_compile_definitions(vsnav_world_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_world_cli_tests vsnav_cli)
# The vision commands (homography, track): their own executable; it writes its test images with OpenCV.
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_vision_cli_tests
  SOURCES vision_cli_test.cpp
  LIBS vsnav::vision nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_vision_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_vision_cli_tests vsnav_cli)

vsnav_add_test_executable(vsnav_cli_tests
  SOURCES cli_test.cpp
  LIBS vsnav::geometry)
target_compile_definitions(vsnav_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_cli_tests vsnav_cli)

# The vision commands (homography, track): their own executable; it writes its test images with OpenCV.
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_vision_cli_tests
  SOURCES vision_cli_test.cpp
  LIBS vsnav::vision nlohmann_json::nlohmann_json)
target_compile_definitions(vsnav_vision_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_vision_cli_tests vsnav_cli)

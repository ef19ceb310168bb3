vsnav_add_test_executable(vsnav_cli_tests
  SOURCES cli_test.cpp
  LIBS vsnav::geometry)
target_compile_definitions(vsnav_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_cli_tests vsnav_cli)

# vsnav world: its own executable, so that each module's CLI tests build apart.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
vsnav_add_test_executable(vsnav_world_cli_tests
  SOURCES world_cli_test.cpp
  LIBS opencv_core opencv_imgcodecs)
target_compile_definitions(vsnav_world_cli_tests PRIVATE "VSNAV_EXECUTABLE=\"$<TARGET_FILE:vsnav_cli>\"")
add_dependencies(vsnav_world_cli_tests vsnav_cli)

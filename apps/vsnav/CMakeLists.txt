find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)

# Everything of the command line but main(): the vsnav binary and the command-line fuzz harness
# (fuzz/cli_fuzz.cpp) parse with the same application.
add_library(vsnav_cli_commands STATIC
  app.cpp
  command.cpp
  progress.cpp
  interruption.cpp
  scenario_lookup.cpp
  corners_option.cpp
  homography_command.cpp
  track_command.cpp
  laser_command.cpp
  config_command.cpp
  features_eval_command.cpp
  experiment_command.cpp
  world_command.cpp
  teach_command.cpp
  run_command.cpp
  replay_command.cpp
  batch_command.cpp)
target_include_directories(vsnav_cli_commands PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vsnav_cli_commands PUBLIC vsnav::vsnav CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs)
vsnav_warnings(vsnav_cli_commands)
# Bags (`vsnav run --bag`, `vsnav replay`): rosbag's API when ROS was found, else a clear error (exit 2).
target_include_directories(vsnav_cli_commands PRIVATE "${PROJECT_SOURCE_DIR}/ros/include")
if(VSNAV_ROS_FOUND)
  target_link_libraries(vsnav_cli_commands PRIVATE vsnav::ros)
else()
  target_sources(vsnav_cli_commands PRIVATE bag_files_without_ros.cpp)
endif()
# The installed scenarios (see the top-level install rules), for scenario names given on the command line.
target_compile_definitions(vsnav_cli_commands PRIVATE "VSNAV_INSTALL_DATADIR=\"${CMAKE_INSTALL_FULL_DATADIR}/vsnav\"")

add_executable(vsnav_cli main.cpp)
set_target_properties(vsnav_cli PROPERTIES OUTPUT_NAME vsnav)
target_link_libraries(vsnav_cli PRIVATE vsnav_cli_commands)
vsnav_warnings(vsnav_cli)
install(TARGETS vsnav_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

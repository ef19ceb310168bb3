find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)

add_executable(vsnav_cli
  main.cpp
  command.cpp
  progress.cpp
  interruption.cpp
  scenario_lookup.cpp
  homography_command.cpp
  track_command.cpp
  laser_command.cpp
  features_eval_command.cpp
  experiment_command.cpp
  world_command.cpp
  run_command.cpp
  batch_command.cpp)
set_target_properties(vsnav_cli PROPERTIES OUTPUT_NAME vsnav)
target_link_libraries(vsnav_cli PRIVATE vsnav::vsnav CLI11::CLI11 nlohmann_json::nlohmann_json opencv_imgcodecs)
vsnav_warnings(vsnav_cli)
# The installed scenarios (see the top-level install rules), for scenario names given on the command line.
target_compile_definitions(vsnav_cli PRIVATE "VSNAV_INSTALL_DATADIR=\"${CMAKE_INSTALL_FULL_DATADIR}/vsnav\"")
install(TARGETS vsnav_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

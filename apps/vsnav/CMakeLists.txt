find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)

add_executable(vsnav_cli main.cpp command.cpp
  homography_command.cpp
  track_command.cpp
  features_eval_command.cpp)
set_target_properties(vsnav_cli PROPERTIES OUTPUT_NAME vsnav)
target_link_libraries(vsnav_cli PRIVATE vsnav::vsnav CLI11::CLI11 nlohmann_json::nlohmann_json)
vsnav_warnings(vsnav_cli)
install(TARGETS vsnav_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

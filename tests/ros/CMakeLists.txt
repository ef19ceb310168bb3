# The ROS adapter's tests. Built only with ROS (VSNAV_ROS_FOUND); without it one test says so and is skipped.
if(NOT VSNAV_ROS_FOUND)
  add_test(NAME Ros.NotBuilt COMMAND "${CMAKE_COMMAND}" -E echo "ROS support not built: the ROS tests are skipped")
  set_tests_properties(Ros.NotBuilt PROPERTIES SKIP_REGULAR_EXPRESSION "ROS support not built")
  return()
endif()

find_package(nlohmann_json 3 REQUIRED CONFIG)

# C++17 like the ROS code they test (ros/CMakeLists.txt says why).
# Conversions, the sensor cache and the node's session: no master.
vsnav_add_test_executable(vsnav_ros_unit_tests
  SOURCES message_conversions_test.cpp sensor_cache_test.cpp navigator_session_test.cpp static_transforms_test.cpp
          bag_io_test.cpp
  LIBS vsnav::ros nlohmann_json::nlohmann_json opencv_imgcodecs)
# The node against a private rosmaster on loopback.
vsnav_add_test_executable(vsnav_ros_node_tests
  SOURCES navigator_node_test.cpp
  LIBS vsnav_ros_cxx17_usage nlohmann_json::nlohmann_json opencv_imgcodecs)
set_target_properties(vsnav_ros_unit_tests vsnav_ros_node_tests PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# The roslaunch test installs the ROS package (cmake --install BUILD --component ros) into a temporary prefix.
target_compile_definitions(vsnav_ros_node_tests PRIVATE "VSNAV_ROS_NODE_EXECUTABLE=\"$<TARGET_FILE:vsnav_ros>\""
                                                        "VSNAV_CMAKE_COMMAND=\"${CMAKE_COMMAND}\""
                                                        "VSNAV_BUILD_DIR=\"${PROJECT_BINARY_DIR}\"")
add_dependencies(vsnav_ros_node_tests vsnav_ros)

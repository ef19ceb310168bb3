# The ROS adapter (docs/ros.md), built only when cmake/VsnavRos.cmake found ROS.
#
# ROS 1's message headers and roscpp's serialization use std::allocator<T>::rebind, which C++20 removed (fixed
# upstream in gencpp/roscpp_core, but not in the packages Debian 12 ships), so every file that includes a ROS
# header is compiled as C++17, and the code that needs vsnav's C++20 headers (the navigator, its configuration,
# the B-splines) is compiled as C++20 apart, behind C++17 headers:
#   vsnav_ros_messages  C++17  message conversions, rosbag reading and writing
#   vsnav_ros_adapter   C++20  alias vsnav::ros: drawing, sensor cache, the node's session, bag recording, replay
#   vsnav_ros           C++17  the node's executable: subscriptions, publications, services
# The C++17 targets take vsnav's include folders and link vsnav's libraries, but not vsnav::vsnav's usage
# requirements (which ask for C++20). vsnav::ros is installed and exported with the package (vsnavRosTargets.cmake,
# `find_package(vsnav COMPONENTS ros)`, docs/ros.md), for users' own nodes and tools, compiled as C++17.
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(vsnav_ros_cxx17_usage INTERFACE)
target_include_directories(vsnav_ros_cxx17_usage INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(vsnav_ros_cxx17_usage INTERFACE Eigen3::Eigen opencv_core vsnav_ros_dependencies)

add_library(vsnav_ros_messages STATIC
  src/message_conversions.cpp
  src/static_transforms.cpp
  src/bag_io.cpp)
set_target_properties(vsnav_ros_messages PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(vsnav_ros_messages
  PUBLIC vsnav_ros_cxx17_usage
  PRIVATE opencv_imgproc
  INTERFACE "$<LINK_ONLY:vsnav::vsnav>")
vsnav_warnings(vsnav_ros_messages)

add_library(vsnav_ros_adapter STATIC
  src/status_json.cpp
  src/tick_drawing.cpp
  src/sensor_cache.cpp
  src/navigator_session.cpp
  src/mission_bag_writer.cpp
  src/bag_replay.cpp
  src/bag_teach.cpp)
add_library(vsnav::ros ALIAS vsnav_ros_adapter)
target_compile_features(vsnav_ros_adapter PRIVATE cxx_std_20)
target_link_libraries(vsnav_ros_adapter
  PUBLIC vsnav_ros_messages
  PRIVATE vsnav::vsnav nlohmann_json::nlohmann_json)
vsnav_warnings(vsnav_ros_adapter)

add_executable(vsnav_ros src/node_main.cpp src/navigator_node.cpp)
set_target_properties(vsnav_ros PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(vsnav_ros PRIVATE vsnav::ros)
vsnav_warnings(vsnav_ros)

# vsnav::ros for users (find_package(vsnav COMPONENTS ros)): the libraries, their headers (not the node's class,
# which is the executable's) and vsnavRosTargets.cmake, which vsnavConfig.cmake includes for the component ros.
# Installed with the library (the default component), not with the ROS package below.
set_target_properties(vsnav_ros_adapter PROPERTIES EXPORT_NAME ros)
set_target_properties(vsnav_ros_messages PROPERTIES EXPORT_NAME ros_messages)
set_target_properties(vsnav_ros_cxx17_usage PROPERTIES EXPORT_NAME ros_cxx17_usage)
set_target_properties(vsnav_ros_dependencies PROPERTIES EXPORT_NAME ros_dependencies)
install(TARGETS vsnav_ros_adapter vsnav_ros_messages vsnav_ros_cxx17_usage vsnav_ros_dependencies
  EXPORT vsnavRosTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY include/vsnav_ros DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" PATTERN navigator_node.hpp EXCLUDE)
install(EXPORT vsnavRosTargets NAMESPACE vsnav:: DESTINATION "${VSNAV_INSTALL_CMAKEDIR}")

# The ROS package `vsnav` (component ros: `cmake --install BUILD --component ros` installs only this), laid out
# as roslaunch looks for it: rospack finds share/vsnav/package.xml on ROS_PACKAGE_PATH, and roslaunch the node
# type vsnav_ros in lib/vsnav/ of a catkin-style prefix, one on CMAKE_PREFIX_PATH with a .catkin marker file (or
# /usr, which Debian's catkin always searches). Literal lib/, not CMAKE_INSTALL_LIBDIR (lib/<multiarch> under
# /usr): that is where catkin_find looks. bin/vsnav_ros is the same node, to run without roslaunch.
configure_file(package.xml.in "${CMAKE_CURRENT_BINARY_DIR}/package.xml" @ONLY)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/catkin_marker" "")
install(TARGETS vsnav_ros RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT ros)
install(TARGETS vsnav_ros RUNTIME DESTINATION lib/vsnav COMPONENT ros)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/package.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/vsnav" COMPONENT ros)
install(FILES launch/vsnav.launch DESTINATION "${CMAKE_INSTALL_DATADIR}/vsnav/launch" COMPONENT ros)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/catkin_marker" DESTINATION . RENAME .catkin COMPONENT ros)

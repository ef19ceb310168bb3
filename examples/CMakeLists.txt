# The examples are a separate project that uses vsnav the way a user does: from an install prefix.
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<vsnav install prefix>
cmake_minimum_required(VERSION 3.25)
project(vsnav_examples LANGUAGES CXX)

find_package(vsnav 0.1 REQUIRED CONFIG OPTIONAL_COMPONENTS ros)

enable_testing()
foreach(example 01_homography 02_laser_boundary 03_simulated_mission)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE vsnav::vsnav)
  target_compile_options(${example} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  add_test(NAME ${example} COMMAND ${example})
endforeach()

# vsnav::ros (a vsnav built with ROS): C++17, since ROS 1's headers do not compile as C++20.
if(vsnav_ros_FOUND)
  add_executable(04_ros_session 04_ros_session.cpp)
  target_link_libraries(04_ros_session PRIVATE vsnav::ros)
  set_target_properties(04_ros_session PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_compile_options(04_ros_session PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  add_test(NAME 04_ros_session COMMAND 04_ros_session)
else()
  message(STATUS "vsnav without ROS: example 04_ros_session not built")
endif()

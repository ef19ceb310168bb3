# The examples are a separate project that uses vsnav the way a user does: from an install prefix.
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<vsnav install prefix>
cmake_minimum_required(VERSION 3.25)
project(vsnav_examples LANGUAGES CXX)

find_package(vsnav 0.1 REQUIRED CONFIG)

enable_testing()
foreach(example 01_homography 02_laser_boundary 03_simulated_mission)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE vsnav::vsnav)
  target_compile_options(${example} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  add_test(NAME ${example} COMMAND ${example})
endforeach()

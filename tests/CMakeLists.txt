find_package(GTest 1.10 REQUIRED CONFIG)
include(GoogleTest)

# vsnav_add_test_executable(NAME SOURCES ... LIBS ...): one GoogleTest executable, each TEST a ctest entry.
function(vsnav_add_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  vsnav_warnings(${name})
  # PRE_TEST: list the tests when ctest runs, not at build time (keeps sanitizer builds and cross builds simple).
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

# vsnav_test_program(NAME PATH PACKAGE [--ros]): a program the tests start, beside vsnav's own, and the Debian
# package that provides it, installed by `scripts/install-deps.sh [--ros]`. The tests get its path as
# VSNAV_PROGRAM_<NAME>. The ROS ones count only where ROS was found (the tests that start them run only there).
# Configuring warns when one is missing (fails with VSNAV_ROS=ON for the ROS ones), and the ctest
# TestPrograms.InstalledByInstallDeps fails then, and also when install-deps.sh does not install the package.
set(vsnav_test_programs "")
function(vsnav_test_program name path package)
  set(option "${ARGN}")
  add_compile_definitions("VSNAV_PROGRAM_${name}=\"${path}\"")
  if(option STREQUAL "--ros" AND NOT VSNAV_ROS_FOUND)
    return()
  endif()
  if(NOT EXISTS "${path}")
    set(severity WARNING)
    if(option STREQUAL "--ros" AND VSNAV_ROS STREQUAL "ON")
      set(severity FATAL_ERROR)
    endif()
    message(${severity} "The tests start ${path}, which is missing: install the Debian package ${package} "
                        "(scripts/install-deps.sh ${option})")
  endif()
  list(APPEND vsnav_test_programs "${path}|${package}|${option}")
  set(vsnav_test_programs "${vsnav_test_programs}" PARENT_SCOPE)
endfunction()

vsnav_test_program(PARALLEL /usr/bin/parallel parallel)  # GNU parallel: the sharded-batch recipe
# The ROS tools are Python scripts: the tests run them with the system's Python, whatever comes first on PATH.
vsnav_test_program(SYSTEM_PYTHON /usr/bin/python3 python3-minimal --ros)
vsnav_test_program(ROSMASTER /usr/bin/rosmaster python3-rosmaster --ros)
vsnav_test_program(ROSOUT /usr/lib/rosout/rosout rosout --ros)
vsnav_test_program(ROSLAUNCH /usr/bin/roslaunch python3-roslaunch --ros)
vsnav_test_program(ROSBAG /usr/bin/rosbag python3-rosbag --ros)
vsnav_test_program(SETPRIV /usr/bin/setpriv util-linux --ros)  # the launch prefix that ties the node to roslaunch
list(JOIN vsnav_test_programs "," vsnav_test_programs_argument)
add_test(NAME TestPrograms.InstalledByInstallDeps
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAMS=${vsnav_test_programs_argument}"
          "-DINSTALL_DEPS=${PROJECT_SOURCE_DIR}/scripts/install-deps.sh"
          -P "${PROJECT_SOURCE_DIR}/cmake/CheckTestPrograms.cmake")

add_test(NAME Layering.IncludesPointDownwards
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P "${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake")

add_subdirectory(geometry)
add_subdirectory(vision)
add_subdirectory(laser)
add_subdirectory(control)
add_subdirectory(navigation)
add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(experiments)
add_subdirectory(ros)
if(VSNAV_BUILD_APPS)
  add_subdirectory(cli)
endif()

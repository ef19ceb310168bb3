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

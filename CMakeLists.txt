cmake_minimum_required(VERSION 3.25)

project(vsnav
  VERSION 0.1.0
  DESCRIPTION "Visual servoing navigation of a differential-drive robot to a poster, with laser obstacle avoidance and target-loss recovery"
  LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(VSNAV_BUILD_APPS "Build the vsnav command-line tool" ON)
option(VSNAV_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(VSNAV_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
option(VSNAV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VSNAV_BUILD_FUZZERS "Build the libFuzzer harnesses of fuzz/ (clang; the code gets coverage instrumentation)" OFF)

# Static libraries that can still be linked into a shared object (the ROS node).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Where the package's CMake files go (vsnavConfig.cmake, the targets files of the library and of ros/).
set(VSNAV_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/vsnav")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(VsnavModule)

if(VSNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized misfires on sanitizer-instrumented code (it reported a BoxObstacle member with a
  # default initializer, copied by std::variant in simulation.cpp); the plain builds (ci, dev) keep the warning
  # as an error, so the same code is still checked for it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

if(VSNAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VSNAV_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
  endif()
  # Coverage feedback for libFuzzer in every vsnav object; the harnesses link libFuzzer's main (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link
                      "-fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/fuzz/coverage_ignorelist.txt")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/include/vsnav/version.hpp" @ONLY)

add_subdirectory(src)

# The ROS node and bag files (ros/, docs/ros.md): optional, found without catkin.
include(VsnavRos)
if(VSNAV_ROS_FOUND)
  add_subdirectory(ros)
endif()

if(VSNAV_BUILD_APPS)
  add_subdirectory(apps/vsnav)
endif()

if(VSNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VSNAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The fuzz harnesses: libFuzzer executables in the fuzz preset; elsewhere, with the tests, each replays its seed
# corpus as a ctest (fuzz/CMakeLists.txt).
if(VSNAV_BUILD_FUZZERS OR VSNAV_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# Package: find_package(vsnav) from an install prefix gives vsnav::vsnav and one target per module.
install(DIRECTORY include/vsnav DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(FILES "${PROJECT_BINARY_DIR}/include/vsnav/version.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vsnav")
# The scenario files, so that an installed `vsnav run` finds its default (apps/vsnav/scenario_lookup.cpp).
install(DIRECTORY scenarios/ DESTINATION "${CMAKE_INSTALL_DATADIR}/vsnav/scenarios")

install(EXPORT vsnavTargets NAMESPACE vsnav:: DESTINATION "${VSNAV_INSTALL_CMAKEDIR}")
configure_package_config_file(cmake/vsnavConfig.cmake.in "${PROJECT_BINARY_DIR}/vsnavConfig.cmake"
  INSTALL_DESTINATION "${VSNAV_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/vsnavConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/vsnavConfig.cmake" "${PROJECT_BINARY_DIR}/vsnavConfigVersion.cmake"
  DESTINATION "${VSNAV_INSTALL_CMAKEDIR}")

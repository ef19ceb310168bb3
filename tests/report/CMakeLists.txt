# The tests read the PNGs back with Cairo to look at the pixels.
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)

vsnav_add_test_executable(vsnav_report_tests
  SOURCES
    plot_test.cpp
  LIBS vsnav::report PkgConfig::Cairo)

vsnav_add_test_executable(vsnav_laser_plot_tests
  SOURCES
    laser_plot_test.cpp
  LIBS vsnav::report vsnav::laser PkgConfig::Cairo)

# The writers of a mission's outputs (vsnav run), tested on traces built by hand (mission_trace.hpp).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)
find_package(nlohmann_json 3 REQUIRED CONFIG)
vsnav_add_test_executable(vsnav_mission_output_tests
  SOURCES
    mission_metrics_test.cpp
    route_metrics_test.cpp
    trajectory_csv_test.cpp
    mission_plot_test.cpp
    mission_video_test.cpp
    mission_report_test.cpp
    replay_metrics_test.cpp
  LIBS vsnav::report opencv_core opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)

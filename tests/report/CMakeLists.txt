# The tests read the PNGs back with Cairo to look at the pixels.
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)

vsnav_add_test_executable(vsnav_report_tests
  SOURCES
    plot_test.cpp
  LIBS vsnav::report PkgConfig::Cairo)

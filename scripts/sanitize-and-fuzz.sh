#!/usr/bin/env bash
# CI's reliability stage (issue #10 items 1 and 4; docs/reliability.md, "Fuzzing" and "Sanitizers and
# determinism"), run by scripts/test.sh after the plain build and suite:
#   1. the `asan` preset (gcc, AddressSanitizer + UndefinedBehaviorSanitizer, warnings as errors): the library,
#      the vsnav binary and the test executables of ASAN_TESTS below, and their tests;
#   2. the `fuzz` preset (clang, ASan + UBSan): every harness of fuzz/ for VSNAV_FUZZ_SECONDS (default 60)
#      from the seed corpus in fuzz/corpus.
# VSNAV_FUZZ_SECONDS=0 skips the fuzzing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
fuzz_seconds=${VSNAV_FUZZ_SECONDS:-60}

# The suite under ASan + UBSan: the unit tests of every module, the batch and mission-setup / recorder tests,
# the determinism test, and the command-line tests of the scan files and `vsnav world` (~130 s of the Release
# suite's ~360 s). Left out, for time (~225 s in Release, 3-5x that under ASan): the closed-loop mission suites
# (vsnav_experiments_tests, vsnav_stereo_mission_tests, vsnav_spherical_navigation_tests), the rendered stereo
# odometry and detection-range tests, and the run/batch/stereo/vision/experiment CLI tests. The determinism
# test and the navigator fuzz harness still run the mission code under the sanitizers (docs/reliability.md).
asan_tests=(
  vsnav_geometry_tests vsnav_vision_tests vsnav_laser_tests vsnav_control_tests vsnav_navigation_tests
  vsnav_sim_tests vsnav_report_tests vsnav_laser_plot_tests vsnav_mission_output_tests
  vsnav_batch_tests vsnav_mission_run_tests vsnav_determinism_tests
  vsnav_laser_cli_tests vsnav_world_cli_tests
)

echo "== asan: build (library, vsnav, ${#asan_tests[@]} test executables)"
# Without the ROS adapter: none of these tests uses it, and it would add its C++17 units to the build.
cmake --preset asan -DVSNAV_ROS=OFF
cmake --build --preset asan --target vsnav_cli "${asan_tests[@]}"
echo "== asan: tests"
# Executables not in the list show up as <name>_NOT_BUILT entries (gtest_discover_tests' PRE_TEST mode).
ctest --preset asan -E '_NOT_BUILT$'
echo "== asan: built and tested in $SECONDS s"

if [ "$fuzz_seconds" -gt 0 ]; then
  echo "== fuzz: every harness for $fuzz_seconds s"
  cmake --preset fuzz
  cmake --build --preset fuzz
  "$root/scripts/fuzz.sh" all "$fuzz_seconds"
fi
echo "== reliability stage: $SECONDS s"

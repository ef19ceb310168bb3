#!/usr/bin/env bash
# CI's reliability stage (issue #10 items 1 and 4; docs/reliability.md, "Fuzzing" and "Sanitizers and
# determinism"), run by scripts/test.sh after the plain build and suite. One sanitized tree, the `fuzz` preset
# (clang 14, AddressSanitizer + UndefinedBehaviorSanitizer; the library also carries libFuzzer's coverage
# instrumentation, -fsanitize=fuzzer-no-link), serves both parts:
#   1. the asan suite: the library, the vsnav binary and the test executables of asan_tests below, and their tests;
#   2. every harness of fuzz/ for VSNAV_FUZZ_SECONDS seconds (default 60) from the seed corpus in fuzz/corpus,
#      VSNAV_FUZZ_JOBS harnesses at a time (default: one per core), each a process of its own on GNU parallel.
# VSNAV_FUZZ_SECONDS=0 skips the fuzzing. The fuzzers start from libFuzzer's seed VSNAV_FUZZ_SEED (default 1), so
# that a run tries the inputs of the previous run on the same code, as far as each gets in its time: CI fails on
# what a change broke, and the search for new inputs belongs to long runs (scripts/fuzz.sh, docs/reliability.md).
# The gcc `asan` preset stays for local runs (VSNAV_PRESET=asan scripts/test.sh); gcc's warnings as errors are
# checked by the plain ci build. Each stage prints its time (scripts/stage-times.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source "$root/scripts/stage-times.sh"
fuzz_seconds=${VSNAV_FUZZ_SECONDS:-60}
fuzz_seed=${VSNAV_FUZZ_SEED:-1}
fuzz_jobs=${VSNAV_FUZZ_JOBS:-$(nproc)}
if ! [[ "$fuzz_seconds" =~ ^[0-9]+$ ]]; then
  echo "sanitize-and-fuzz.sh: VSNAV_FUZZ_SECONDS must be a whole number of seconds (got '$fuzz_seconds')" >&2
  exit 2
fi
if ! [[ "$fuzz_seed" =~ ^[0-9]+$ ]]; then
  echo "sanitize-and-fuzz.sh: VSNAV_FUZZ_SEED must be a whole number (got '$fuzz_seed')" >&2
  exit 2
fi
if ! [[ "$fuzz_jobs" =~ ^[1-9][0-9]*$ ]]; then
  echo "sanitize-and-fuzz.sh: VSNAV_FUZZ_JOBS must be a whole number ≥ 1 (got '$fuzz_jobs')" >&2
  exit 2
fi

# The suite under ASan + UBSan: the unit tests of every module, the batch and mission-setup / recorder tests,
# the determinism test, and the command-line tests of the scan files and `vsnav world` (~130 s of the Release
# suite's ~360 s). Left out, for time (~225 s in Release, 3-5x that under ASan): the closed-loop mission suites
# (vsnav_experiments_tests, vsnav_stereo_mission_tests, vsnav_spherical_navigation_tests), the rendered stereo
# odometry and detection-range tests, and the run/batch/stereo/vision/experiment CLI tests; and the two
# property tests of the route generator over many seeds (asan_left_out: 8 s each in Release, 120-140 s each
# under the sanitizers, a quarter of the asan suite; the generator's other tests stay). The determinism test and
# the navigator fuzz harness still run the mission code under the sanitizers (docs/reliability.md).
asan_left_out='^RouteScenarios\.(EverySeedGivesACheckedRoute|TheStraightWaysBetweenKeyViews)'
asan_tests=(
  vsnav_geometry_tests vsnav_vision_tests vsnav_laser_tests vsnav_control_tests vsnav_navigation_tests
  vsnav_sim_tests vsnav_report_tests vsnav_laser_plot_tests vsnav_mission_output_tests
  vsnav_batch_tests vsnav_mission_run_tests vsnav_determinism_tests
  vsnav_laser_cli_tests vsnav_world_cli_tests
)
# The ROS adapter's tests and its harness where the tree found ROS (CI installs it: scripts/test.sh).
ros_tests=(vsnav_ros_unit_tests vsnav_ros_node_tests)

cmake --preset fuzz
built_targets=$(cmake --build --preset fuzz --target help)
has_target() { grep -qx "$1: phony" <<<"$built_targets"; }
for test in "${ros_tests[@]}"; do
  if has_target "$test"; then
    asan_tests+=("$test")
  fi
done
harnesses=()
while IFS= read -r harness; do
  if has_target "${harness}_fuzz"; then
    harnesses+=("$harness")
  fi
done < <("$root/scripts/fuzz.sh" --list)
echo "== sanitized tree (fuzz preset): build the library, vsnav, ${#asan_tests[@]} test executables, ${#harnesses[@]} harnesses"
targets=(vsnav_cli "${asan_tests[@]}")
if [ "$fuzz_seconds" -gt 0 ]; then
  targets+=("${harnesses[@]/%/_fuzz}")
fi
cmake --build --preset fuzz --target "${targets[@]}"
stage_done "sanitized build"

echo "== asan suite"
# Executables not in the list show up as <name>_NOT_BUILT entries (gtest_discover_tests' PRE_TEST mode).
ctest --preset fuzz -E "_NOT_BUILT\$|$asan_left_out"
stage_done "asan suite"

if [ "$fuzz_seconds" -gt 0 ]; then
  echo "== fuzz: every harness for $fuzz_seconds s, $fuzz_jobs at a time"
  # Each harness's output comes whole when it ends; the first that fails stops the others.
  VSNAV_FUZZ_BUILD=0 parallel --jobs "$fuzz_jobs" --halt now,fail=1 \
    "$root/scripts/fuzz.sh" {} "$fuzz_seconds" -seed="$fuzz_seed" ::: "${harnesses[@]}"
  stage_done "fuzzing"
fi

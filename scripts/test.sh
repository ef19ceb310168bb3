#!/usr/bin/env bash
# The test command of the README (and of CI): installs the dependencies, builds with warnings as errors,
# runs the test suite, installs vsnav to a temporary prefix and builds and runs the examples against it.
# VSNAV_PRESET picks another configure preset (default: ci; e.g. asan).
# VSNAV_WITH_ROS=0 leaves ROS out (default 1: CI builds and tests the ROS node and the bag commands).
# Prints each stage's time (scripts/stage-times.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source "$root/scripts/stage-times.sh"
preset=${VSNAV_PRESET:-ci}

# --- ROS (docs/ros.md): installed with the other packages, then required, so that CI cannot skip its tests ---
export VSNAV_WITH_ROS=${VSNAV_WITH_ROS:-1}
ros_option=()
if [ "$VSNAV_WITH_ROS" = 1 ]; then
  ros_option=(-DVSNAV_ROS=ON)
fi
# --- end ROS ---

"$root/scripts/install-deps.sh"
stage_done "packages"

echo "== configure and build (preset $preset)"
cmake --preset "$preset" "${ros_option[@]}"
cmake --build --preset "$preset"
stage_done "build (preset $preset)"

echo "== test suite"
ctest --preset "$preset"
stage_done "test suite"

echo "== examples against the installed package"
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "build/$preset" --prefix "$prefix"
"$root/scripts/build-examples.sh" "$prefix" "build/$preset-examples"
stage_done "examples"

# ---- Reliability (issue #10 items 1 and 4): the asan suite, the fuzz harnesses -----------------------------
# scripts/sanitize-and-fuzz.sh says what it runs: one clang tree with ASan + UBSan for the asan suite and every
# fuzz harness for VSNAV_FUZZ_SECONDS (60 s each unless set; 0 leaves the fuzzers out). VSNAV_RELIABILITY=0 skips
# the stage (a quick local run). Measured on 2 cores: ~7 min to build, ~5 min of tests, ~4 min of fuzzing
# (docs/reliability.md, "Sanitizers and determinism").
if [ "$preset" = ci ] && [ "${VSNAV_RELIABILITY:-1}" != 0 ]; then
  VSNAV_FUZZ_SECONDS=${VSNAV_FUZZ_SECONDS:-60} "$root/scripts/sanitize-and-fuzz.sh"
fi
# ---- end of reliability ---------------------------------------------------------------------------------------

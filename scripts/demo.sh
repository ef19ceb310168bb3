#!/usr/bin/env bash
# The main job of the README: installs the dependencies, builds what the main job and the examples need (the
# library and `vsnav`, preset release: no tests, no benchmarks), installs it under build/release-install, runs
# the main job — `vsnav run` on the thesis experiment (scenarios/thesis_experiment.yaml) in the simulator —
# writing out/thesis_experiment/: metrics.json, trajectory.csv, map.png + map.svg, timeseries.png, report.html
# and, when this OpenCV can encode MP4, camera.mp4; then builds and runs the examples against the installed
# package. Prints each stage's time. Exits with vsnav run's code (0 success, 1 mission failed), or the examples'
# when the mission succeeded and they failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source "$root/scripts/stage-times.sh"

"$root/scripts/install-deps.sh"
stage_done "packages"
packages_installed=$SECONDS

cmake --preset release
cmake --build --preset release
cmake --install build/release --prefix build/release-install
stage_done "build and install: the library and vsnav (release)"

vsnav=build/release-install/bin/vsnav
scenario=scenarios/thesis_experiment.yaml
out=out/thesis_experiment
echo "== vsnav run $scenario --video (the main job)"
rc=0
"$vsnav" run "$scenario" --out "$out" --video || rc=$?
if [ "$rc" -eq 2 ]; then
  # Exit 2 is bad input; with a scenario that loads, that is the video: OpenCV without an MP4 encoder.
  echo "== vsnav run refused the run (message above); running it again without --video"
  rc=0
  "$vsnav" run "$scenario" --out "$out" || rc=$?
fi
stage_done "the main job"
if [ -f "$out/report.html" ]; then
  echo "== report.html written $((SECONDS - packages_installed)) s after the packages were installed"
fi

echo "== the examples against the installed package"
examples_rc=0
"$root/scripts/build-examples.sh" "$root/build/release-install" build/release-examples || examples_rc=$?
stage_done "examples"
echo "== done: open $out/report.html (metrics.json, trajectory.csv, map.png/.svg, timeseries.png beside it)"
if [ "$rc" -eq 0 ]; then
  rc=$examples_rc
fi
exit "$rc"

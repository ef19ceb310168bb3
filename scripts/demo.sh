#!/usr/bin/env bash
# The main job of the README: installs the dependencies, builds vsnav (release), installs it under
# build/release-install, runs the examples against the installed package, then runs the main job —
# `vsnav run` on the thesis experiment (scenarios/thesis_experiment.yaml) in the simulator — writing
# out/thesis_experiment/: metrics.json, trajectory.csv, map.png + map.svg, timeseries.png, report.html and,
# when this OpenCV can encode MP4, camera.mp4. Exits with vsnav run's code: 0 success, 1 mission failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

"$root/scripts/install-deps.sh"
cmake --preset release
cmake --build --preset release
cmake --install build/release --prefix build/release-install
"$root/scripts/build-examples.sh" "$root/build/release-install" build/release-examples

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
echo "== done: open $out/report.html (metrics.json, trajectory.csv, map.png/.svg, timeseries.png beside it)"
exit "$rc"

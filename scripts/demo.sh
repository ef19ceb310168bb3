#!/usr/bin/env bash
# The main job of the README: installs the dependencies, builds vsnav (release), installs it under
# build/release-install, runs the examples against the installed package, then shows the parts of a
# mission that exist so far, in simulation, with their plots, under out/demo/:
#   - the thesis experiment's world (map, the camera's view at the start and at the goal, a laser scan);
#   - the obstacle avoidance of THESIS Figs 2.16 and 2.18 (envelope following, potential field);
#   - visual servoing of the robot to the poster's reference view with every control law.
# The closed-loop mission (`vsnav run`) replaces this when the navigation layer lands.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

"$root/scripts/install-deps.sh"
cmake --preset release
cmake --build --preset release
cmake --install build/release --prefix build/release-install
"$root/scripts/build-examples.sh" "$root/build/release-install" build/release-examples

vsnav=build/release-install/bin/vsnav
out=out/demo
scenario=scenarios/thesis_experiment.yaml
mkdir -p "$out"
echo "== the thesis experiment's world ($scenario)"
"$vsnav" world "$scenario" --out "$out/map.png"
"$vsnav" world "$scenario" --camera-at start --out "$out/view_start.png"
"$vsnav" world "$scenario" --camera-at goal --out "$out/view_goal.png"
"$vsnav" world "$scenario" --scan-at start --out "$out/scan_start.png"
for experiment in avoidance-path-following avoidance-potential-field servo-laws; do
  echo "== vsnav experiment $experiment"
  "$vsnav" experiment "$experiment" --out "$out/$experiment"
done
echo "== done: plots, CSV and summary.json files are in $out/"

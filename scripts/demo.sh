#!/usr/bin/env bash
# The main job of the README: installs the dependencies, builds vsnav (release), installs it under
# build/release-install and runs the main example against the installed package.
# Until the simulated mission (`vsnav run`) exists, the main job is examples/01_homography.cpp.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

"$root/scripts/install-deps.sh"
cmake --preset release
cmake --build --preset release
cmake --install build/release --prefix build/release-install
"$root/scripts/build-examples.sh" "$root/build/release-install" build/release-examples

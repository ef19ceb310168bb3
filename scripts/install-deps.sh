#!/usr/bin/env bash
# Installs every Debian 12 package that vsnav's build, tests, benchmarks and examples need.
# Idempotent: when every package is already installed it changes nothing and needs no network;
# otherwise it runs `apt-get update` first (a fresh machine has no package lists), then installs.
# Run as root, or as a user with sudo.
#
#   scripts/install-deps.sh          what the build, the tests and the benchmarks need
#   scripts/install-deps.sh --bench  also the benchmarks' optional baselines and data: ViSP (libvisp-dev, the
#                                    template trackers vsnav_vision_bench compares ESM with) and opencv-doc
#                                    (the Oxford graf images of its real-image homography benchmark); without
#                                    them those benchmarks are skipped with a message
#   scripts/install-deps.sh --ros    also ROS 1 (Debian's roscpp 1.15, rosbag, rosmaster, rosout, roslaunch and the
#                                    message packages): the vsnav_ros node and its tests, `vsnav run --bag` and
#                                    `vsnav replay` (docs/ros.md); about a minute. VSNAV_WITH_ROS=1 does the same
#   scripts/install-deps.sh --list   prints the packages (one per line, with --bench and --ros as given), installs
#                                    nothing (the TestPrograms ctest checks the tests' programs against it)
set -euo pipefail

with_bench=false
with_ros=${VSNAV_WITH_ROS:-0}
list_only=false
for argument in "$@"; do
  case "$argument" in
    --bench) with_bench=true ;;
    --ros) with_ros=1 ;;
    --list) list_only=true ;;
    -h | --help)
      sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *)
      echo "install-deps: unknown option '$argument' (expected --bench, --ros, --list or --help)" >&2
      exit 2
      ;;
  esac
done

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # libraries (DESIGN.md, "Dependencies")
  libeigen3-dev
  libopencv-dev libopencv-contrib-dev
  libyaml-cpp-dev
  libcli11-dev
  nlohmann-json3-dev
  libcairo2-dev fonts-dejavu-core  # plots; text needs a font on a minimal machine
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  parallel  # GNU parallel: the sharded-batch recipe (docs/experiments.md) and its test
  # the fuzz preset (fuzz/, scripts/fuzz.sh): clang and its libFuzzer and sanitizer runtimes
  clang-14 libclang-rt-14-dev
)
if [ "$with_bench" = true ]; then
  packages+=(libvisp-dev opencv-doc)
fi
# --- ROS 1 (the node and bag files; docs/ros.md) ---
if [ "$with_ros" = 1 ]; then
  packages+=(
    libroscpp-dev librosbag-dev librosbag-storage-dev   # roscpp, rosbag's C++ API (pulls pluginlib, class_loader)
    libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libtf2-msgs-dev
    libstd-msgs-dev libstd-srvs-dev
    # the programs the ROS tests start (tests/CMakeLists.txt, vsnav_test_program): /usr/bin/python3, which runs
    # the ROS tools, the private master, rosout, roslaunch and `rosbag info`
    python3-minimal python3-rosmaster rosout python3-roslaunch python3-rosbag
  )
fi

if [ "$list_only" = true ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and not root; run this script as root or install sudo" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"

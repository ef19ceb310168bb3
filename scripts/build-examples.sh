#!/usr/bin/env bash
# Builds examples/ against an installed vsnav (as a user's project would) and runs every example.
# Usage: scripts/build-examples.sh INSTALL_PREFIX BUILD_DIR
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 INSTALL_PREFIX BUILD_DIR" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
prefix=$1
build=$2
cmake -S "$root/examples" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON
cmake --build "$build" -j 2
ctest --test-dir "$build" --output-on-failure --no-tests=error -V

#!/usr/bin/env bash
# Runs one libFuzzer harness of fuzz/ for a while (docs/reliability.md, "Fuzzing").
#
#   scripts/fuzz.sh NAME SECONDS [LIBFUZZER_OPTION ...]   e.g. scripts/fuzz.sh scan_csv 60
#   scripts/fuzz.sh all SECONDS                           every harness in turn, SECONDS each
#   scripts/fuzz.sh --list                                the harnesses
#
# ros_messages (the ROS node's messages) exists only where the fuzz tree found ROS (docs/ros.md): elsewhere
# `all` says it skips it, and naming it is an error.
# Configures and builds the `fuzz` preset (clang, ASan + UBSan) when needed. Starts from the seed corpus
# in fuzz/corpus/NAME (never written to) and keeps what it learns in build/fuzz/corpus/NAME, so that the
# next run continues from there. A crash, leak, UB report or hang stops the run with exit status 1 and
# leaves the input that caused it in build/fuzz/artifacts/NAME/ (replay: build/fuzz/fuzz/NAME_fuzz FILE).
# The last lines say how many inputs ran (stat::number_of_executed_units). VSNAV_FUZZ_BUILD=0: run what is
# built, without building (when builds must wait for a lock).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
harnesses=(scenario navigator_config scan_csv scan_yaml image navigator cli ros_messages)

usage() {
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
}

case "${1:-}" in
  -h | --help) usage; exit 0 ;;
  --list) printf '%s\n' "${harnesses[@]}"; exit 0 ;;
  "") usage >&2; exit 2 ;;
esac
name=$1
seconds=${2:-}
shift 2 || true
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a whole number of seconds ≥ 1 (got '${seconds}')" >&2
  exit 2
fi
if [ "$name" = all ]; then
  for harness in "${harnesses[@]}"; do
    VSNAV_FUZZ_ALL=1 "$0" "$harness" "$seconds" "$@"
  done
  exit 0
fi
if ! printf '%s\n' "${harnesses[@]}" | grep -qx "$name"; then
  echo "fuzz.sh: no harness '$name'; the harnesses are: ${harnesses[*]}" >&2
  exit 2
fi

if [ "${VSNAV_FUZZ_BUILD:-1}" != 0 ] && [ ! -f build/fuzz/build.ninja ]; then
  cmake --preset fuzz >/dev/null
fi
if [ "$name" = ros_messages ]; then
  # The whole target list before grep reads it: grep -q stops reading at the first match, cmake then fails to
  # write the rest, and pipefail took that (now and then) for a tree without the target.
  built_targets=$(cmake --build build/fuzz --target help 2>/dev/null || true)
  if ! grep -qx 'ros_messages_fuzz: phony' <<<"$built_targets"; then
    echo "== ros_messages: skipped, the fuzz tree was configured without ROS (scripts/install-deps.sh --ros, docs/ros.md)"
    [ "${VSNAV_FUZZ_ALL:-0}" = 1 ] && exit 0
    exit 2
  fi
fi
if [ "${VSNAV_FUZZ_BUILD:-1}" != 0 ]; then
  cmake --build --preset fuzz --target "${name}_fuzz"
fi

work=build/fuzz/corpus/$name
artifacts=build/fuzz/artifacts/$name
mkdir -p "$work" "$artifacts"
dictionary=()
if [ -f "fuzz/$name.dict" ]; then
  dictionary=(-dict="fuzz/$name.dict")
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
echo "== fuzzing $name for $seconds s"
# -timeout: one input taking longer is a hang; -rss_limit_mb: a bounded amount of memory (an input that makes
# the library allocate gigabytes is a bug too).
"build/fuzz/fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "${dictionary[@]}" "$@" "$work" "fuzz/corpus/$name"

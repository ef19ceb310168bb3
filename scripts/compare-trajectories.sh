#!/usr/bin/env bash
# Whether two vsnav builds drive the robot the same way: both run every scenario of scenarios/ (each file with a
# world, `vsnav run`, its default seed) and a batch of random scenarios (`vsnav batch --random N --method full
# --run-outputs`), and every trajectory.csv of the one must equal the other's byte for byte. For a change meant to
# keep the behaviour (a refactoring): build the code before and after, then compare.
#
#   scripts/compare-trajectories.sh OLD_VSNAV NEW_VSNAV [--random N] [--scenarios GLOB] [--out DIR]
#
#   --random N        random scenarios 0 … N − 1 (default 200; 0 leaves the batch out)
#   --scenarios GLOB  the scenario files (default scenarios/*.yaml; files without a world, suites, are skipped)
#   --out DIR         where both builds write (default out/compare-trajectories; cleared first)
#
# Prints each trajectory that differs and a summary. Exit status: 0 all identical, 1 some differ or a run is
# missing, 2 bad usage.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; }
if [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then
  usage
  exit 0
fi
if [ $# -lt 2 ]; then
  usage >&2
  exit 2
fi
old=$1
new=$2
shift 2
random=200
scenarios="$root/scenarios/*.yaml"
out=out/compare-trajectories
while [ $# -gt 0 ]; do
  case "$1" in
    --random) random=${2:-}; shift 2 || true ;;
    --scenarios) scenarios=${2:-}; shift 2 || true ;;
    --out) out=${2:-}; shift 2 || true ;;
    *) echo "compare-trajectories: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for binary in "$old" "$new"; do
  if [ ! -x "$binary" ]; then
    echo "compare-trajectories: '$binary' is not an executable vsnav" >&2
    exit 2
  fi
done
if ! [[ "$random" =~ ^[0-9]+$ ]]; then
  echo "compare-trajectories: --random takes a whole number (got '$random')" >&2
  exit 2
fi

# The scenario files that hold a world (a suite file such as faults.yaml lists scenarios instead).
files=()
for file in $scenarios; do
  if [ -f "$file" ] && grep -q '^world:' "$file"; then
    files+=("$file")
  fi
done
if [ ${#files[@]} -eq 0 ] && [ "$random" -eq 0 ]; then
  echo "compare-trajectories: no scenario file with a world matches '$scenarios', and --random is 0" >&2
  exit 2
fi

rm -rf "$out"
# run_all SIDE BINARY: every scenario and the random batch, into OUT/SIDE.
run_all() {
  local side=$1 binary=$2 file name status
  echo "== $side: $binary: ${#files[@]} scenario(s), $random random"
  for file in "${files[@]}"; do
    name=$(basename "$file" .yaml)
    status=0
    "$binary" run "$file" --quiet --out "$out/$side/scenarios/$name" >"$out/$side.$name.log" 2>&1 || status=$?
    # A mission that fails (exit 1) still writes its trajectory; bad input (2) or a crash (3) writes none.
    if [ "$status" -gt 1 ]; then
      echo "   $name: vsnav run failed (exit $status; $out/$side.$name.log)"
    fi
  done
  if [ "$random" -gt 0 ]; then
    status=0
    "$binary" batch --random "$random" --method full --run-outputs --jobs "$(nproc)" --quiet \
      --out "$out/$side/batch" >"$out/$side.batch.log" 2>&1 || status=$?
    if [ "$status" -ne 0 ]; then
      echo "   batch: vsnav batch failed (exit $status; $out/$side.batch.log)"
    fi
  fi
}
mkdir -p "$out"
run_all old "$old"
run_all new "$new"

compared=0
differ=0
while IFS= read -r trajectory; do
  relative=${trajectory#"$out/old/"}
  compared=$((compared + 1))
  if [ ! -f "$out/new/$relative" ]; then
    echo "   missing in new: $relative"
    differ=$((differ + 1))
  elif ! cmp -s "$trajectory" "$out/new/$relative"; then
    where=$(cmp "$trajectory" "$out/new/$relative" 2>&1 | sed -E 's/^cmp: //; s/^.* differ: /at /; s/^EOF on [^ ]+/the new one ends/' || true)
    echo "   differs: $relative ($where)"
    differ=$((differ + 1))
  fi
done < <(find "$out/old" -name trajectory.csv | sort)
extra=$(comm -13 <(cd "$out/old" && find . -name trajectory.csv | sort) <(cd "$out/new" && find . -name trajectory.csv | sort) |
  wc -l)
if [ "$compared" -eq 0 ]; then
  echo "compare-trajectories: the old build wrote no trajectory (logs in $out)" >&2
  exit 1
fi
if [ "$differ" -eq 0 ] && [ "$extra" -eq 0 ]; then
  echo "== identical: all $compared trajectories"
  exit 0
fi
echo "== $differ of $compared trajectories differ or are missing in new, $extra only in new (both in $out)"
exit 1

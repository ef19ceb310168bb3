#!/usr/bin/env bash
# Issue #22's teach-then-repeat target: teaches every route scenario (scenarios/route_*.yaml with a teach path) once
# with `vsnav teach` (seed 0), then repeats each taught route with `vsnav batch` on noise seeds 1-10, once in the
# world as taught (`--set world.obstacles=[]`) and once with the scenario's obstacles, which the teach drive did
# not see. Prints both summaries (success, collisions, final error, stops between legs).
#
#   scripts/teach-and-repeat.sh [--out DIR] [--jobs J] [--vsnav VSNAV]
#
#   --out DIR      where the routes and batches go (default out/teach-and-repeat; cleared first)
#   --jobs J       batch threads (default 2)
#   --vsnav VSNAV  the binary (default build/ci/apps/vsnav/vsnav)
#
# Exit status: 0 when both batches ran (whatever their success), 1 when a teach or a batch failed, 2 bad usage.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=out/teach-and-repeat
jobs=2
vsnav=$root/build/ci/apps/vsnav/vsnav
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --vsnav) vsnav=${2:?--vsnav needs a path}; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "teach-and-repeat.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ ! -x "$vsnav" ]; then
  echo "teach-and-repeat.sh: '$vsnav' is not an executable vsnav (build it, or give --vsnav)" >&2
  exit 2
fi
rm -rf "$out"
mkdir -p "$out"
suite=$out/suite.yaml
echo "scenarios:" >"$suite"
for scenario in "$root"/scenarios/route_*.yaml; do
  grep -q "teach_path:" "$scenario" || continue
  name=$(basename "$scenario" .yaml)
  "$vsnav" teach "$scenario" --quiet --out "$out/$name" || exit 1
  printf '  - file: %s/repeat.yaml\n    seeds: {first: 1, count: 10}\n' "$name" >>"$suite"
done
echo "methods: [full]" >>"$suite"
echo "== repeated in the world as taught (no obstacles)"
"$vsnav" batch "$suite" --jobs "$jobs" --out "$out/as-taught" --set 'world.obstacles=[]' >/dev/null || exit 1
sed -n '/^| method | runs/,/^$/p;/^| method | route runs/,/^$/p' "$out/as-taught/summary.md"
echo "== repeated with the obstacles the teach drive did not see"
"$vsnav" batch "$suite" --jobs "$jobs" --out "$out/with-obstacles" >/dev/null || exit 1
sed -n '/^| method | runs/,/^$/p;/^| method | route runs/,/^$/p' "$out/with-obstacles/summary.md"

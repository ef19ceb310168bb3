#!/usr/bin/env bash
# Writes the parameter tables of docs/*.md from the one binding of each parameter: every block between a line
# `<!-- vsnav config SECTION --markdown -->` and the line `<!-- end vsnav config -->` becomes the output of
# `vsnav config SECTION --markdown`. CLI test ConfigCli.TheDocsParameterTablesAreTheGeneratedOnes fails while a
# committed table differs.
#
#   scripts/update-parameter-tables.sh [VSNAV]   (default: build/ci/apps/vsnav/vsnav)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vsnav=${1:-$root/build/ci/apps/vsnav/vsnav}
if [ ! -x "$vsnav" ]; then
  echo "update-parameter-tables: '$vsnav' is not an executable vsnav (build it, or give its path)" >&2
  exit 2
fi
begin='^<!-- vsnav config ([a-z0-9_.]*) ?--markdown -->$'
for doc in "$root"/docs/*.md; do
  grep -Eq "$begin" "$doc" || continue
  updated=$(mktemp)
  in_block=0
  while IFS= read -r line || [ -n "$line" ]; do
    if [ "$in_block" = 1 ]; then
      if [ "$line" = '<!-- end vsnav config -->' ]; then
        printf '%s\n' "$line" >>"$updated"
        in_block=0
      fi
      continue
    fi
    printf '%s\n' "$line" >>"$updated"
    if [[ $line =~ $begin ]]; then
      "$vsnav" config ${BASH_REMATCH[1]} --markdown >>"$updated"
      in_block=1
    fi
  done <"$doc"
  if [ "$in_block" = 1 ]; then
    rm -f "$updated"
    echo "update-parameter-tables: $doc: a table block without its '<!-- end vsnav config -->' line" >&2
    exit 1
  fi
  if ! cmp -s "$updated" "$doc"; then
    cat "$updated" >"$doc"
    echo "updated ${doc#"$root"/}"
  fi
  rm -f "$updated"
done

#!/bin/sh
# The batch benchmark of BENCHMARKS.md: N projects over the shared models baked by one
# `texstitch bake --list` (all cores, shared decoded inputs) against N separate `texstitch bake`
# processes run as many at a time as there are cores, both measured by hyperfine.
#
# usage: bench/batch_vs_processes.sh [TEXSTITCH [N [--light]]]
set -eu
TEXSTITCH=$(realpath "${1:-build/app/texstitch}")
N=${2:-100}
LIGHT=${3:-}
HERE=$(cd "$(dirname "$0")" && pwd)
WORK=$(mktemp -d /tmp/texstitch-batch-bench-XXXXXX)
trap 'rm -rf "$WORK"' EXIT
python3 "$HERE/batch_projects.py" "$N" "$WORK" "$HERE/../../shared/assets" $LIGHT
CORES=$(nproc)
cd "$WORK"
hyperfine --runs "${RUNS:-2}" --export-markdown "$WORK/result.md" \
  -n "one batch, --jobs $CORES" \
  "'$TEXSTITCH' bake --list list.txt --jobs $CORES --force -o out_batch 2>/dev/null" \
  -n "$N processes, $CORES at a time" \
  "sed 's/\\.json\$//' list.txt | xargs -P $CORES -I{} '$TEXSTITCH' bake {}.json -o out_sep/{} 2>/dev/null"
# The same bytes either way.
cat "$WORK/result.md"
diff -r -x .texstitch-bake.json out_batch out_sep && echo "batch and processes wrote the same bytes"

#!/usr/bin/env bash
# Long fuzzing runs (docs/fuzzing.md).
#   scripts/fuzz.sh TARGET SECONDS   run fuzz_TARGET for SECONDS, niced, on one core; the corpus
#                                    it grows lives in build-fuzz/corpus/TARGET (kept between
#                                    runs), seeded from tests/fuzz/corpus/TARGET
#   scripts/fuzz.sh TARGET merge     add to tests/fuzz/corpus/TARGET the grown inputs that add
#                                    coverage to it (libFuzzer -merge=1), to commit
# TARGET: gltf, project, image_png, image_jpeg, image_tiff, image_exr, image_small.
# A crash leaves its input in build-fuzz/artifacts/ and exits non-zero. The run's log, with
# libFuzzer's final stats (executions, coverage), is build-fuzz/fuzz_TARGET.long.log.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 2 ]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
target=$1
what=$2
case $target in
  gltf|project|image_png|image_jpeg|image_tiff|image_exr|image_small) ;;
  *) echo "fuzz.sh: unknown target $target" >&2; exit 2 ;;
esac
if [ ! -x build-fuzz/tests/fuzz/fuzz_$target ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTEXSTITCH_FUZZ=ON -DTEXSTITCH_BUILD_TESTS=OFF -DTEXSTITCH_BUILD_BENCH=OFF >/dev/null
fi
nice cmake --build build-fuzz --target fuzz_$target >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0
export LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
grown=build-fuzz/corpus/$target
seeds=tests/fuzz/corpus/$target
mkdir -p "$grown" build-fuzz/artifacts
if [ "$what" = merge ]; then
  # Into the seed folder: the hand-written seeds stay, and of the grown inputs only those that
  # add coverage to them join (libFuzzer's minimising merge).
  before=$(ls "$seeds" | wc -l)
  build-fuzz/tests/fuzz/fuzz_$target -merge=1 -timeout=10 -rss_limit_mb=2048 \
    "$seeds" "$grown" 2>&1 | tail -n 1
  echo "$seeds: $before -> $(ls "$seeds" | wc -l) inputs"
  exit 0
fi
log=build-fuzz/fuzz_$target.long.log
if ! nice -n 10 build-fuzz/tests/fuzz/fuzz_$target -max_total_time="$what" -timeout=10 \
     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/ \
     "$grown" "$seeds" >"$log" 2>&1; then
  tail -n 60 "$log"
  echo "fuzz_$target failed; the input is in build-fuzz/artifacts/" >&2
  exit 1
fi
grep -E "^#[0-9]+.*(DONE|pulse)" "$log" | tail -n 1
grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" "$log"
echo "corpus $grown: $(ls "$grown" | wc -l) inputs"

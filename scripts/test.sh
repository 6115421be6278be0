#!/usr/bin/env bash
# Installs what is missing, builds texstitch with warnings on, and runs every test: the normal
# build first, then the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer,
# then each libFuzzer target for a bounded time (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
JOBS=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$JOBS"
ctest --test-dir build --output-on-failure -j "$JOBS" 2>&1 | tee build/ctest.log
# The GL tests must have run: none (OSMesa gone, a test lost) or a skipped one fails the run.
gl_tests=$(sed -n 's/^gl *=.*(\([0-9]*\) tests\{0,1\})$/\1/p' build/ctest.log)
echo "GL tests run: ${gl_tests:-0}"
if [ "${gl_tests:-0}" -eq 0 ] || grep -qE '\*\*\*Skipped|Not Run' build/ctest.log; then
  echo "the GL tests (label gl) did not all run" >&2
  exit 1
fi
# The farm recipe of docs/farm.md, for real: a single-node Slurm started here bakes an array job's
# slices of a project list, checked byte for byte against a local batch (about 40 s).
scripts/farm-test.sh build/app/texstitch

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTEXSTITCH_SANITIZE=ON -DTEXSTITCH_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j "$JOBS"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Everything but the GL tests and the quality sweep (label quality: about 16 s of CPU in the
# normal build, minutes in this unoptimised one; the judge's self-tests are label unit and run
# here), with leak detection (full stacks, for tests/lsan.supp to match).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0 \
LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -LE "gl|quality"
# The GL tests: memory errors in our engine are still caught; leak checking is off because the
# GL driver (Mesa's llvmpipe and LLVM, not instrumented) keeps allocations past exit.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L gl --no-tests=error

# The fuzzers (Clang, ASan + UBSan), each for FUZZ_SECONDS from the seed corpus in the repository.
# New inputs go to a scratch folder, so the repository's corpus is only read; a crash leaves its
# input in build-fuzz/artifacts/ and fails the run.
FUZZ_SECONDS=${FUZZ_SECONDS:-20}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTEXSTITCH_FUZZ=ON -DTEXSTITCH_BUILD_TESTS=OFF -DTEXSTITCH_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$JOBS"
mkdir -p build-fuzz/artifacts
# The image path is one target per decoder family, each for a third of that (at least 5 s).
FUZZ_IMAGE_SECONDS=$(( FUZZ_SECONDS / 3 > 5 ? FUZZ_SECONDS / 3 : 5 ))
# fuzz_assimp is left out of CI's short run: within seconds it finds inputs on which Assimp itself
# allocates past the 2 GB limit (docs/fuzzing.md); run it with scripts/fuzz.sh assimp SECONDS.
for target in gltf project image_png image_jpeg image_tiff image_exr image_small; do
  scratch=$(mktemp -d)
  seconds=$FUZZ_SECONDS
  case $target in image_*) seconds=$FUZZ_IMAGE_SECONDS ;; esac
  echo "fuzz_$target: ${seconds} s"
  log=build-fuzz/fuzz_$target.log
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0 \
       LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
       build-fuzz/tests/fuzz/fuzz_$target -max_total_time="$seconds" -timeout=10 \
         -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/ \
         "$scratch" tests/fuzz/corpus/$target >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz_$target failed; the input is in build-fuzz/artifacts/" >&2
    exit 1
  fi
  grep -E "^stat::number_of_executed_units" "$log"
  rm -rf "$scratch"
done

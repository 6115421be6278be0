#!/usr/bin/env bash
# Installs what is missing, builds texstitch with warnings on, and runs every test: the normal
# build first, then the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
JOBS=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$JOBS"
ctest --test-dir build --output-on-failure -j "$JOBS"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTEXSTITCH_SANITIZE=ON -DTEXSTITCH_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j "$JOBS"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Everything but the GL tests, with leak detection (full stacks, for tests/lsan.supp to match).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0 \
LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp" \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -LE gl
# The GL tests: memory errors in our engine are still caught; leak checking is off because the
# GL driver (Mesa's llvmpipe and LLVM, not instrumented) keeps allocations past exit.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L gl

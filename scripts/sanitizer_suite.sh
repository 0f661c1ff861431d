#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build folder
# (default build-asan), as CI runs it after the Release suite:
#   scripts/sanitizer_suite.sh [BUILD_DIR]
# Every test program runs, the CLI tests through the sanitized sensorplan binary; the downstream
# projects (a package install and three outside builds, which check packaging, not memory) and the
# folder-graph script are left out. UBSan stops at the first finding; LeakSanitizer is off (OMPL's
# and Boost's static singletons live until exit). Takes about 10 minutes to build and 5 to run on
# 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-asan}
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DSENSORPLAN_BUILD_BENCH=OFF \
  -DSENSORPLAN_BUILD_EXAMPLES=OFF
cmake --build "$BUILD" -j2
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$BUILD" --output-on-failure -E '^(downstream_|folder_dependencies)'

#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz (docs/FUZZING.md), as CI runs them after the sanitizer suite:
#   scripts/fuzz_suite.sh [BUILD_DIR] [SECONDS_PER_TARGET | ci]   (defaults build-fuzz, 60)
# "ci" (what .ci/run passes) replays a fixed stretch of fuzzing: seed 1 and a fixed number of inputs
# per target (about a minute each on a 2-core machine), at most 120 s each, so that CI meets the
# same inputs on every run and goes red only for a change, never for a new find of the random search
# (a time limit alone would make each run a different search). Exploring is the seconds mode.
# Configures BUILD_DIR with clang and SENSORPLAN_BUILD_FUZZERS=ON (every library instrumented for
# libFuzzer, with ASan + UBSan), builds only the fuzz programs, and fuzzes each target for
# SECONDS_PER_TARGET seconds on a copy of its committed corpus (tests/fuzz/corpus/TARGET, which
# stays untouched) with the limits of the issue: 30 s per input, 4 GB of memory. Any finding (a
# crash, a sanitizer report, an exception other than InputError, a timeout, running out of memory)
# fails the script, after the other targets ran, with the reproducer printed. Needs clang and
# libclang-rt-14-dev (Debian).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-fuzz}
SECONDS_PER_TARGET=${2:-60}
TARGETS=(map scene urdf mesh cli_args)
# Inputs per target in ci mode: about 60 s each at the rates measured here (docs/FUZZING.md).
declare -A CI_RUNS=([map]=1000000 [scene]=40000 [urdf]=15000 [mesh]=4000 [cli_args]=40000)

# -O1 with assertions on (no NDEBUG): libFuzzer's usual choice, fast to build and to run.
cmake -S . -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS=-O1 -DSENSORPLAN_BUILD_FUZZERS=ON -DSENSORPLAN_BUILD_TESTS=OFF \
  -DSENSORPLAN_BUILD_BENCH=OFF -DSENSORPLAN_BUILD_EXAMPLES=OFF
cmake --build "$BUILD" -j2 --target fuzzers

export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for target in "${TARGETS[@]}"; do
  run="$BUILD/fuzz-run/$target"
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/artifacts" "$run/tmp"
  cp tests/fuzz/corpus/"$target"/* "$run/corpus/"
  if [ "$SECONDS_PER_TARGET" = ci ]; then
    budget=(-seed=1 -runs="${CI_RUNS[$target]}" -max_total_time=120)
    echo "fuzz_$target: ${CI_RUNS[$target]} inputs from seed 1 on $(ls "$run/corpus" | wc -l) seed inputs"
  else
    budget=(-max_total_time="$SECONDS_PER_TARGET")
    echo "fuzz_$target: ${SECONDS_PER_TARGET} s on $(ls "$run/corpus" | wc -l) seed inputs"
  fi
  if TMPDIR="$run/tmp" "$BUILD/bin/fuzz_$target" "${budget[@]}" -timeout=30 \
      -rss_limit_mb=4096 -malloc_limit_mb=4096 -artifact_prefix="$run/artifacts/" -print_final_stats=1 \
      "$run/corpus" >"$run/log" 2>&1; then
    grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "$run/log" || true
  else
    failed+=("$target")
    echo "FINDING in fuzz_$target; the end of its log ($run/log):"
    tail -n 60 "$run/log"
    for input in "$run"/artifacts/*; do
      [ -e "$input" ] || continue
      echo "reproducer $input ($(stat -c %s "$input") bytes), as base64:"
      head -c 65536 "$input" | base64
      echo "reproduce: $BUILD/bin/fuzz_$target $input"
    done
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz findings in: ${failed[*]}"
  exit 1
fi
echo "fuzz: no findings in ${TARGETS[*]} (${SECONDS_PER_TARGET})"

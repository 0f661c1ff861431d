#!/usr/bin/env bash
# The ch. 3 reactive controller beyond the test suite (docs/REACTIVE.md): the bundled scenes at the
# lab's 300 Hz over several seeds, and the test's random bucket layouts at 300 Hz (the suite runs
# them at 20 Hz). Usage: scripts/reactive_sweep.sh [BUILD_DIR] [LAYOUTS] [SEEDS]
set -euo pipefail
build=${1:-build}
layouts=${2:-100}
seeds=${3:-5}
for scene in scara-empty scara-buckets; do
    for seed in $(seq 1 "$seeds"); do
        "$build/bin/sensorplan" reactive --scene "$scene" --seed "$seed" --json | python3 -c '
import json, sys, collections
j = json.load(sys.stdin)
h = collections.Counter(v for v in j["visits"] if v > 0)
print(j["scene"], "seed", sys.argv[1], "covered", j["covered_cells"], "of", j["reachable_cells"], "ended by",
      j["terminated_by"], "visits", " ".join(f"{k}x {h[k]}" for k in sorted(h)), "contacts", j["contacts"])' "$seed"
    done
done
SENSORPLAN_REACTIVE_RATE=300 SENSORPLAN_REACTIVE_LAYOUTS="$layouts" \
    "$build/bin/test_reactive" --gtest_filter='ReactiveRun.HundredRandomBucketLayouts*' | grep -E "random layouts|OK|FAILED"
